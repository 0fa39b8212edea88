"""``okami-demo``: a short scripted rollout that shows the env suite working end to end.

It resets ``Okami<Task>-v0`` on a seeded random layout, drives the robot with the ground-truth
scripted policy of :mod:`okami_envs.scripted` (close the drawer with a fist, or pick up the salt bottle
and pour), writes an mp4 (third-person view | head camera) and prints whether the task succeeded.
Until the OKAMI expert lands this is the project's main job.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

SCRIPTS = ("drawer", "salt")


def _script(env, task: str):
    from okami_envs import scripted

    return scripted.drawer_script(env) if task == "drawer" else scripted.SaltScript(env)


def _frame(env) -> np.ndarray:
    third = env.render()
    head = env.unwrapped.render_camera(width=third.shape[0], height=third.shape[0])["rgb"]
    return np.concatenate([third, head], axis=1)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="okami-demo", description=__doc__.splitlines()[0])
    p.add_argument("--task", choices=SCRIPTS, default="drawer")
    p.add_argument("--seed", type=int, default=0, help="layout seed of the first episode")
    p.add_argument("--episodes", type=int, default=1)
    p.add_argument("--out", type=Path, default=Path("out/demo"), help="output folder (mp4 + results.json)")
    p.add_argument("--no-video", action="store_true")
    args = p.parse_args(argv)

    import gymnasium as gym

    import okami_envs
    from okami_envs.video import write_mp4

    env_id = okami_envs.TASKS[args.task].env_id
    t0 = time.perf_counter()
    env = gym.make(env_id, obs_type="state", render_mode="rgb_array")
    results = []
    for ep in range(args.episodes):
        seed = args.seed + ep
        env.reset(seed=seed)
        script = _script(env.unwrapped, args.task)
        frames = [] if args.no_video else [_frame(env)]
        info: dict = {}
        steps = 0
        with tqdm(desc=f"{env_id} seed {seed}", unit="step", leave=False, disable=None) as bar:
            while not script.done:
                _, _, _, truncated, info = env.step(script.act(env.unwrapped))
                steps += 1
                bar.update()
                if not args.no_video:
                    frames.append(_frame(env))
                if truncated:
                    break
        ok = bool(info.get("is_success", False))
        metrics = {k: (float(v) if isinstance(v, (int, float, np.floating)) else v) for k, v in info.items()}
        results.append({"seed": seed, "success": ok, "steps": steps, **metrics})
        what = f"drawer closed: {'yes' if ok else 'no'} (still open {1000 * info['drawer_open_m']:.1f} mm)" if args.task == "drawer" else f"salt poured: {'yes' if ok else 'no'} ({info['grains_in_bowl']} grains in the bowl)"
        line = f"episode {ep} seed {seed}: {what}"
        if not args.no_video:
            video = write_mp4(args.out / f"{args.task}_seed{seed}.mp4", frames, fps=20)
            line += f" -> {video}"
        print(line, flush=True)
    env.close()
    args.out.mkdir(parents=True, exist_ok=True)
    rate = float(np.mean([r["success"] for r in results]))
    (args.out / "results.json").write_text(json.dumps({"task": args.task, "success_rate": rate, "episodes": results}, indent=2))
    print(f"{env_id}: {sum(r['success'] for r in results)}/{len(results)} succeeded in {time.perf_counter() - t0:.1f} s; results in {args.out / 'results.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
