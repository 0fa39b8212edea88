"""The paper's tables from one command: simulation (Salt and Drawer), six tasks, three demonstrators and,
when trained policies have been evaluated, visuomotor — on held-out layouts, 50 rollouts a cell.

    .venv/bin/python benchmarks/paper_table.py --workers 2                       # every table, every task
    .venv/bin/python benchmarks/paper_table.py --tables six --tasks toy snacks   # some of them
    .venv/bin/python benchmarks/paper_table.py --no-run                          # tables from the cells there

Tables and their cells (OKAMI and ORION are the expert's two methods; every cell plans from the bundled demo
of layout 0 recorded with ``--noise 1 --mask-noise 1``, mirror allowed, no distractors):

* ``sim`` — the paper's simulation table: Salt and Drawer × OKAMI with vision, OKAMI with ground-truth
  localisation, ORION with vision.
* ``six`` — the same three columns for every task in ``--tasks`` (tasks not built yet are listed as such).
* ``demonstrators`` — OKAMI with vision from the demos of demonstrators 1, 2 and 3, and their spread.
* ``visuomotor`` — ACT + DINOv2 rows from ``benchmarks/visuomotor.py --json`` files in ``--visuomotor``
  (default ``results/visuomotor``): training rollouts, preset, steps, training time, device, backbone
  initialisation and success. Nothing is trained here.

Layouts: ``--episodes`` from each task's held-out seed (5000 for Salt and Drawer, 6000 for the rest, as the
README's tables; ``--seed`` overrides). Vision reads the head camera's RGB-D and the robot's own model;
ground truth reads the simulator's object state (see ``okami_expert.localization``).

Resumable: each cell is written to ``--out/cells/<cell>.json`` as it finishes, stamped with a hash of the
code its task runs (``okami_envs`` and ``okami_expert`` without docstrings and comments, less the other tasks'
task files, and ``uv.lock``). A rerun skips a cell whose settings and code hash match, and reruns it when the
code has changed (``--keep-older`` keeps such cells, marked † in the tables; ``--recheck N`` reruns only the
first N episodes of such a cell and, where every one of them comes out the same in every recorded field,
stamps the cell with the new hash, noting the check, instead of rerunning it all; ``--only GLOB ...`` runs
or rechecks only the cells so named, and reuses every other). Writes ``--out/tables.md``,
``--out/tables.json`` and a bar chart per table, ``--out/<table>.png``: success with 95% Wilson intervals.
"""

from __future__ import annotations

import argparse
import ast
import fnmatch
import hashlib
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

TABLES: tuple[str, ...] = ("sim", "six", "demonstrators", "visuomotor")
PAPER_TASKS: tuple[str, ...] = ("salt", "drawer", "laptop", "toy", "snacks", "bagging")
SIM_TASKS: tuple[str, ...] = ("salt", "drawer")
DEMONSTRATORS: tuple[int, ...] = (1, 2, 3)
HELD_OUT_SEED: dict[str, int] = {"salt": 5000, "drawer": 5000}
"""First held-out layout per task; the other tasks start at ``DEFAULT_HELD_OUT_SEED`` (5000–5019 were used
while building them)."""
DEFAULT_HELD_OUT_SEED: int = 6000
NOISE: float = 1.0
COLUMNS: tuple[tuple[str, str, str], ...] = (
    ("OKAMI, vision", "okami", "vision"),
    ("OKAMI, ground truth", "okami", "ground-truth"),
    ("ORION, vision", "orion", "vision"),
)
CODE_PATHS: tuple[str, ...] = ("okami_envs", "okami_expert", "uv.lock")


TASK_FILES: str = "okami_envs/tasks"
"""Where each task's own file lives, ``<task>.py``: it owns its scene, placements, success check and demo
script, and no other task file imports it, so a task's cells do not depend on the other tasks' files."""


def code_hash(root: Path = REPO, task: str | None = None) -> str:
    """A short hash of the code a cell's result depends on: the Python files under ``CODE_PATHS`` by path
    and syntax tree with docstrings dropped (an edited comment or docstring keeps a cell), and
    ``uv.lock`` by content — committed or not. With ``task``, the other tasks' files in ``TASK_FILES``
    are left out (editing the salt task keeps the drawer's cells)."""
    others = {root / TASK_FILES / f"{t}.py" for t in PAPER_TASKS if t != task} if task is not None else set()
    h = hashlib.sha256()
    for name in CODE_PATHS:
        p = root / name
        files = sorted(f for f in p.rglob("*.py") if f not in others) if p.is_dir() else [p]
        for f in files:
            h.update(str(f.relative_to(root)).encode())
            h.update(_code_of(f) if f.suffix == ".py" else f.read_bytes())
    return h.hexdigest()[:12]


