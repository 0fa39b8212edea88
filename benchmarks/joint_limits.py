"""Which arm joints sit at a limit, per plan step, in OKAMI episodes: a diagnostic for failures where the
retargeted motion cannot follow the demo (salt demonstrator 2's pour, for one).

    .venv/bin/python benchmarks/joint_limits.py --task salt --demonstrators 1 2 --episodes 10 --seed 5000

Plans from the bundled noise-1 demo of each demonstrator, runs the OKAMI expert (``--localisation``, default
vision) on layouts ``--seed`` … ``--seed + --episodes - 1``, and after every control step reads the arm's
measured joint positions (``qpos``). A joint is at a limit within ``LIMIT_MARGIN_RAD`` of either end of its
range. Prints, per demonstrator and plan step (the expert's ``step_i`` when the step was taken), the share of
control steps with any joint at a limit in the successful and in the failed episodes, and the joint most
often there.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

LIMIT_MARGIN_RAD: float = 0.02
"""How close to either end of its range a joint counts as at its limit."""


def at_limits(q_rad: np.ndarray, limits_rad: np.ndarray, margin_rad: float = LIMIT_MARGIN_RAD) -> np.ndarray:
    """(n,) bool: which of the joints ``q_rad`` (n,) lie within ``margin_rad`` of their ``limits_rad`` (n, 2)."""
    return (q_rad - limits_rad[:, 0] < margin_rad) | (limits_rad[:, 1] - q_rad < margin_rad)


def run(task: str, demonstrator: int, seeds: list[int], localisation: str) -> list[dict[str, Any]]:
    """One record per episode: success and, per plan step, control steps and joint names at a limit."""
    import okami_envs
    from okami_envs import robot as gr1
    from okami_envs.human.bundled import default_demo
    from okami_expert.expert import OkamiExpert
    from okami_expert.planner import Planner

    plan = Planner().plan_file(default_demo(task, demonstrator=demonstrator, show_progress=False))
    env = okami_envs.make_env(task, obs_type="state")
    e = env.unwrapped
    limits = e.index.arm_limits_rad
    names = [n.removeprefix("robot0_") for n in gr1.ARM_JOINTS]
    expert = OkamiExpert(plan, env, localisation=localisation, method="okami")  # reset by each rollout
    out = []
    for seed in seeds:
        steps, ep = _limits_per_step(env, expert, seed, limits, names)
        out.append(
            {
                "seed": seed,
                "success": bool(ep.success),
                "steps": steps,
                "segments": [s.segment_type for s in plan.steps],
            }
        )
    env.close()
    return out


def _limits_per_step(env: Any, expert: Any, seed: int, limits: np.ndarray, names: list[str]) -> tuple[dict, Any]:
    """Roll ``expert`` out on layout ``seed``: per plan step, control steps, those with a joint at a limit, and
    how often each joint was there; and the episode."""
    from okami_envs.rollout import rollout

    e = env.unwrapped
    steps: dict[int, dict[str, Any]] = {}

    def on_step(t: int, obs: Any, action: Any, info: dict) -> None:
        s = steps.setdefault(int(expert.step_i), {"control_steps": 0, "at_limit": 0, "joints": Counter()})
        s["control_steps"] += 1
        at = at_limits(e.data.qpos[e.index.arm_qpos], limits)
        if at.any():
            s["at_limit"] += 1
            s["joints"].update(names[i] for i in np.flatnonzero(at))

    ep = rollout(env, expert, seed, on_step=on_step)
    return {k: {**s, "joints": dict(s["joints"])} for k, s in steps.items()}, ep


def summarise(episodes: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per plan step: the share of control steps at a limit in successes and in failures, and the joint most
    often at a limit."""
    rows = []
    for k in sorted({k for ep in episodes for k in ep["steps"]}):
        row: dict[str, Any] = {"step": k}
        joints: Counter[str] = Counter()
        for label, ok in (("successes", True), ("failures", False)):
            eps = [ep["steps"][k] for ep in episodes if ep["success"] is ok and k in ep["steps"]]
            n = sum(s["control_steps"] for s in eps)
            row[label] = None if n == 0 else sum(s["at_limit"] for s in eps) / n
            for s in eps:
                joints.update(s["joints"])
        row["joint"] = joints.most_common(1)[0][0] if joints else "—"
        rows.append(row)
    return rows


def main(argv: list[str] | None = None) -> int:
    from okami_envs.cli import write_json
    from okami_envs.tasks import TASKS

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--task", default="salt", choices=sorted(TASKS))
    p.add_argument("--demonstrators", type=int, nargs="+", default=[1, 2])
    p.add_argument("--episodes", type=int, default=10)
    p.add_argument("--seed", type=int, default=5000)
    p.add_argument("--localisation", default="vision")
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)
    if args.episodes < 1:
        p.error("--episodes must be at least 1")
    seeds = list(range(args.seed, args.seed + args.episodes))
    doc: dict[str, Any] = {"task": args.task, "seeds": seeds, "localisation": args.localisation, "demonstrators": {}}
    print("| demonstrator | successes | plan step | segment | at a limit, successes | at a limit, failures | joint |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    pct = lambda v: "—" if v is None else f"{100 * v:.0f}%"  # noqa: E731
    for d in args.demonstrators:
        eps = run(args.task, d, seeds, args.localisation)
        rows = summarise(eps)
        doc["demonstrators"][d] = {"episodes": eps, "summary": rows}
        k_ok = sum(ep["success"] for ep in eps)
        segments = eps[0]["segments"]
        for r in rows:
            seg = segments[r["step"]] if r["step"] < len(segments) else "done"
            print(
                f"| {d} | {k_ok}/{len(eps)} | {r['step']} | {seg} | {pct(r['successes'])} | {pct(r['failures'])} "
                f"| {r['joint']} |",
                flush=True,
            )
    if args.json:
        write_json(args.json, doc)
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
