"""IK cost of the OKAMI expert per control step, measured on whole episodes in one run.

    .venv/bin/python benchmarks/expert_ik_speed.py [--episodes 3]

Target (issue "Object-aware retargeting"): ≤ 1 ms of IK per control step on average. Also printed:
the share of the 50 ms control period that IK takes, the per-step-start cost (body retargeting of a
whole step + the reachability check) and one pink solve iteration.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

os.environ.setdefault("MUJOCO_GL", "egl")


def main(argv: list[str] | None = None) -> int:
    import okami_envs
    from okami_envs.human.bundled import default_demo
    from okami_envs.rollout import rollout
    from okami_expert.arm_ik import ArmTargets
    from okami_expert.expert import OkamiExpert
    from okami_expert.planner import Planner

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--tasks", nargs="+", default=["drawer", "salt"])
    args = p.parse_args(argv)
    worst = 0.0
    for task in args.tasks:
        plan = Planner().plan_file(default_demo(task, noise=0.0))
        env = okami_envs.make_env(task, obs_type="state")
        ex = OkamiExpert(plan, env, localisation="ground-truth")
        steps = 0
        for ep in range(args.episodes):
            steps += rollout(env, ex, seed=ep).steps
        per_step_ms = 1000 * ex.ik_time_s / max(ex.ik_calls, 1)
        # one pink iteration, isolated
        q = ex.kin.q_from_qpos(env.unwrapped.data.qpos)
        T = ex.kin.fk(q, "right_palm")
        T[:3, 3] += [0.01, 0.0, 0.0]
        n = 200
        t0 = time.perf_counter()
        for _ in range(n):
            ex.ik.solve(q, ArmTargets({"right": T}, {}, {}), ("right",), iters=1)
        one_iter_ms = 1000 * (time.perf_counter() - t0) / n
        worst = max(worst, per_step_ms)
        print(
            f"{task:7s} {args.episodes} episodes, {steps} control steps: IK {per_step_ms:.2f} ms per control step "
            f"({100 * per_step_ms / 50:.1f}% of the 50 ms period; target ≤ 1 ms: {per_step_ms / 1.0:.2f}× the target), "
            f"step start (body retargeting + reach check) {1000 * ex.begin_time_s / max(ex.begin_calls, 1):.0f} ms × "
            f"{ex.begin_calls}, one pink iteration {one_iter_ms:.3f} ms"
        )
        env.close()
    print("PASS" if worst <= 1.0 else "FAIL", f"(worst {worst:.2f} ms per control step)")
    return 0 if worst <= 1.0 else 1


if __name__ == "__main__":
    sys.exit(main())