def _code_of(path: Path) -> bytes:
    """A Python file's syntax tree without docstrings (comments are not in the tree)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                if isinstance(body[0].value.value, str):
                    node.body = body[1:] or [ast.Pass()]
        if isinstance(node, (ast.Module, ast.ClassDef)):  # attribute docstrings: a string after an assignment
            node.body = [
                n
                for i, n in enumerate(node.body)
                if not (
                    i > 0
                    and isinstance(n, ast.Expr)
                    and isinstance(n.value, ast.Constant)
                    and isinstance(n.value.value, str)
                    and isinstance(node.body[i - 1], (ast.Assign, ast.AnnAssign))
                )
            ]
    return ast.dump(tree, include_attributes=False).encode()


def make_cell(task: str, method: str, localisation: str, demonstrator: int, episodes: int, seed: int | None) -> dict:
    """A cell in ``okami_table``'s terms (plus the demonstrator)."""
    return {
        "episodes": episodes,
        "seed": HELD_OUT_SEED.get(task, DEFAULT_HELD_OUT_SEED) if seed is None else seed,
        "mirror": True,
        "task": task,
        "noise": NOISE,
        "method": method,
        "localisation": localisation,
        "distractors": 0,
        "demonstrator": demonstrator,
    }


def planned_cells(tables: list[str], tasks: list[str], episodes: int, seed: int | None) -> list[dict]:
    """The distinct cells ``tables`` need over ``tasks`` (a cell two tables share is run once)."""
    cells: list[dict] = []

    def add(c: dict) -> None:
        if c not in cells:
            cells.append(c)

    for table in tables:
        if table in ("sim", "six"):
            for t in [t for t in tasks if table == "six" or t in SIM_TASKS]:
                for _, method, loc in COLUMNS:
                    add(make_cell(t, method, loc, 1, episodes, seed))
        elif table == "demonstrators":
            for t in tasks:
                for d in DEMONSTRATORS:
                    add(make_cell(t, "okami", "vision", d, episodes, seed))
    return cells


def cell_file(out: Path, c: dict) -> Path:
    from okami_table import cell_name

    return out / "cells" / f"{cell_name(c)}.json"


def load_cell(out: Path, c: dict) -> dict | None:
    """The finished result of cell ``c`` in ``out``, if any (whatever code it ran)."""
    f = cell_file(out, c)
    if not f.is_file():
        return None
    r = json.loads(f.read_text())
    if r.get("cell") != c or r.get("interrupted"):
        return None
    return r


def task_codes(tasks: list[str], root: Path = REPO) -> dict[str, str]:
    """:func:`code_hash` of each task's cells."""
    return {t: code_hash(root, t) for t in tasks}


def to_run(out: Path, cells: list[dict], codes: dict[str, str], keep_older: bool) -> list[dict]:
    """The cells with no result for their task's code (or none at all, with ``keep_older``)."""
    todo = []
    for c in cells:
        r = load_cell(out, c)
        if r is None or (r.get("code") != codes[c["task"]] and not keep_older):
            todo.append(c)
    return todo


def longest_first(out: Path, cells: list[dict]) -> list[dict]:
    """``cells`` in the order to hand them to the workers: the longest first, by the wall time of their last
    record in ``out`` (a cell never run counts as longest), so that the workers finish close together."""
    last = {id(c): (load_cell(out, c) or {}).get("wall_s", float("inf")) for c in cells}
    return sorted(cells, key=lambda c: -last[id(c)])


def only_named(cells: list[dict], globs: list[str] | None) -> list[dict]:
    """The cells whose names (``okami_table.cell_name``) match one of the shell patterns ``globs``; all of
    them for None."""
    from okami_table import cell_name

    return cells if globs is None else [c for c in cells if any(fnmatch.fnmatchcase(cell_name(c), g) for g in globs)]


def recheck_cell(c: dict, n: int) -> dict:
    """The first ``n`` episodes of cell ``c``: the cell it is rechecked with."""
    return {**c, "episodes": min(n, c["episodes"])}


