"""The OKAMI success table: Salt and Drawer × localisation mode × clutter, 50 held-out layouts a cell.

    .venv/bin/python benchmarks/okami_table.py --out results/okami_table --workers 2      # the full table
    .venv/bin/python benchmarks/okami_table.py --tasks drawer --episodes 2 --out /tmp/t   # a smoke run

Cells: every task × demo noise (``--noise``, default 1: the motion track *and* the demo's masks noised at
that level, as ``okami-record-demo --noise L --mask-noise L`` records them) × ``--localisations`` (vision,
oracle-masks, ground-truth) × ``--distractors`` (0 and 4) × ``--methods``; plus, with ``--noise0-row``
(default on), the noise-free demo under vision localisation as its own row. Each cell plans from the
bundled default demo (demonstrator 1, layout 0) recorded at the cell's noise (on first use, into
``$OKAMI_CACHE/demos``) and runs ``--episodes`` layouts from ``--seed`` (default 5000: never used to
tune anything — tuning used layouts 0–149 and 1000–1029). Each cell is written to ``--out/<cell>.json``
as it finishes and skipped on a rerun with the same settings, so an interrupted run resumes;
``--workers`` runs cells in parallel processes. Prints and writes ``table.md`` over every cell in
``--out`` (so runs with different settings add rows to one table: success with its 95% Wilson interval,
the OKAMI release's own check beside the env's, the commonest failure) and ``table.json``.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from multiprocessing import get_context
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")
REPO = Path(__file__).resolve().parent.parent


def demo_path(task: str, noise: float, demonstrator: int = 1) -> Path:
    """The table's demo of ``task`` at ``noise`` (track and masks): the bundled default demo so noised (of
    ``demonstrator``, layout 0)."""
    from okami_envs.human.bundled import default_demo

    return default_demo(task, noise=noise, mask_noise=noise, show_progress=False, demonstrator=demonstrator)


def cell_name(c: dict[str, Any]) -> str:
    name = f"{c['task']}_{c['method']}_{c['localisation']}_d{c['distractors']}_n{c['noise']:g}"
    if c.get("demonstrator", 1) != 1:
        name += f"_dem{c['demonstrator']}"
    return name if c["mirror"] else f"{name}_nomirror"


def run_cell(c: dict[str, Any]) -> dict[str, Any]:
    """Plan from the cell's demo and run its episodes (in a worker process); ``c["expert_options"]`` and
    ``c["env_options"]``, when given, are more keyword arguments of the expert and of the env."""
    from okami_expert.cli_imitate import run_episodes
    from okami_expert.planner import Planner

    demo = demo_path(c["task"], c["noise"], c.get("demonstrator", 1))
    plan = Planner().plan_file(demo)
    res = run_episodes(
        c["task"],
        plan,
        c["episodes"],
        c["seed"],
        c["localisation"],
        c["method"],
        None,
        show_progress=False,
        distractors=c["distractors"],
        mirror=c["mirror"],
        expert_options=c.get("expert_options"),
        env_options=c.get("env_options"),
    )
    return {"cell": c, "demo": str(demo), "plan_steps": len(plan.steps), **res}


def check_methods(names: list[str]) -> list[str]:
    from okami_expert.methods import METHODS

    bad = [n for n in names if n not in METHODS]
    if bad:
        raise SystemExit(f"okami_table: unknown method(s) {bad}; valid: {sorted(METHODS)}")
    return names


def _commit() -> str:
    try:
        return subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True
        ).stdout.strip()
    except OSError:
        return "unknown"


def all_cells(out: Path) -> list[dict[str, Any]]:
    """Every finished cell in ``out`` (this run's and earlier runs' with other settings), in table order:
    task, demo noise (highest first), method, mirror, localisation (vision first), distractors."""
    from okami_expert.localization import LOCALISATIONS

    rows = []
    for f in sorted(out.glob("*.json")):
        if f.name == "table.json":
            continue
        r = json.loads(f.read_text())
        if isinstance(r, dict) and "cell" in r and not r.get("interrupted"):
            rows.append(r)

    def key(r: dict[str, Any]) -> tuple[Any, ...]:
        c = r["cell"]
        loc = LOCALISATIONS.index(c["localisation"]) if c["localisation"] in LOCALISATIONS else 99
        return (c["task"] != "salt", c["task"], -c["noise"], c["method"], not c["mirror"], loc, c["distractors"])

    return sorted(rows, key=key)


def table_md(results: list[dict[str, Any]]) -> str:
    rows = [
        "| task | demo noise | method | mirror | localisation | distractors | success (95% CI) | release check "
        "| commonest failure |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    from okami_expert.cli_imitate import reason_kind

    for r in results:
        c, eps = r["cell"], r["episodes"]
        n, k = len(eps), sum(e["success"] for e in eps)
        kr = sum(e["release_success"] for e in eps)
        lo, hi = r["ci95"]
        fails = collections.Counter(reason_kind(e["reason"]) for e in eps if not e["success"])
        top = f"{fails.most_common(1)[0][1]} × {fails.most_common(1)[0][0]}" if fails else "—"
        rows.append(
            f"| {c['task']} | {c['noise']:g} | {c['method']} | {'yes' if c['mirror'] else 'no'} | "
            f"{c['localisation']} | {c['distractors']} | "
            f"{k}/{n} = {100 * k / max(n, 1):.0f}% ({100 * lo:.0f}–{100 * hi:.0f}%) | {kr}/{n} | {top} |"
        )
    return "\n".join(rows) + "\n"


def main(argv: list[str] | None = None) -> int:
    from okami_envs.cli import write_json
    from okami_expert.localization import LOCALISATIONS

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", default=["salt", "drawer"])
    p.add_argument("--noise", type=float, nargs="+", default=[1.0], help="demo noise levels (track and masks)")
    p.add_argument("--noise0-row", action=argparse.BooleanOptionalAction, default=True)
    p.add_argument("--localisations", nargs="+", choices=LOCALISATIONS, default=list(LOCALISATIONS))
    p.add_argument("--distractors", type=int, nargs="+", default=[0, 4])
    p.add_argument("--methods", nargs="+", default=["okami"], help="okami, orion")
    p.add_argument("--no-mirror", action="store_true", help="the paper's protocol (the demo's arm only)")
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--seed", type=int, default=5000)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--out", type=Path, default=REPO / "results" / "okami_table")
    args = p.parse_args(argv)

    check_methods(args.methods)
    base = {"episodes": args.episodes, "seed": args.seed, "mirror": not args.no_mirror}
    cells = [
        {**base, "task": t, "noise": n, "method": m, "localisation": loc, "distractors": d}
        for t in args.tasks
        for n in args.noise
        for m in args.methods
        for loc in args.localisations
        for d in args.distractors
    ]
    if args.noise0_row and 0.0 not in args.noise:
        cells += [
            {**base, "task": t, "noise": 0.0, "method": m, "localisation": "vision", "distractors": d}
            for t in args.tasks
            for m in args.methods
            for d in args.distractors
        ]
    args.out.mkdir(parents=True, exist_ok=True)
    finished = [r["cell"] for r in all_cells(args.out)]
    todo = [c for c in cells if c not in finished]
    print(
        f"{len(cells)} cells, {len(cells) - len(todo)} already in {args.out}, {len(todo)} to run "
        f"({args.episodes} episodes each)"
    )
    for t in {c["task"] for c in todo}:  # record the demos once, before the workers race to
        for n in {c["noise"] for c in todo if c["task"] == t}:
            print(f"demo: {demo_path(t, n)}")
    commit = _commit()
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=max(1, args.workers), mp_context=get_context("spawn")) as pool:
        futures = {pool.submit(run_cell, c): c for c in todo}
        for fut in as_completed(futures):
            c = futures[fut]
            r = fut.result()
            r["commit"] = commit
            write_json(args.out / f"{cell_name(c)}.json", r)  # atomic: a crash never leaves a cell half-written
            k = sum(e["success"] for e in r["episodes"])
            print(
                f"[{time.perf_counter() - t0:7.0f} s] {cell_name(c)}: {k}/{len(r['episodes'])} "
                f"(release check {sum(e['release_success'] for e in r['episodes'])}), {r['wall_s']} s",
                flush=True,
            )
    results = all_cells(args.out)
    md = table_md(results)
    (args.out / "table.md").write_text(md)
    write_json(args.out / "table.json", results)
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
