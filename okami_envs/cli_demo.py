"""``okami-demo``: a short scripted rollout that shows the env suite working end to end.

It resets ``Okami<Task>-v0`` on a seeded random layout, drives the robot with the ground-truth scripted
policy of :mod:`okami_envs.scripted` (close the drawer with a fist, or pick up the salt bottle and
pour) through :func:`okami_envs.rollout.rollout`, writes an mp4 (third-person view | head camera) and
prints whether the task succeeded. The scripts read simulator truth: a check of the envs, not a method.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

import numpy as np


def _frame(env) -> np.ndarray:
    third = env.render()
    head = env.unwrapped.render_camera(width=third.shape[0], height=third.shape[0])["rgb"]
    return np.concatenate([third, head], axis=1)


def main(argv: list[str] | None = None) -> int:
    from okami_envs.cli import ArgumentParser, non_negative_int, positive_int
    from okami_envs.scripted import ScriptedPolicy

    p = ArgumentParser(prog="okami-demo", description=__doc__.splitlines()[0])
    p.add_argument("--task", choices=sorted(ScriptedPolicy.SCRIPTS), default="drawer")
    p.add_argument("--seed", type=non_negative_int, default=0, help="layout seed of the first episode")
    p.add_argument("--episodes", type=positive_int, default=1)
    p.add_argument("--out", type=Path, default=Path("out/demo"), help="output folder (mp4 + results.json)")
    p.add_argument("--no-video", action="store_true")
    args = p.parse_args(argv)

    import gymnasium as gym

    import okami_envs
    from okami_envs.cli import OutputError, check_writable, usage_error, write_json
    from okami_envs.rollout import rollout
    from okami_envs.video import write_mp4

    try:
        check_writable(args.out, "--out", is_dir=True)
    except OutputError as e:
        return usage_error(p.prog, e)
    env_id = okami_envs.TASKS[args.task].env_id
    t0 = time.perf_counter()
    env = gym.make(env_id, obs_type="state", render_mode="rgb_array")
    policy = ScriptedPolicy(env)
    results = []
    for ep in range(args.episodes):
        seed = args.seed + ep
        frames: list[np.ndarray] = []

        def keep(t: int, obs: Any, action: np.ndarray, info: dict[str, Any], frames: list[np.ndarray] = frames) -> None:
            frames.append(_frame(env))

        episode = rollout(env, policy, seed, on_step=None if args.no_video else keep)
        info, ok = episode.final_info, episode.success
        results.append(
            {
                "seed": seed,
                "success": ok,
                "outcome": episode.outcome.name.lower(),
                "steps": episode.steps,
                **episode.metrics(),
            }
        )
        task = policy.env.task  # the unwrapped env's
        what = f"{task.instruction}: {'yes' if ok else 'no'} ({task.summary(info)})"
        line = f"episode {ep} seed {seed}: {what}"
        if frames:
            line += f" -> {write_mp4(args.out / f'{args.task}_seed{seed}.mp4', frames, fps=20)}"
        print(line, flush=True)
    env.close()
    rate = float(np.mean([r["success"] for r in results]))
    write_json(args.out / "results.json", {"task": args.task, "success_rate": rate, "episodes": results})
    print(
        f"{env_id}: {sum(r['success'] for r in results)}/{len(results)} succeeded in {time.perf_counter() - t0:.1f} "
        f"s; results in {args.out / 'results.json'}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