def reproduces(old: dict, new: dict) -> bool:
    """Whether the rerun ``new`` of a recheck cell gives the same demo and, episode by episode, the same
    record (seed, success, outcome, steps, final metrics…) as the first episodes of the stored ``old``."""
    eps = new["episodes"]
    return (
        not new.get("interrupted")
        and new.get("demo") == old.get("demo")
        and len(eps) == new["cell"]["episodes"]
        and eps == old["episodes"][: len(eps)]
    )


def score(r: dict | None, code: str) -> dict | None:
    """Successes, episodes, 95% interval and whether the cell ran other code."""
    if r is None:
        return None
    eps = r["episodes"]
    k = sum(bool(e["success"]) for e in eps)
    return {"k": k, "n": len(eps), "ci95": r["ci95"], "older_code": r.get("code") != code, "seeds": r["cell"]["seed"]}


def fmt(s: dict | None) -> str:
    if s is None:
        return "—"
    lo, hi = s["ci95"]
    mark = " †" if s["older_code"] else ""
    return f"{s['k']}/{s['n']} = {100 * s['k'] / max(s['n'], 1):.0f}% ({100 * lo:.0f}–{100 * hi:.0f}%){mark}"


def build_tables(out: Path, tables: list[str], tasks: list[str], episodes: int, seed: int | None,
                 codes: dict[str, str], built: set[str], visuomotor_dir: Path) -> dict[str, Any]:  # fmt: skip
    """Every table as data: rows of scored cells (``None`` where a cell has not run); ``codes`` gives each
    built task's code hash."""
    doc: dict[str, Any] = {}
    for table in tables:
        if table in ("sim", "six"):
            rows = []
            for t in [t for t in tasks if table == "six" or t in SIM_TASKS]:
                cells = {
                    label: score(load_cell(out, make_cell(t, m, loc, 1, episodes, seed)), codes[t])
                    if t in built
                    else None
                    for label, m, loc in COLUMNS
                }
                rows.append({"task": t, "built": t in built, "cells": cells})
            doc[table] = rows
        elif table == "demonstrators":
            rows = []
            for t in tasks:
                cells = {
                    f"demonstrator {d}": (
                        score(load_cell(out, make_cell(t, "okami", "vision", d, episodes, seed)), codes[t])
                        if t in built
                        else None
                    )
                    for d in DEMONSTRATORS
                }
                rates = [100 * s["k"] / s["n"] for s in cells.values() if s]
                spread = max(rates) - min(rates) if len(rates) == len(DEMONSTRATORS) else None
                rows.append({"task": t, "built": t in built, "cells": cells, "spread_points": spread})
            doc[table] = rows
        elif table == "visuomotor":
            doc[table] = visuomotor_rows(visuomotor_dir)
    return doc


def visuomotor_rows(folder: Path) -> list[dict[str, Any]]:
    """One row per ``benchmarks/visuomotor.py --json`` file in ``folder``."""
    rows = []
    for f in sorted(folder.glob("*.json")) if folder.is_dir() else []:
        r = json.loads(f.read_text())
        if not {"task", "success_rate", "eval_seeds", "dataset"} <= r.keys():
            continue
        n = len(r["eval_seeds"])
        rows.append(
            {
                "file": str(f),
                "task": r["task"],
                "rollouts": r["dataset"].get("kept"),
                "config": r.get("config"),
                "steps": r.get("train_steps"),
                "train_min": round(r.get("train_wall_s", 0.0) / 60, 1),
                "device": r.get("device"),
                "backbone": r.get("backbone_init"),
                "layouts": _seed_span(r["eval_seeds"]),
                "score": {"k": round(r["success_rate"] * n), "n": n, "ci95": r["ci95"], "older_code": False},
            }
        )
    return sorted(rows, key=lambda x: (x["task"], x["rollouts"] or 0))


def _seed_span(seeds: list[int]) -> str:
    """Evaluation layouts as a range ("111–160"), or as a count within one ("3 seeds in 20–30") where they are
    not consecutive."""
    s = sorted(int(x) for x in seeds)
    if not s:
        return "—"
    span = f"{s[0]}–{s[-1]}"
    return span if s == list(range(s[0], s[-1] + 1)) else f"{len(s)} seeds in {span}"


