"""Where a Salt episode's physics time goes, and what MuJoCo solver settings change it (one episode each).

    .venv/bin/python benchmarks/salt_physics_probe.py                         # the settings as shipped
    .venv/bin/python benchmarks/salt_physics_probe.py --variants as-is iterations=8 cone=0 impratio=1
    .venv/bin/python benchmarks/salt_physics_probe.py --variants grain_condim=3 as-is  # grains with friction
    .venv/bin/python benchmarks/salt_physics_probe.py --variants collision_hull_vertices=none as-is --seeds 5000 5001
    .venv/bin/python benchmarks/salt_physics_probe.py --variants as-is enableflags=0  # multi-CCD contacts off

Runs the OKAMI expert (ground-truth localisation) from the bundled noise-1 salt demo on each layout of
``--seeds`` (default 5000) once per variant, the variants of a layout one after the other. A variant is a
``model.opt`` field set after ``make_env``; or, for ``grain_condim``, the contact dimension of the grains and
of the bottle's inside (3 gives them friction, as before they were made frictionless); or, for
``collision_hull_vertices``, an env of its own whose colliding meshes' hulls keep at most that many vertices
(``none``: the hulls as shipped; ``okami_envs.collision_hulls``). Prints per layout and variant:
wall time, control steps, physics ms per control step (mean; median before the first step whose cost exceeds
3× the first 20 steps' median, and its 5th–95th percentile after), the collision detection's and the
constraint solver's shares of ``mj_step`` (MuJoCo's own timers), Newton iterations per substep at the end of
each step (median / max), success and grains in the bowl. A probe, not a success rate: a variant must be
re-measured on the tables.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")


PROBED_FIELDS: tuple[str, ...] = (
    "tolerance",
    "iterations",
    "ls_iterations",
    "noslip_iterations",
    "cone",
    "impratio",
    "enableflags",
    "ccd_iterations",
    "ccd_tolerance",
)
"""The ``model.opt`` fields a variant may set (each reset to its shipped value before the next variant);
``enableflags`` is the bit mask of ``mujoco.mjtEnableBit`` (shipped: 16, multi-CCD)."""
GRAIN_CONDIM: str = "grain_condim"
"""A variant that is not a ``model.opt`` field: ``condim`` of the grains and of the geoms only grains
touch (the bottle's inside; shipped: 1)."""
HULL: str = "collision_hull_vertices"
"""A variant that is an env keyword argument (``okami_envs.env.OkamiEnv``): the colliding meshes' hull size."""


def _timed_rollout(rollout, env, expert, seed: int):
    """One rollout with each control step's physics timed: (episode, ms per step, Newton iterations per
    step, the constraint solver's share of mj_step)."""
    import mujoco

    e = env.unwrapped
    ms: list[float] = []
    niter: list[int] = []
    acc = {"solver": 0.0, "collision": 0.0, "total": 0.0}
    physics_step = e._physics_step
    T = mujoco.mjtTimer

    def timed() -> None:
        timer = e.data.timer
        c0, k0, s0 = timer[T.mjTIMER_CONSTRAINT].duration, timer[T.mjTIMER_POS_COLLISION].duration, timer[0].duration
        t = time.perf_counter()
        physics_step()
        ms.append(1000 * (time.perf_counter() - t))
        acc["solver"] += timer[T.mjTIMER_CONSTRAINT].duration - c0
        acc["collision"] += timer[T.mjTIMER_POS_COLLISION].duration - k0
        acc["total"] += timer[0].duration - s0
        niter.append(int(e.data.solver_niter[0]))

    e._physics_step = timed
    try:
        ep = rollout(env, expert, seed)
    finally:
        e._physics_step = physics_step
    total = max(acc["total"], 1e-9)
    return ep, ms, niter, acc["solver"] / total, acc["collision"] / total


def main(argv: list[str] | None = None) -> int:
    import okami_envs
    from okami_envs.human.bundled import default_demo
    from okami_envs.objects import GRAIN_BIT
    from okami_envs.rollout import rollout
    from okami_expert.expert import OkamiExpert
    from okami_expert.planner import Planner

    fields = (*PROBED_FIELDS, GRAIN_CONDIM, HULL)
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, nargs="+", default=[5000])
    p.add_argument("--variants", nargs="+", default=["as-is"], help=f"as-is, or FIELD=VALUE with FIELD one of {fields}")
    args = p.parse_args(argv)
    for variant in args.variants:
        field = variant.split("=")[0]
        if variant != "as-is" and (variant.count("=") != 1 or field not in fields):
            p.error(f"variant {variant!r}: give as-is or FIELD=VALUE with FIELD one of {list(fields)}")

    plan = Planner().plan_file(default_demo("salt", show_progress=False))
    envs = {}

    def env_for(hull: str):
        """The env of a hull setting: "" the env's default, "none" the hulls as shipped, or a vertex count."""
        if hull not in envs:
            kw = {} if hull == "" else {"collision_hull_vertices": None if hull == "none" else int(hull)}
            envs[hull] = okami_envs.make_env("salt", obs_type="state", **kw)
        return envs[hull]

    e = env_for("").unwrapped
    shipped = {f: getattr(e.model.opt, f) for f in PROBED_FIELDS}
    grains = np.flatnonzero(e.model.geom_contype == GRAIN_BIT)  # the grains and the bottle's inside
    grain_condim = e.model.geom_condim[grains].copy()
    print(f"shipped opt: {shipped}, grain condim {set(grain_condim.tolist())}, substeps {e._substeps}, nv {e.model.nv}")
    print(
        "| layout | variant | wall s | steps | ms/step mean | ms/step before grasp | ms/step p5–p95 after "
        "| collision share | solver share | Newton it. median / max | success (grains) |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for seed in args.seeds:
        for variant in args.variants:
            field, value = variant.split("=") if variant != "as-is" else ("", "")
            env = env_for(value if field == HULL else "")
            m = env.unwrapped.model
            for f, v in shipped.items():
                setattr(m.opt, f, v)
            m.geom_condim[grains] = grain_condim
            if field == GRAIN_CONDIM:
                m.geom_condim[grains] = int(value)
            elif field in PROBED_FIELDS:
                setattr(m.opt, field, type(shipped[field])(float(value)))
            expert = OkamiExpert(plan, env, localisation="ground-truth", method="okami")
            t0 = time.perf_counter()
            ep, ms, niter, solver, collision = _timed_rollout(rollout, env, expert, seed)
            wall = time.perf_counter() - t0
            a = np.asarray(ms)
            base = float(np.median(a[:20]))
            onset = int(np.argmax(a > 3 * base)) if np.any(a > 3 * base) else len(a)
            after = a[onset:] if onset < len(a) else a[-1:]
            print(
                f"| {seed} | {variant} | {wall:.1f} | {ep.steps} | {a.mean():.1f} | {np.median(a[:onset]):.0f} | "
                f"{np.percentile(after, 5):.0f}–{np.percentile(after, 95):.0f} | {100 * collision:.0f}% | "
                f"{100 * solver:.0f}% | {int(np.median(niter))} / {max(niter)} | {ep.success} "
                f"({ep.metrics().get('grains_in_bowl', 0):.0f}) |",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
