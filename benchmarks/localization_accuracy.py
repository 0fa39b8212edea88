"""Test-time localisation accuracy: the plan's object clouds registered to new layouts, against the sim.

    .venv/bin/python benchmarks/localization_accuracy.py                       # drawer + salt, demonstrators 1–3,
    layouts 1–30
    .venv/bin/python benchmarks/localization_accuracy.py --tasks drawer --demonstrators 2 --seeds 30 --json out/loc.json

For each demo (layout = seed 0; the bundled-demo cache, recorded on first use) and each
layout seed, every task-relevant object's first cloud in the plan is localised as the expert does at
step 0 — in each ``--localisations`` mode (vision: head-camera RGB-D + robot model; oracle-masks: + the
renderer's segmentation; ground-truth: the simulator's state), with ``--distractors`` clutter objects —
and compared with the true motion
of the object from the demo's layout to this one: the position error (m) of the object's origin moved
by the estimate, and, for objects with a yaw (not axisymmetric), the yaw error (deg).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")


def first_clouds(plan) -> dict[str, np.ndarray]:
    """Each object's first cloud in the plan, as the expert localises with it
    (:func:`okami_expert.expert.localisation_cloud`: the cabinet without its drawer)."""
    from okami_expert.expert import localisation_cloud

    out = {}
    for step in plan.steps:
        for role, name in (("target", step.target_object), ("reference", step.reference_object)):
            if name and name not in out:
                out[name] = localisation_cloud(step, role)
    return out


def main(argv: list[str] | None = None) -> int:
    from tqdm import tqdm

    import okami_envs
    from okami_envs.human.bundled import default_demo
    from okami_expert.localization import LOCALISATIONS, NotVisible, make_localiser
    from okami_expert.planner import Planner
    from okami_expert.registration import vertical_axis

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", default=["drawer", "salt"])
    p.add_argument("--demonstrators", nargs="+", type=int, default=[1, 2, 3])
    p.add_argument("--seeds", type=int, default=30, help="layouts 1 … N (0 is the demo's own)")
    p.add_argument("--localisations", nargs="+", choices=LOCALISATIONS, default=list(LOCALISATIONS))
    p.add_argument("--distractors", type=int, default=0)
    p.add_argument("--json", default=None)
    args = p.parse_args(argv)

    rows = []
    for task in args.tasks:
        env = okami_envs.make_env(task, obs_type="state", distractors=args.distractors)
        e = env.unwrapped
        for demonstrator in args.demonstrators:
            path = default_demo(task, 0.0, show_progress=False, demonstrator=demonstrator)
            plan = Planner().plan_file(path)
            clouds = {n: np.asarray(c, dtype=np.float64) for n, c in first_clouds(plan).items()}
            env.reset(seed=0)
            T_demo = {n: e.object_pose(n) for n in clouds}
            symmetric = {n: vertical_axis(c) is not None for n, c in clouds.items()}
            for seed in tqdm(range(1, args.seeds + 1), desc=f"{task} demonstrator {demonstrator}", unit="layout"):
                env.reset(seed=seed)
                # fresh per layout, as the expert's are per episode: a localiser searches near its last estimate
                localisers = {mode: make_localiser(mode, e, plan) for mode in args.localisations}
                for name, cloud in clouds.items():
                    truth = e.object_pose(name) @ np.linalg.inv(T_demo[name])
                    o = T_demo[name][:3, 3]
                    for kind, loc in localisers.items():
                        try:
                            D = loc.delta(name, cloud)
                        except NotVisible as err:
                            rows.append(
                                {
                                    "task": task,
                                    "demonstrator": demonstrator,
                                    "seed": seed,
                                    "object": name,
                                    "localiser": kind,
                                    "error": str(err),
                                }
                            )
                            continue
                        pos = float(np.linalg.norm(D[:3, :3] @ o + D[:3, 3] - (truth[:3, :3] @ o + truth[:3, 3])))
                        yaw = float(
                            np.degrees(
                                abs(
                                    np.angle(
                                        np.exp(
                                            1j * (np.arctan2(D[1, 0], D[0, 0]) - np.arctan2(truth[1, 0], truth[0, 0]))
                                        )
                                    )
                                )
                            )
                        )
                        rows.append(
                            {
                                "task": task,
                                "demonstrator": demonstrator,
                                "seed": seed,
                                "object": name,
                                "localiser": kind,
                                "pos_err_m": pos,
                                "yaw_err_deg": None if symmetric[name] else yaw,
                            }
                        )
        env.close()

    print(
        f"{'task':7s} {'object':8s} {'localiser':13s} {'demo':>4s} {'n':>3s}  position error (m): median / p90 / max  "
        " yaw error (deg): median / p90 / max   > 2 cm or > 5°"
    )
    keys = sorted({(r["task"], r["object"], r["localiser"], r["demonstrator"]) for r in rows})
    for task, obj, kind, dem in keys:
        sel = [
            r
            for r in rows
            if (r["task"], r["object"], r["localiser"], r["demonstrator"]) == (task, obj, kind, dem)
            and "pos_err_m" in r
        ]
        lost = sum(
            1
            for r in rows
            if (r["task"], r["object"], r["localiser"], r["demonstrator"]) == (task, obj, kind, dem) and "error" in r
        )
        pe = np.array([r["pos_err_m"] for r in sel])
        ye = np.array([r["yaw_err_deg"] for r in sel if r["yaw_err_deg"] is not None])
        bad = sum(1 for r in sel if r["pos_err_m"] > 0.02 or (r["yaw_err_deg"] or 0.0) > 5.0)
        yaw_txt = (
            f"{np.median(ye):5.1f} / {np.percentile(ye, 90):5.1f} / {ye.max():5.1f}"
            if len(ye)
            else "   (axisymmetric: no yaw)"
        )
        print(
            f"{task:7s} {obj:8s} {kind:13s} {dem:4d} {len(sel):3d}  {np.median(pe):.4f} / {np.percentile(pe, 90):.4f} "
            f"/ {pe.max():.4f}          "
            f"{yaw_txt:26s}            {bad}{f' (+{lost} not visible)' if lost else ''}"
        )
    if args.json:
        from okami_envs.cli import write_json

        write_json(Path(args.json), rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