def tables_md(doc: dict[str, Any], codes: dict[str, str]) -> str:
    hashes = ", ".join(f"{t} {h}" for t, h in codes.items())
    out = [f"Code hash per task: {hashes}; † = a cell computed by older code (kept with --keep-older).", ""]
    titles = {
        "sim": "Simulation table (the paper's Salt and Drawer)",
        "six": "Six tasks",
        "demonstrators": "Three demonstrators (OKAMI, vision)",
        "visuomotor": "Visuomotor policies (ACT + DINOv2 trained on OKAMI rollouts)",
    }
    for table, rows in doc.items():
        out += [f"### {titles[table]}", ""]
        if table in ("sim", "six"):
            out += [
                "| task | layouts | " + " | ".join(c[0] for c in COLUMNS) + " |",
                "| --- " * (2 + len(COLUMNS)) + "|",
            ]
            for r in rows:
                cells = [fmt(s) for s in r["cells"].values()] if r["built"] else ["not built"] * len(COLUMNS)
                out.append(f"| {r['task']} | {_layouts(r)} | " + " | ".join(cells) + " |")
        elif table == "demonstrators":
            out += ["| task | layouts | " + " | ".join(f"d{d}" for d in DEMONSTRATORS) + " | spread |"]
            out += ["| --- " * (3 + len(DEMONSTRATORS)) + "|"]
            for r in rows:
                cells = [fmt(s) for s in r["cells"].values()] if r["built"] else ["not built"] * len(DEMONSTRATORS)
                spread = "—" if r["spread_points"] is None else f"{r['spread_points']:.0f} points"
                out.append(f"| {r['task']} | {_layouts(r)} | " + " | ".join(cells) + f" | {spread} |")
        else:
            if not rows:
                out += ["No `benchmarks/visuomotor.py --json` results yet.", ""]
                continue
            out += ["| task | training rollouts | preset | steps | training | device | backbone | layouts | success |"]
            out += ["| --- " * 9 + "|"]
            for r in rows:
                out.append(
                    f"| {r['task']} | {r['rollouts']} | {r['config']} | {r['steps']} | {r['train_min']} min | "
                    f"{r['device']} | {r['backbone']} | {r['layouts']} | {fmt(r['score'])} |"
                )
        out.append("")
    return "\n".join(out)


def _layouts(row: dict[str, Any]) -> str:
    s = next((s for s in row["cells"].values() if s), None)
    return "—" if s is None else f"{s['seeds']}–{s['seeds'] + s['n'] - 1}"


