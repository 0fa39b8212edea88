"""The thumb's bend while a hand wraps an object, rule against rule: the OKAMI expert's success on dev layouts
under each of ``okami_expert.hand_retarget.THUMB_BEND_RULES``, the same code otherwise.

    .venv/bin/python benchmarks/thumb_rule.py --workers 2                                 # toy and snacks
    .venv/bin/python benchmarks/thumb_rule.py --tasks toy --rules swing read --episodes 4 --out /tmp/t

Cells: every task in ``--tasks`` × rule in ``--rules`` × (OKAMI with vision from each of ``--demonstrators``,
and OKAMI with ground-truth localisation from each of ``--ground-truth-demonstrators``). Each plans from the
bundled demo of layout 0 recorded with ``--noise 1 --mask-noise 1`` (as ``benchmarks/paper_table.py``) and
runs ``--episodes`` layouts from ``--seed`` (default 11: dev layouts, never the tables' held-out 5000+ and
6000+). Vision reads the head camera's RGB-D and the robot's own model; ground truth reads the simulator's
object state. Cells run in ``--workers`` processes, are written to ``--out/cells/<cell>.json`` as they finish
(stamped with ``paper_table.code_hash``), and a rerun skips a cell whose settings and code match. Prints and
writes ``--out/table.md`` and ``table.json``: per task and row, successes under each rule, the totals, and
each rule against the first layout by layout (``--no-run``: only the tables, from the cells there).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from multiprocessing import get_context
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")
REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))

NOISE: float = 1.0
"""The demo's track and mask noise, as in the paper table."""


def planned_cells(
    tasks: list[str],
    rules: list[str],
    demonstrators: list[int],
    gt_demonstrators: list[int],
    episodes: int,
    seed: int,
) -> list[dict[str, Any]]:
    """Cells in run order: row by row (ground truth first, then vision by demonstrator), each row's tasks and
    rules together, so an interrupted run has whole comparisons."""
    rows = [("ground-truth", d) for d in gt_demonstrators] + [("vision", d) for d in demonstrators]
    return [
        {
            "task": t,
            "rule": r,
            "localisation": loc,
            "demonstrator": d,
            "episodes": episodes,
            "seed": seed,
        }
        for loc, d in rows
        for t in tasks
        for r in rules
    ]


def cell_name(c: dict[str, Any]) -> str:
    return f"{c['task']}_{c['localisation']}_dem{c['demonstrator']}_{c['rule']}"


def row_name(c: dict[str, Any]) -> str:
    return f"{'vision' if c['localisation'] == 'vision' else 'ground truth'}, demonstrator {c['demonstrator']}"


def run_cell(c: dict[str, Any]) -> dict[str, Any]:
    """Plan from the cell's demo and run its episodes under its rule (in a worker process)."""
    from okami_table import demo_path

    from okami_expert.cli_imitate import run_episodes
    from okami_expert.planner import Planner

    demo = demo_path(c["task"], NOISE, c["demonstrator"])
    plan = Planner().plan_file(demo)
    res = run_episodes(
        c["task"],
        plan,
        c["episodes"],
        c["seed"],
        c["localisation"],
        "okami",
        None,
        show_progress=False,
        thumb_bend=c["rule"],
    )
    return {"cell": c, "demo": str(demo), **res}


def table(cells: list[dict[str, Any]], results: dict[str, dict[str, Any]], rules: list[str]) -> str:
    """Markdown: a row per task and (localisation, demonstrator), a column per rule (successes / episodes),
    and per task and over all a total row; a cell not run yet shows "—"."""

    def k(c: dict[str, Any]) -> tuple[int, int] | None:
        r = results.get(cell_name(c))
        return None if r is None else (sum(e["success"] for e in r["episodes"]), len(r["episodes"]))

    out = ["| task | row | " + " | ".join(rules) + " |", "| --- | --- | " + " | ".join("---" for _ in rules) + " |"]
    grand: dict[str, list[int]] = {r: [0, 0] for r in rules}
    for t in dict.fromkeys(c["task"] for c in cells):
        tot: dict[str, list[int]] = {r: [0, 0] for r in rules}
        for rn in dict.fromkeys(row_name(c) for c in cells if c["task"] == t):
            by_rule = {c["rule"]: k(c) for c in cells if c["task"] == t and row_name(c) == rn}
            vals = []
            for r in rules:
                v = by_rule.get(r)
                vals.append("—" if v is None else f"{v[0]}/{v[1]}")
                if v is not None:
                    tot[r][0] += v[0]
                    tot[r][1] += v[1]
            out.append(f"| {t} | {rn} | " + " | ".join(vals) + " |")
        out.append(f"| {t} | **total** | " + " | ".join(f"**{a}/{b}**" for a, b in tot.values()) + " |")
        for r in rules:
            grand[r][0] += tot[r][0]
            grand[r][1] += tot[r][1]
    out.append("| all | **total** | " + " | ".join(f"**{a}/{b}**" for a, b in grand.values()) + " |")
    return "\n".join(out)


