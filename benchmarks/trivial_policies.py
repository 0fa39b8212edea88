"""Success of policies that should never succeed: uniform random actions, holding still, replaying the
ready posture — on seeded random layouts of every task.

    .venv/bin/python benchmarks/trivial_policies.py [--episodes 50] [--tasks salt drawer] [--json out/trivial.json]

Target (issue "A sound foundation"): ≤ 2% success for each policy on each task. An episode that ends
with the physics unstable counts as a failure and is counted apart.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

POLICIES: tuple[str, ...] = ("random", "hold", "ready")


def _actions(policy: str, env, seed: int):
    """An endless stream of (26,) actions of ``policy``; ``random`` draws from an rng seeded per episode."""
    import okami_envs.robot as gr1

    rng = np.random.default_rng(100 + seed)
    lo, hi = env.action_space.low, env.action_space.high
    first = env.unwrapped.agent_pos().copy()
    while True:
        if policy == "random":
            yield rng.uniform(lo, hi).astype(np.float32)
        elif policy == "hold":
            yield first
        else:
            yield gr1.READY_ACTION


def run(task: str, policy: str, episodes: int) -> dict:
    import gymnasium as gym
    from tqdm import tqdm

    import okami_envs

    env = gym.make(okami_envs.TASKS[task].env_id, obs_type="state")
    wins, unstable = 0, 0
    for seed in tqdm(range(episodes), desc=f"{task} {policy}", unit="episode", leave=False, disable=None):
        env.reset(seed=seed)
        info: dict = {}
        for a in _actions(policy, env, seed):
            _, _, terminated, truncated, info = env.step(a)
            if terminated or truncated:
                break
        wins += bool(info.get("is_success", False))
        unstable += bool(info.get("physics_unstable", False))
    env.close()
    return {"task": task, "policy": policy, "episodes": episodes, "successes": wins, "physics_unstable": unstable}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=50, help="layouts per task and policy (seeds 0…N-1)")
    p.add_argument("--tasks", nargs="+", default=["salt", "drawer"])
    p.add_argument("--policies", nargs="+", default=list(POLICIES), choices=POLICIES)
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)
    rows = [run(t, pol, args.episodes) for t in args.tasks for pol in args.policies]
    print("| task | policy | success | physics unstable |\n| --- | --- | --- | --- |")
    worst = 0.0
    for r in rows:
        rate = r["successes"] / r["episodes"]
        worst = max(worst, rate)
        print(
            f"| {r['task']} | {r['policy']} | {r['successes']}/{r['episodes']} = {100 * rate:.0f}% | "
            f"{r['physics_unstable']} |"
        )
    print(f"worst success rate {100 * worst:.0f}% (target ≤ 2%): {'met' if worst <= 0.02 else 'NOT met'}")
    if args.json:
        from okami_envs.cli import write_json

        write_json(Path(args.json), rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
