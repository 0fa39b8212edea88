"""One OKAMI expert option, value against value: the expert's success on dev layouts under each value of one
keyword argument of ``okami_expert.expert.OkamiExpert``, the same code otherwise.

    .venv/bin/python benchmarks/expert_options.py --workers 2     # thumb_bend: swing, read, held; toy and snacks
    .venv/bin/python benchmarks/expert_options.py --option release_open_per_step --values 1 0.04 --tasks toy salt
    .venv/bin/python benchmarks/expert_options.py --tasks toy --values swing read --episodes 4 --out /tmp/t

Options (``--option``, values ``--values``, the first the one the others are compared with): ``thumb_bend``
(``okami_expert.hand_retarget.THUMB_BEND_RULES``, the thumb's bend while a hand wraps an object) and
``release_open_per_step`` (closure per control step as a hand lets go of what it carried) and
``release_only_opens`` (0 / 1: that hand's joints never close again on the way) and ``release_opens_first``
(0 / 1: that hand's palm waits for its fingers to open before it moves on) and ``warp_by`` (``time`` /
``path``) and ``across_skew_deg`` (degrees off square a hand wrapping an elongated object's middle may
close) and ``level_grip`` (0 / 1: a hand wrapping an object whole closes every finger in its grip as far as
the most closed one) and ``hinge_follows`` (``demo`` / ``part``: what a hand holding a hinged part follows
while it swings it) and ``close_in_step`` (0 / 1: a hand closing on an object it wraps moves all its joints
in step, arriving on the grip together), and two env options, ``collision_hull_vertices`` (``none``: the
hands' collision hulls as shipped, or an int: at most that many vertices each) and ``multi_ccd`` (0 / 1:
MuJoCo's multi-CCD contacts off or on). Cells: every task
in ``--tasks`` × value × (OKAMI with vision from each of ``--demonstrators``,
and OKAMI with ground-truth localisation from each of ``--ground-truth-demonstrators``). Each plans from the
bundled demo of layout 0 recorded with ``--noise 1 --mask-noise 1`` (as ``benchmarks/paper_table.py``) and
runs ``--episodes`` layouts from ``--seed`` (default 11: dev layouts, never the tables' held-out 5000+ and
6000+). Vision reads the head camera's RGB-D and the robot's own model; ground truth reads the simulator's
object state. Cells run in ``--workers`` processes, are written to ``--out/cells/<cell>.json`` as they finish
(stamped with ``paper_table.code_hash``), and a rerun skips a cell whose settings and code match. Prints and
writes ``--out/<option>.md`` and ``<option>.json``: per task and row, successes under each value, the totals,
and each value against the first layout by layout (``--no-run``: only the tables, from the cells there).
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

from okami_envs.cli import ENV_OPTION_FLAGS, hull_vertices  # noqa: E402  (after MUJOCO_GL: the package imports mujoco)

NOISE: float = 1.0
"""The demo's track and mask noise, as in the paper table."""


def _bool(text: str) -> bool:
    """``1``/``true``/``yes`` or ``0``/``false``/``no``."""
    t = text.strip().lower()
    if t not in ("1", "true", "yes", "0", "false", "no"):
        raise ValueError(f"not a yes/no value: {text!r}")
    return t in ("1", "true", "yes")


OPTIONS: dict[str, Any] = {
    "thumb_bend": str,
    "release_open_per_step": float,
    "release_only_opens": _bool,
    "release_opens_first": _bool,
    "warp_by": str,
    "across_skew_deg": float,
    "level_grip": _bool,
    "hinge_follows": str,
    "close_in_step": _bool,
    "collision_hull_vertices": hull_vertices,
    "multi_ccd": _bool,
}
"""The options this compares, with how their values are read."""

ENV_OPTIONS: tuple[str, ...] = ENV_OPTION_FLAGS
"""Of :data:`OPTIONS`, those that are keyword arguments of the env (``okami_envs.env.OkamiEnv``), not of
the expert."""