def paired(cells: list[dict[str, Any]], results: dict[str, dict[str, Any]], rules: list[str]) -> str:
    """Markdown: per task and row, each rule against the first, layout by layout — how many layouts only it
    succeeds on (+) and only the first does (−): a difference in totals that is noise shows as both."""
    base, others = rules[0], rules[1:]
    out = [
        "| task | row | " + " | ".join(f"{r} vs {base}" for r in others) + " |",
        "| --- | --- | " + " | ".join("---" for _ in others) + " |",
    ]
    for t in dict.fromkeys(c["task"] for c in cells):
        for rn in dict.fromkeys(row_name(c) for c in cells if c["task"] == t):
            ok = {
                c["rule"]: {e["seed"]: e["success"] for e in results[cell_name(c)]["episodes"]}
                for c in cells
                if c["task"] == t and row_name(c) == rn and cell_name(c) in results
            }
            vals = []
            for r in others:
                if base not in ok or r not in ok:
                    vals.append("—")
                    continue
                seeds = ok[base].keys() & ok[r].keys()
                vals.append(
                    f"+{sum(ok[r][s] and not ok[base][s] for s in seeds)} / "
                    f"−{sum(ok[base][s] and not ok[r][s] for s in seeds)}"
                )
            out.append(f"| {t} | {rn} | " + " | ".join(vals) + " |")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    from paper_table import code_hash

    from okami_envs.cli import write_json
    from okami_envs.tasks import TASKS
    from okami_expert.hand_retarget import THUMB_BEND_RULES

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", choices=sorted(TASKS), default=["toy", "snacks"])
    p.add_argument("--rules", nargs="+", choices=THUMB_BEND_RULES, default=list(THUMB_BEND_RULES))
    p.add_argument("--demonstrators", type=int, nargs="*", choices=[1, 2, 3], default=[1, 2, 3])
    p.add_argument("--ground-truth-demonstrators", type=int, nargs="*", choices=[1, 2, 3], default=[1])
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--seed", type=int, default=11, help="first dev layout (default 11)")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--out", type=Path, default=REPO / "results" / "thumb_rule")
    p.add_argument(
        "--no-run",
        action="store_true",
        help="only build the tables from the cells in --out, whatever code stamped them",
    )
    args = p.parse_args(argv)
    if args.episodes < 1 or args.workers < 1:
        p.error("--episodes and --workers must be at least 1")
    cells = planned_cells(
        args.tasks, args.rules, args.demonstrators, args.ground_truth_demonstrators, args.episodes, args.seed
    )
    codes = {t: code_hash(REPO, t) for t in args.tasks}
    results: dict[str, dict[str, Any]] = {}
    for c in cells:
        f = args.out / "cells" / f"{cell_name(c)}.json"
        if f.exists():
            r = json.loads(f.read_text())
            same_code = args.no_run or r.get("code") == codes[c["task"]]
            if r.get("cell") == c and same_code and not r.get("interrupted"):
                results[cell_name(c)] = r
    todo = [] if args.no_run else [c for c in cells if cell_name(c) not in results]
    print(f"thumb_rule: code {codes}; {len(cells)} cells, {len(cells) - len(todo)} reused, {len(todo)} to run")
    if todo:
        from okami_table import demo_path

        for t, d in sorted({(c["task"], c["demonstrator"]) for c in todo}):  # record demos before workers race
            print(f"demo: {demo_path(t, NOISE, d)}")
        t0 = time.perf_counter()
        with ProcessPoolExecutor(max_workers=args.workers, mp_context=get_context("spawn")) as pool:
            futures = {pool.submit(run_cell, c): c for c in todo}
            for fut in as_completed(futures):
                c = futures[fut]
                r = fut.result()
                r["code"] = codes[c["task"]]
                write_json(args.out / "cells" / f"{cell_name(c)}.json", r)
                results[cell_name(c)] = r
                k = sum(e["success"] for e in r["episodes"])
                print(f"[{time.perf_counter() - t0:7.0f} s] {cell_name(c)}: {k}/{len(r['episodes'])}", flush=True)
    md = table(cells, results, args.rules)
    if len(args.rules) > 1:
        md += "\n\nLayout by layout, against the first rule:\n\n" + paired(cells, results, args.rules)
    layouts = f"layouts {args.seed}–{args.seed + args.episodes - 1}"
    stamps = sorted({f"{r['cell']['task']} {r['code']}" for r in results.values()})
    head = f"Thumb-bend rules, OKAMI expert, {layouts}, demos at noise {NOISE:g}; cells of code {', '.join(stamps)}."
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "table.md").write_text(head + "\n\n" + md + "\n")
    write_json(
        args.out / "table.json",
        {
            "code": codes,
            "cell_codes": stamps,
            "cells": [
                {**c, "successes": sum(e["success"] for e in results[cell_name(c)]["episodes"])}
                for c in cells
                if cell_name(c) in results
            ],
        },
    )
    print(head + "\n\n" + md)
    print(f"wrote {args.out / 'table.md'}, table.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
