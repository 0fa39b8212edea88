"""Memory over long runs: resident memory (RSS) over many resets of each env, and over one long generation
run of the OKAMI expert, main process and workers sampled apart.

    .venv/bin/python benchmarks/memory.py --json results/memory.json                      # 1000 and 1000
    .venv/bin/python benchmarks/memory.py --resets 200 --episodes 20 --tasks drawer       # a quick look

Resets: ``make_env(task, obs_type="pixels_agent_pos")`` (so each reset renders the head camera), then
``--resets`` resets on seeds 0, 1, …, RSS read every ``--resets / 20`` resets after ``WARMUP_RESETS``.
Generation: ``datagen.generate`` of ``--episodes`` drawer layouts from the bundled demo (``--localisation``,
224² RGB, LeRobot format, ``--workers`` local processes) into a temporary folder, with the RSS of this
process (which writes the LeRobot dataset) and of each worker read every ``--sample-s`` seconds beside the
number of finished episodes, kept while every worker is alive (a worker starting or exiting is not a trend).
For each series it prints the first and last reading and the growth per 1000 (resets or episodes) of a
least-squares line through the readings after the first 10% of the run: a flat run shows a growth near 0 MB.
Readings are ``psutil``'s ``memory_info().rss``.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

WARMUP_RESETS: int = 20
"""Resets before the first reading: the renderer's buffers and the first layouts' allocations settle."""
MB: float = 1024.0**2


def growth_per_1000(x: list[float], rss_mb: list[float]) -> float:
    """MB per 1000 units of ``x`` of the least-squares line through the readings past the first 10% of
    ``x``'s range (0 with fewer than 3 such readings)."""
    xa, ya = np.asarray(x, dtype=float), np.asarray(rss_mb, dtype=float)
    if len(xa) == 0:
        return 0.0
    keep = xa >= xa.min() + 0.1 * (xa.max() - xa.min())
    if np.count_nonzero(keep) < 3 or np.ptp(xa[keep]) == 0:
        return 0.0
    return float(np.polyfit(xa[keep], ya[keep], 1)[0] * 1000.0)


def series(x: list[float], rss_mb: list[float]) -> dict[str, Any]:
    return {
        "x": x,
        "rss_mb": [round(v, 1) for v in rss_mb],
        "first_mb": round(rss_mb[0], 1) if rss_mb else None,
        "last_mb": round(rss_mb[-1], 1) if rss_mb else None,
        "growth_mb_per_1000": round(growth_per_1000(x, rss_mb), 2),
    }


def resets(task: str, n: int) -> dict[str, Any]:
    """RSS of this process over ``n`` resets of ``task``'s env (head camera rendered at each)."""
    import psutil

    import okami_envs

    me = psutil.Process()
    env = okami_envs.make_env(task, obs_type="pixels_agent_pos")
    every = max(1, n // 20)
    xs: list[float] = []
    ys: list[float] = []
    t0 = time.perf_counter()
    for i in range(WARMUP_RESETS + n):
        env.reset(seed=i)
        k = i - WARMUP_RESETS + 1
        if k > 0 and (k % every == 0 or k == 1):
            xs.append(float(k))
            ys.append(me.memory_info().rss / MB)
    env.close()
    return {"task": task, "resets": n, "wall_s": round(time.perf_counter() - t0, 1), **series(xs, ys)}


def generation(episodes: int, workers: int, localisation: str, sample_s: float) -> dict[str, Any]:
    """RSS of this process and of the workers over one ``episodes``-long drawer generation run."""
    import psutil

    from datagen import store
    from datagen.config import GenerateConfig
    from datagen.generate import generate
    from okami_envs.human.bundled import default_demo
    from okami_expert.planner import Planner

    plan = Planner().plan_file(default_demo("drawer", show_progress=False))
    me = psutil.Process()
    samples: list[tuple[float, int, float, list[float]]] = []
    stop = threading.Event()
    with tempfile.TemporaryDirectory(prefix="okami_memory_") as tmp:
        out = Path(tmp) / "drawer"
        cfg = GenerateConfig(
            task="drawer", out=out, episodes=episodes, workers=workers, localisation=localisation, video_episodes=0
        )

        def sample() -> None:
            t0 = time.perf_counter()
            while not stop.wait(sample_s):
                done = len(list(store.episodes_dir(out).glob("seed_*.json"))) if store.episodes_dir(out).is_dir() else 0
                kids = [c.memory_info().rss / MB for c in me.children(recursive=True) if c.is_running()]
                samples.append((time.perf_counter() - t0, done, me.memory_info().rss / MB, kids))

        th = threading.Thread(target=sample, daemon=True)
        th.start()
        t0 = time.perf_counter()
        try:
            summary = generate(cfg, plan=plan, show_progress=True)
        finally:
            stop.set()
            th.join()
        wall = time.perf_counter() - t0
    n_workers = max((len(s[3]) for s in samples), default=0)
    during = [s for s in samples if s[3] and len(s[3]) == n_workers]  # while every worker ran (not start or exit)
    xs = [float(s[1]) for s in during]
    worker_max = [max(s[3]) for s in during]
    return {
        "task": "drawer",
        "episodes": episodes,
        "workers": workers,
        "localisation": localisation,
        "successes": summary["successes"],
        "frames_kept": summary["frames_kept"],
        "wall_s": round(wall, 1),
        "main": series(xs, [s[2] for s in during]),
        "largest_worker": series(xs, worker_max),
        "workers_seen": n_workers,
    }


def main(argv: list[str] | None = None) -> int:
    from okami_envs.cli import write_json
    from okami_envs.tasks import TASKS

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", default=["drawer", "salt"], choices=sorted(TASKS))
    p.add_argument("--resets", type=int, default=1000, help="resets per task (0: skip)")
    p.add_argument("--episodes", type=int, default=1000, help="episodes of the generation run (0: skip)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--localisation", default="vision")
    p.add_argument("--sample-s", type=float, default=5.0, help="seconds between readings of the generation run")
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)
    if args.resets < 0 or args.episodes < 0 or args.workers < 1 or args.sample_s <= 0:
        p.error("--resets and --episodes must be >= 0, --workers >= 1, --sample-s > 0")
    doc: dict[str, Any] = {"resets": [], "generation": None}
    print("| run | units | first RSS | last RSS | growth per 1000 | wall |")
    print("| --- | --- | --- | --- | --- | --- |")
    for task in args.tasks if args.resets else []:
        r = resets(task, args.resets)
        doc["resets"].append(r)
        print(
            f"| {task} resets | {r['resets']} | {r['first_mb']:.0f} MB | {r['last_mb']:.0f} MB "
            f"| {r['growth_mb_per_1000']:+.1f} MB | {r['wall_s']:.0f} s |",
            flush=True,
        )
    if args.episodes:
        g = generation(args.episodes, args.workers, args.localisation, args.sample_s)
        doc["generation"] = g
        for name in ("main", "largest_worker"):
            s = g[name]
            print(
                f"| generation ({g['localisation']}), {name.replace('_', ' ')} | {g['episodes']} episodes "
                f"| {s['first_mb']} MB | {s['last_mb']} MB | {s['growth_mb_per_1000']:+.1f} MB | {g['wall_s']:.0f} s |"
            )
        print(f"generation: {g['successes']}/{g['episodes']} succeeded, {g['frames_kept']} frames kept")
    if args.json:
        write_json(args.json, doc)
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