def bar_chart(table: str, rows: list[dict[str, Any]], path: Path) -> bool:
    """Grouped bars (success %, 95% interval whiskers) per task; False when there is nothing to plot."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    if table == "visuomotor":
        groups = [f"{r['task']}\n{r['rollouts']} rollouts" for r in rows]
        series = {"ACT + DINOv2": [r["score"] for r in rows]}
    else:
        rows = [r for r in rows if r["built"] and any(r["cells"].values())]  # a task with no cell run: no bars
        groups = [r["task"] for r in rows]
        labels = list(rows[0]["cells"]) if rows else []
        series = {lab: [r["cells"][lab] for r in rows] for lab in labels}
    if not groups or all(s is None for v in series.values() for s in v):
        return False
    fig, ax = plt.subplots(figsize=(max(5.0, 1.6 + 1.4 * len(groups)), 3.8))
    width = 0.8 / len(series)
    x = np.arange(len(groups))
    for i, (label, scores) in enumerate(series.items()):
        pct = [100 * s["k"] / s["n"] if s else 0.0 for s in scores]
        err = np.array(
            [
                [p - 100 * s["ci95"][0], 100 * s["ci95"][1] - p] if s else [0.0, 0.0]
                for p, s in zip(pct, scores, strict=True)
            ]
        ).T.clip(min=0.0)  # a Wilson bound equal to the rate comes out a hair beyond it in floating point
        ax.bar(x + (i - (len(series) - 1) / 2) * width, pct, width, yerr=err, capsize=3, label=label)
    ax.set_xticks(x, groups)
    ax.set_ylim(0, 105)
    ax.set_ylabel("success (%), 95% CI")
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=len(series), frameon=False)
    ax.set_title({"sim": "Simulation table", "six": "Six tasks", "demonstrators": "Demonstrators"}.get(table, table))
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def _run_cell(c: dict) -> dict:
    from okami_table import run_cell

    return run_cell(c)


def main(argv: list[str] | None = None) -> int:
    from okami_envs.cli import write_json
    from okami_envs.tasks import TASKS

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tables", nargs="+", choices=TABLES, default=list(TABLES))
    p.add_argument("--tasks", nargs="+", choices=PAPER_TASKS, default=list(PAPER_TASKS))
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--seed", type=int, default=None, help="first layout of every task (default: each task's held-out)")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--out", type=Path, default=REPO / "results" / "paper")
    p.add_argument("--visuomotor", type=Path, default=REPO / "results" / "visuomotor")
    p.add_argument("--keep-older", action="store_true", help="reuse cells computed by other code (marked †)")
    p.add_argument("--no-run", action="store_true", help="only build the tables from the cells in --out")
    p.add_argument(
        "--only",
        nargs="+",
        default=None,
        metavar="GLOB",
        help="run or recheck only the cells whose names (results/paper/cells/<name>.json) match one of these "
        "shell patterns, e.g. 'bagging_*' '*_ground-truth_*'; every other cell is reused as it is († if older)",
    )
    p.add_argument(
        "--recheck",
        type=int,
        default=0,
        metavar="N",
        help="a cell of older code: rerun its first N episodes, and keep it (restamped) if they all reproduce",
    )
    args = p.parse_args(argv)
    if args.episodes < 1 or args.workers < 1 or args.recheck < 0:
        p.error("--episodes and --workers must be at least 1, --recheck at least 0")

    built = {t for t in args.tasks if t in TASKS}
    codes = task_codes(sorted(built, key=args.tasks.index))
    cells = planned_cells(args.tables, sorted(built, key=args.tasks.index), args.episodes, args.seed)
    todo = [] if args.no_run else to_run(args.out, cells, codes, args.keep_older)
    todo = only_named(todo, args.only)
    print(
        f"paper_table: code {codes}; {len(cells)} cells, {len(cells) - len(todo) if not args.no_run else 'all'} "
        f"reused from {args.out / 'cells'}, {len(todo)} to run ({args.episodes} episodes each); "
        f"not built: {sorted(set(args.tasks) - built) or 'none'}"
    )
    if todo:
        from okami_table import cell_name, demo_path

        for t, d in sorted({(c["task"], c["demonstrator"]) for c in todo}):  # record demos before workers race
            print(f"demo: {demo_path(t, NOISE, d)}")
        t0 = time.perf_counter()
        with ProcessPoolExecutor(max_workers=args.workers, mp_context=get_context("spawn")) as pool:
            stored = [(c, load_cell(args.out, c)) for c in todo] if args.recheck else []
            rechecks = {pool.submit(_run_cell, recheck_cell(c, args.recheck)): (c, old) for c, old in stored if old}
            for fut in as_completed(rechecks):
                (c, old), new = rechecks[fut], fut.result()
                if reproduces(old, new):
                    old["code_rechecked"] = {"from": old["code"], "episodes": len(new["episodes"])}
                    old["code"] = codes[c["task"]]
                    write_json(cell_file(args.out, c), old)
                    todo.remove(c)
                verdict = "reproduced: kept" if c not in todo else "differs: rerun"
                print(f"[{time.perf_counter() - t0:7.0f} s] {cell_name(c)}: first {len(new['episodes'])} {verdict}")
            futures = {pool.submit(_run_cell, c): c for c in longest_first(args.out, todo)}
            for fut in as_completed(futures):
                c = futures[fut]
                r = fut.result()
                r["code"] = codes[c["task"]]
                write_json(cell_file(args.out, c), r)  # atomic: an interrupted run keeps every finished cell
                k = sum(e["success"] for e in r["episodes"])
                print(f"[{time.perf_counter() - t0:7.0f} s] {cell_name(c)}: {k}/{len(r['episodes'])}, {r['wall_s']} s")
    doc = build_tables(args.out, args.tables, args.tasks, args.episodes, args.seed, codes, built, args.visuomotor)
    md = tables_md(doc, codes)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "tables.md").write_text(md)
    write_json(args.out / "tables.json", {"code": codes, "tables": doc})
    charts = [t for t, rows in doc.items() if bar_chart(t, rows, args.out / f"{t}.png")]
    print(md)
    print(f"wrote {args.out / 'tables.md'}, tables.json" + "".join(f", {t}.png" for t in charts))
    return 0


if __name__ == "__main__":
    sys.exit(main())