def planned_cells(
    tasks: list[str],
    option: str,
    values: list[Any],
    demonstrators: list[int],
    gt_demonstrators: list[int],
    episodes: int,
    seed: int,
) -> list[dict[str, Any]]:
    """Cells in run order: row by row (ground truth first, then vision by demonstrator), each row's tasks and
    values together, so an interrupted run has whole comparisons."""
    rows = [("ground-truth", d) for d in gt_demonstrators] + [("vision", d) for d in demonstrators]
    return [
        {
            "task": t,
            "option": option,
            "value": v,
            "localisation": loc,
            "demonstrator": d,
            "episodes": episodes,
            "seed": seed,
        }
        for loc, d in rows
        for t in tasks
        for v in values
    ]


def value_name(v: Any) -> str:
    """A value as it appears in cell names and table heads: a float in its shortest form, a bool as 0 / 1."""
    if v is None:
        return "none"
    if isinstance(v, bool):
        return str(int(v))
    return f"{v:g}" if isinstance(v, float) else str(v)


def cell_name(c: dict[str, Any]) -> str:
    return f"{c['task']}_{c['localisation']}_dem{c['demonstrator']}_{c['option']}={value_name(c['value'])}"


def row_name(c: dict[str, Any]) -> str:
    return f"{'vision' if c['localisation'] == 'vision' else 'ground truth'}, demonstrator {c['demonstrator']}"


def table_cell(c: dict[str, Any]) -> dict[str, Any]:
    """The ``okami_table.run_cell`` cell of an option's cell: the paper table's demo, OKAMI, no distractors,
    mirror allowed, and the option's value given to the expert or, for :data:`ENV_OPTIONS`, to the env."""
    on_env = c["option"] in ENV_OPTIONS
    return {
        "task": c["task"],
        "noise": NOISE,
        "demonstrator": c["demonstrator"],
        "episodes": c["episodes"],
        "seed": c["seed"],
        "localisation": c["localisation"],
        "method": "okami",
        "distractors": 0,
        "mirror": True,
        "expert_options": {} if on_env else {c["option"]: c["value"]},
        "env_options": {c["option"]: c["value"]} if on_env else {},
    }


def run_cell(c: dict[str, Any]) -> dict[str, Any]:
    """Plan from the cell's demo and run its episodes with its option set (in a worker process), through
    ``okami_table.run_cell`` (:func:`table_cell`)."""
    from okami_table import run_cell as run_table_cell

    res = run_table_cell(table_cell(c))
    res.pop("plan_steps", None)
    return {**res, "cell": c}


def table(cells: list[dict[str, Any]], results: dict[str, dict[str, Any]]) -> str:
    """Markdown: a row per task and (localisation, demonstrator), a column per value (successes / episodes),
    and per task and over all a total row; a cell not run yet shows "—"."""
    values = [value_name(v) for v in dict.fromkeys(c["value"] for c in cells)]

    def k(c: dict[str, Any]) -> tuple[int, int] | None:
        r = results.get(cell_name(c))
        return None if r is None else (sum(e["success"] for e in r["episodes"]), len(r["episodes"]))

    out = ["| task | row | " + " | ".join(values) + " |", "| --- | --- | " + " | ".join("---" for _ in values) + " |"]
    grand: dict[str, list[int]] = {v: [0, 0] for v in values}
    for t in dict.fromkeys(c["task"] for c in cells):
        tot: dict[str, list[int]] = {v: [0, 0] for v in values}
        for rn in dict.fromkeys(row_name(c) for c in cells if c["task"] == t):
            by_value = {value_name(c["value"]): k(c) for c in cells if c["task"] == t and row_name(c) == rn}
            shown = []
            for v in values:
                kn = by_value.get(v)
                shown.append("—" if kn is None else f"{kn[0]}/{kn[1]}")
                if kn is not None:
                    tot[v][0] += kn[0]
                    tot[v][1] += kn[1]
            out.append(f"| {t} | {rn} | " + " | ".join(shown) + " |")
        out.append(f"| {t} | **total** | " + " | ".join(f"**{a}/{b}**" for a, b in tot.values()) + " |")
        for v in values:
            grand[v][0] += tot[v][0]
            grand[v][1] += tot[v][1]
    out.append("| all | **total** | " + " | ".join(f"**{a}/{b}**" for a, b in grand.values()) + " |")
    return "\n".join(out)


