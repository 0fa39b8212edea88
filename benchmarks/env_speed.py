"""Env speed, measured in one run on this machine (all ratios come from the same run).

Prints, per task:
  * env.step without cameras (obs_type='state'), ms
  * the raw physics of one control step of the same model (25 × mj_step), ms, and the ratio
  * env.reset, ms (no recompile; the target is ≤ 50 ms)
  * head-camera ms/frame at 224×224 for RGB, RGB-D and RGB-D + segmentation, and the env's build time, with
    the robot's light display meshes (the default) and with its full ones (``visual_meshes="full"``)
and, as a reference, robosuite's own env.step for the same robot with its stock JOINT_POSITION
controller (a bare table scene), so the controller overhead this suite removes is visible.

    .venv/bin/python benchmarks/env_speed.py [--steps 200]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

import okami_envs  # noqa: E402
from okami_envs import robot as gr1  # noqa: E402


def mean_ms(fn, n: int) -> float:
    """Mean wall time of ``fn()`` over ``n`` calls after one warm-up call, ms."""
    fn()  # warm-up
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n * 1e3


def bench_task(task: str, steps: int) -> dict[str, float]:
    env = okami_envs.make_env(task, obs_type="state")
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = [
        np.clip(gr1.READY_ACTION + rng.normal(0, 0.05, 26), env.action_space.low, env.action_space.high)
        for _ in range(steps)
    ]
    it = iter(actions * 2)
    step_ms = mean_ms(lambda: env.step(next(it)), steps)
    env.reset(seed=0)
    m, d = env.model, env.data
    physics_ms = mean_ms(lambda: mujoco.mj_step(m, d, nstep=env._substeps), steps)
    seeds = iter(range(10_000))
    reset_ms = mean_ms(lambda: env.reset(seed=next(seeds)), 50)
    env.close()
    return {
        "step_ms": step_ms,
        "physics_ms": physics_ms,
        "reset_ms": reset_ms,
        **bench_cameras(task, "light"),
        **{f"full_{k}": v for k, v in bench_cameras(task, "full").items()},
    }


def bench_cameras(task: str, visual_meshes: str) -> dict[str, float]:
    """Building the env in a fresh process (s) and a head-camera frame at 224² (ms) for RGB, RGB-D and
    RGB-D + segmentation, with the robot's ``visual_meshes`` (``light``, the default, or ``full``)."""
    make_s = build_seconds(task, visual_meshes)
    env = okami_envs.make_env(task, obs_type="state", visual_meshes=visual_meshes)
    env.reset(seed=0)
    e = env.unwrapped
    state = e.get_state()

    def frame(**kw) -> None:
        e.set_state(state)  # a new state version: the env's per-state frame cache would serve the last frame
        e.render_camera(**kw)

    out = {
        "make_s": make_s,
        "cam_rgb_ms": mean_ms(lambda: frame(), 20),
        "cam_rgbd_ms": mean_ms(lambda: frame(depth=True), 20),
        "cam_rgbd_seg_ms": mean_ms(lambda: frame(depth=True, segmentation=True), 20),
    }
    env.close()
    return out


def build_seconds(task: str, visual_meshes: str) -> float:
    """Wall time of ``make_env`` in a fresh process (s): MuJoCo caches parsed mesh files within a process,
    so a second build there would not show what the meshes cost. The simplified meshes come from the disk
    cache (``$OKAMI_CACHE/meshes``), as every build after the first on a machine does."""
    code = (
        "import time, okami_envs; t = time.perf_counter(); "
        f"okami_envs.make_env({task!r}, obs_type='state', visual_meshes={visual_meshes!r}); "
        "print(time.perf_counter() - t)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return float(out.strip().splitlines()[-1])


def bench_robosuite_stock(steps: int) -> float:
    """robosuite's env.step, GR1ArmsOnly + Inspire hands, JOINT_POSITION (kp 1000, critically damped)."""
    from robosuite.environments.manipulation.manipulation_env import ManipulationEnv
    from robosuite.models.arenas import TableArena
    from robosuite.models.tasks import ManipulationTask

    arm = {
        "type": "JOINT_POSITION",
        "input_type": "absolute",
        "input_max": 3.2,
        "input_min": -3.2,
        "output_max": 3.2,
        "output_min": -3.2,
        "kp": 1000,
        "damping_ratio": 1,
        "impedance_mode": "fixed",
        "kp_limits": [0, 1000],
        "interpolation": None,
        "ramp_ratio": 0.2,
        "gripper": {"type": "GRIP", "use_action_scaling": True},
    }

    class Bare(ManipulationEnv):
        def _load_model(self):
            super()._load_model()
            self.robots[0].robot_model.set_base_xpos(gr1.BASE_POS_M)
            arena = TableArena(table_full_size=(0.8, 1.2, 0.05), table_offset=(0, 0, 1.0))
            self.model = ManipulationTask(
                mujoco_arena=arena, mujoco_robots=[r.robot_model for r in self.robots], mujoco_objects=[]
            )

        def reward(self, action=None):
            return 0.0

    env = Bare(
        robots="GR1ArmsOnly",
        controller_configs={"type": "BASIC", "body_parts": {"right": dict(arm), "left": dict(arm)}},
        gripper_types=[["InspireRightHand", "InspireLeftHand"]],
        has_renderer=False,
        has_offscreen_renderer=False,
        use_camera_obs=False,
        hard_reset=False,
        control_freq=20,
        ignore_done=True,
    )
    env.reset()
    a = np.zeros(env.action_dim)
    a[:14] = gr1.READY_ARM_QPOS_RAD
    ms = mean_ms(lambda: env.step(a), steps)
    env.close()
    return ms


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=200)
    p.add_argument("--no-robosuite", action="store_true", help="skip the stock robosuite reference")
    args = p.parse_args()
    print(f"env speed, {os.cpu_count()} CPU cores, MUJOCO_GL={os.environ['MUJOCO_GL']}, head camera 224x224")
    print(
        f"{'task':8s} {'step':>8s} {'physics':>9s} {'ratio':>6s} {'reset':>8s} {'meshes':>7s} {'build s':>8s} "
        f"{'RGB':>8s} {'RGB-D':>8s} {'RGB-D+seg':>10s}   (ms)"
    )
    for task in ("salt", "drawer"):
        r = bench_task(task, args.steps)
        print(
            f"{task:8s} {r['step_ms']:8.2f} {r['physics_ms']:9.2f} {r['step_ms'] / r['physics_ms']:6.2f} "
            f"{r['reset_ms']:8.2f} {'light':>7s} {r['make_s']:8.2f} "
            f"{r['cam_rgb_ms']:8.1f} {r['cam_rgbd_ms']:8.1f} {r['cam_rgbd_seg_ms']:10.1f}"
        )
        print(
            f"{'':8s} {'':8s} {'':9s} {'':6s} {'':8s} {'full':>7s} {r['full_make_s']:8.2f} "
            f"{r['full_cam_rgb_ms']:8.1f} {r['full_cam_rgbd_ms']:8.1f} {r['full_cam_rgbd_seg_ms']:10.1f}"
        )
    if not args.no_robosuite:
        ms = bench_robosuite_stock(args.steps)
        print(f"robosuite stock env.step (same robot, JOINT_POSITION controllers, empty table): {ms:.2f} ms")


if __name__ == "__main__":
    main()
