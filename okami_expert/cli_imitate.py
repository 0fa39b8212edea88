"""``okami-imitate``: plan from one human demo, then imitate it on seeded random layouts.

    okami-imitate --task drawer                                   # the bundled demo, 50 layouts, with vision
    okami-imitate --task salt --demo demos/salt.hdf5 --episodes 20 --no-vision --method orion \\
                  --video out/salt.mp4 --json out/salt.json

Prints the success rate with a 95% (Wilson) interval and the failure reasons; writes a video of the
first episodes (third-person view) and, with ``--json``, ``{"success_rate", "ci95", "episodes": [{"seed",
"success", "reason"}, …]}``.
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any


def wilson_ci95(k: int, n: int) -> tuple[float, float]:
    """95% Wilson score interval of a success rate k/n."""
    if n == 0:
        return (0.0, 1.0)
    z = 1.959963984540054
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def reason_kind(reason: str) -> str:
    """A failure reason without its numbers, for counting ("… misses the warped end pose by # m")."""
    import re

    return re.sub(r"-?\d+(\.\d+)?", "#", reason)


def run_episodes(task: str, plan, episodes: int, seed: int, vision: bool, method: str, video: Path | None = None,
                 video_episodes: int = 3, show_progress: bool = True) -> dict[str, Any]:
    import numpy as np
    from tqdm import tqdm

    import okami_envs
    from okami_expert.expert import OkamiExpert

    from okami_envs.tasks import TASKS

    max_steps = int(TASKS[task].max_episode_steps)
    env = okami_envs.make_env(task, obs_type="state", render_mode="rgb_array" if video else None)
    expert = OkamiExpert(plan, env, vision=vision, method=method)
    rows, frames = [], []
    t0 = time.perf_counter()
    for ep in tqdm(range(episodes), desc=f"{method}{'' if vision else ' (no vision)'} {task}", unit="episode", disable=not show_progress or None):
        s = seed + ep
        obs, info = env.reset(seed=s)
        expert.reset(obs)
        for t in range(max_steps):
            obs, _, terminated, truncated, info = env.step(expert.act(obs))
            if video and ep < video_episodes and t % 2 == 0:
                frames.append(env.render())
            if terminated:
                reason = "success"
                break
            if expert.done and expert.reason != "plan complete":
                reason = expert.reason
                break
        else:
            reason = "plan complete, task not done" if expert.done else "time limit"
        success = bool(info.get("is_success", False))
        metrics = {k: round(float(v), 4) for k, v in info.items() if isinstance(v, (int, float, np.floating, np.integer, bool)) and k != "is_success"}
        rows.append({"seed": s, "success": success, "reason": "success" if success else reason, "steps": t + 1,
                     "mirrored": bool(expert.info.get("expert_mirrored")), "final": metrics})
    wall = time.perf_counter() - t0
    if video and frames:
        from okami_envs.video import write_mp4

        write_mp4(video, np.stack(frames), fps=10)
    env.close()
    k = sum(r["success"] for r in rows)
    return {"task": task, "method": method, "vision": vision, "success_rate": k / len(rows), "ci95": list(wilson_ci95(k, len(rows))),
            "episodes": rows, "wall_s": round(wall, 1), "ik_ms_per_step": round(1000 * expert.ik_time_s / max(expert.ik_calls, 1), 3)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="okami-imitate", description=__doc__.splitlines()[0])
    p.add_argument("--task", required=True)
    p.add_argument("--demo", type=Path, default=None, help="demo file; default: the bundled demo of the task (recorded on first use)")
    p.add_argument("--plan", type=Path, default=None, help="a plan directory (okami-plan) instead of planning from the demo")
    p.add_argument("--episodes", type=int, default=50)
    p.add_argument("--seed", type=int, default=0, help="first layout seed; episode i uses seed + i")
    p.add_argument("--no-vision", action="store_true", help="ground-truth object poses instead of the head camera")
    p.add_argument("--method", choices=["okami", "orion"], default="okami")
    p.add_argument("--video", type=Path, default=None, help="mp4 of the first 3 episodes")
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)
    os.environ.setdefault("MUJOCO_GL", "egl")

    from okami_envs.human.demo_file import DemoFileError
    from okami_envs.tasks import TASKS
    from okami_expert.plan import PlanError, load_plan
    from okami_expert.planner import MasksMissing, Planner

    if args.task not in TASKS:
        print(f"okami-imitate: unknown task {args.task!r}; valid: {sorted(TASKS)}", file=sys.stderr)
        return 2
    try:
        if args.plan:
            plan = load_plan(args.plan)
        else:
            if args.demo is None:
                from okami_envs.human.record import default_demo

                args.demo = default_demo(args.task)
            plan = Planner().plan_file(args.demo)
    except (DemoFileError, MasksMissing, PlanError, ValueError) as e:
        print(f"okami-imitate: {e}", file=sys.stderr)
        return 2
    res = run_episodes(args.task, plan, args.episodes, args.seed, not args.no_vision, args.method, args.video)
    res["demo"] = str(args.demo or plan.demo.get("path"))
    n = len(res["episodes"])
    k = sum(r["success"] for r in res["episodes"])
    lo, hi = res["ci95"]
    print(f"{args.method} {'with' if not args.no_vision else 'without'} vision, {args.task}: {k}/{n} = {100 * res['success_rate']:.0f}% "
          f"(95% CI {100 * lo:.0f}–{100 * hi:.0f}%), {res['wall_s']} s, IK {res['ik_ms_per_step']} ms per control step")
    fails = collections.Counter(reason_kind(r["reason"]) for r in res["episodes"] if not r["success"])
    for reason, c in fails.most_common():
        print(f"  {c:3d} × {reason}")
    if args.video:
        print(f"video: {args.video}")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