def paired(cells: list[dict[str, Any]], results: dict[str, dict[str, Any]]) -> str:
    """Markdown: per task and row, each value against the first, layout by layout — how many layouts only it
    succeeds on (+) and only the first does (−): a difference in totals that is noise shows as both."""
    values = [value_name(v) for v in dict.fromkeys(c["value"] for c in cells)]
    base, others = values[0], values[1:]
    out = [
        "| task | row | " + " | ".join(f"{v} vs {base}" for v in others) + " |",
        "| --- | --- | " + " | ".join("---" for _ in others) + " |",
    ]
    for t in dict.fromkeys(c["task"] for c in cells):
        for rn in dict.fromkeys(row_name(c) for c in cells if c["task"] == t):
            ok = {
                value_name(c["value"]): {e["seed"]: e["success"] for e in results[cell_name(c)]["episodes"]}
                for c in cells
                if c["task"] == t and row_name(c) == rn and cell_name(c) in results
            }
            shown = []
            for v in others:
                if base not in ok or v not in ok:
                    shown.append("—")
                    continue
                seeds = ok[base].keys() & ok[v].keys()
                won = sum(ok[v][s] and not ok[base][s] for s in seeds)
                lost = sum(ok[base][s] and not ok[v][s] for s in seeds)
                shown.append(f"+{won} / −{lost}")
            out.append(f"| {t} | {rn} | " + " | ".join(shown) + " |")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    from paper_table import code_hash

    from okami_envs.cli import write_json
    from okami_envs.tasks import TASKS
    from okami_expert.hand_retarget import THUMB_BEND_RULES

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", choices=sorted(TASKS), default=["toy", "snacks"])
    p.add_argument("--option", choices=sorted(OPTIONS), default="thumb_bend")
    p.add_argument("--values", nargs="+", default=None, help="default: every thumb_bend rule")
    p.add_argument("--demonstrators", type=int, nargs="*", choices=[1, 2, 3], default=[1, 2, 3])
    p.add_argument("--ground-truth-demonstrators", type=int, nargs="*", choices=[1, 2, 3], default=[1])
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--seed", type=int, default=11, help="first dev layout (default 11)")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--out", type=Path, default=REPO / "results" / "expert_options")
    p.add_argument(
        "--no-run",
        action="store_true",
        help="only build the tables from the cells in --out, whatever code stamped them",
    )
    args = p.parse_args(argv)
    if args.episodes < 1 or args.workers < 1:
        p.error("--episodes and --workers must be at least 1")
    if args.values is None:
        if args.option != "thumb_bend":
            p.error(f"--values is needed for --option {args.option}")
        args.values = list(THUMB_BEND_RULES)
    try:
        values = [OPTIONS[args.option](v) for v in args.values]
    except ValueError as e:
        p.error(f"--values for {args.option}: {e}")
    if args.option == "thumb_bend" and not set(values) <= set(THUMB_BEND_RULES):
        p.error(f"--values for thumb_bend must be among {THUMB_BEND_RULES}")
    if args.option == "release_open_per_step" and not all(0.0 < v <= 1.0 for v in values):
        p.error("--values for release_open_per_step must be in (0, 1]")
    cells = planned_cells(
        args.tasks, args.option, values, args.demonstrators, args.ground_truth_demonstrators, args.episodes, args.seed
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
    print(
        f"expert_options: {args.option}; code {codes}; {len(cells)} cells, "
        f"{len(cells) - len(todo)} reused, {len(todo)} to run"
    )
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
    md = table(cells, results)
    if len(values) > 1:
        md += "\n\nLayout by layout, against the first value:\n\n" + paired(cells, results)
    layouts = f"layouts {args.seed}–{args.seed + args.episodes - 1}"
    stamps = sorted({f"{r['cell']['task']} {r['code']}" for r in results.values()})
    head = f"`{args.option}`, OKAMI expert, {layouts}, demos at noise {NOISE:g}; cells of code {', '.join(stamps)}."
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / f"{args.option}.md").write_text(head + "\n\n" + md + "\n")
    write_json(
        args.out / f"{args.option}.json",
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
    print(f"wrote {args.out / args.option}.md, .json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
