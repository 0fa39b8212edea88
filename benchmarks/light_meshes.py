"""What the light display meshes change, per task: triangles drawn, the time to simplify them once, and
how the head camera's view of the robot and the physics compare with the full meshes.

    .venv/bin/python benchmarks/light_meshes.py [--tasks drawer salt] [--seed 3] [--json out/light.json]

For each task, a ``visual_meshes="light"`` and a ``"full"`` env are reset to layout ``--seed`` and driven by the
same 30 actions (the arms and hands swinging about the ready posture, so the hands are in view); then:
  * triangles of the meshes the cameras draw, light and full
  * seconds to simplify every display mesh with an empty cache (a temporary ``$OKAMI_CACHE``)
  * the largest |qpos| difference over the 30 steps (0 = the same physics)
  * the robot's pixels in the 224² head camera: IoU of the two masks, and the depth difference on the pixels
    both call robot (median and 95th percentile, mm)
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

import okami_envs  # noqa: E402
from okami_envs.env import ROBOT_ID  # noqa: E402


def simplify_seconds() -> float:
    """Wall time of simplifying every display mesh of the robot scene with an empty mesh cache, s."""
    from okami_envs import scene, visual_meshes

    spec = scene.robot_scene_spec()
    before = os.environ.get("OKAMI_CACHE")
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["OKAMI_CACHE"] = tmp
        try:
            t = time.perf_counter()
            visual_meshes.lighten(spec)
            return time.perf_counter() - t
        finally:
            if before is None:
                os.environ.pop("OKAMI_CACHE")
            else:
                os.environ["OKAMI_CACHE"] = before


def run(task: str, mode: str, seed: int) -> tuple[np.ndarray, dict[str, Any], int]:
    """(qpos per step, the last rgbd observation, triangles drawn) for one mesh mode."""
    env = okami_envs.make_env(task, obs_type="rgbd", visual_meshes=mode)
    env.reset(seed=seed)
    a0 = env.agent_pos().astype(np.float64)
    qpos = []
    obs: dict[str, Any] = {}
    for k in range(30):
        swing = np.sin(k / 8.0) * np.r_[np.full(14, 0.15), np.full(12, 0.5)]
        obs, *_ = env.step(np.clip(a0 + swing, env.action_space.low, env.action_space.high))
        qpos.append(env.data.qpos.copy())
    m = env.model
    drawn = (m.geom_type == mujoco.mjtGeom.mjGEOM_MESH) & (m.geom_group < 3)
    triangles = int(m.mesh_facenum[m.geom_dataid[drawn]].sum())
    env.close()
    return np.array(qpos), obs, triangles


def compare(task: str, seed: int) -> dict[str, Any]:
    q_full, obs_full, tri_full = run(task, "full", seed)
    q_light, obs_light, tri_light = run(task, "light", seed)
    a = obs_full["segmentation"]["robotview"] == ROBOT_ID
    b = obs_light["segmentation"]["robotview"] == ROBOT_ID
    both = a & b
    dd_mm = 1e3 * np.abs(obs_full["depth"]["robotview"] - obs_light["depth"]["robotview"])[both]
    return {
        "task": task,
        "seed": seed,
        "triangles_full": tri_full,
        "triangles_light": tri_light,
        "qpos_max_diff": float(np.abs(q_full - q_light).max()),
        "robot_px_full": int(a.sum()),
        "robot_px_light": int(b.sum()),
        "robot_mask_iou": float(both.sum() / max((a | b).sum(), 1)),
        "depth_diff_mm_median": float(np.median(dd_mm)) if both.any() else None,
        "depth_diff_mm_p95": float(np.percentile(dd_mm, 95)) if both.any() else None,
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", default=["drawer", "salt"])
    p.add_argument("--seed", type=int, default=3)
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)

    first_s = simplify_seconds()
    print(f"simplifying every display mesh with an empty cache: {first_s:.1f} s")
    print(
        "| task | layout | triangles full → light | max qpos diff | robot px full / light | mask IoU "
        "| depth diff median / p95 |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- |")
    rows = []
    for task in args.tasks:
        r = compare(task, args.seed)
        rows.append(r)
        print(
            f"| {task} | {r['seed']} | {r['triangles_full']} → {r['triangles_light']} | {r['qpos_max_diff']:.3g} | "
            f"{r['robot_px_full']} / {r['robot_px_light']} | {r['robot_mask_iou']:.3f} | "
            f"{r['depth_diff_mm_median']:.1f} / {r['depth_diff_mm_p95']:.1f} mm |"
        )
    if args.json:
        from okami_envs.cli import write_json

        write_json(args.json, {"simplify_s": first_s, "tasks": rows})
    return 0


if __name__ == "__main__":
    sys.exit(main())
