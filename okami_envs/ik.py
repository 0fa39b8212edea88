"""Damped least-squares IK on the MuJoCo model, for scripted motions and reachability checks.

This is the env suite's own small solver (MuJoCo Jacobians, one arm at a time, point targets). The
OKAMI expert's body and hand retargeting uses pink on a pinocchio model instead.

Frames: all targets are world-frame positions in metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from okami_envs import robot as gr1

WRIST_SITES: dict[str, str] = {"right": "gripper0_right_grip_site", "left": "gripper0_left_grip_site"}
"""The wrist site of each hand (robosuite's grip site, at the hand's mounting flange)."""
KNUCKLE_SITES: dict[str, str] = {
    "right": "gripper0_right_site_r_middle_proximal",
    "left": "gripper0_left_site_l_middle_proximal",
}
"""The middle finger's proximal joint: the front of the palm, ~10.6 cm from the wrist."""
PINKY_SITES: dict[str, str] = {
    "right": "gripper0_right_site_r_pinky_proximal",
    "left": "gripper0_left_site_l_pinky_proximal",
}


@dataclass
class IKResult:
    qpos_arm_rad: np.ndarray  # (7,) joint angles of the arm solved
    err_m: float  # worst site position error
    converged: bool


def solve_points_ik(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    side: str,
    targets_m: dict[str, np.ndarray],
    weights: dict[str, float] | None = None,
    q_init_rad: np.ndarray | None = None,
    iters: int = 150,
    damping: float = 1e-3,
    tol_m: float = 3e-3,
    scratch: mujoco.MjData | None = None,
) -> IKResult:
    """Joint angles of arm ``side`` ∈ {'right', 'left'} that put each site in ``targets_m`` (site name →
    world position) at its target, in the weighted least-squares sense.

    Works on a scratch ``MjData`` (``data`` is not modified); the arm's joint limits are respected by
    clamping; the other arm and the hands stay as they are in ``data``. Two or three sites on the hand
    fix its orientation as well as its position.
    """
    if side not in ("right", "left"):
        raise ValueError(f"side must be 'right' or 'left', got {side!r}")
    if scratch is None:
        scratch = mujoco.MjData(model)
    scratch.qpos[:] = data.qpos
    joints = gr1.RIGHT_ARM_JOINTS if side == "right" else gr1.LEFT_ARM_JOINTS
    jids = [model.joint(n).id for n in joints]
    qadr = model.jnt_qposadr[jids]
    dadr = model.jnt_dofadr[jids]
    lo, hi = model.jnt_range[jids].T
    if q_init_rad is not None:
        scratch.qpos[qadr] = q_init_rad
    names = list(targets_m)
    sids = [model.site(n).id for n in names]
    w = np.repeat([np.sqrt((weights or {}).get(n, 1.0)) for n in names], 3)
    target = np.concatenate([np.asarray(targets_m[n], dtype=np.float64) for n in names])
    jacp = np.zeros((3, model.nv))
    J = np.zeros((3 * len(names), len(jids)))
    err = np.inf
    for _ in range(iters):
        mujoco.mj_kinematics(model, scratch)
        mujoco.mj_comPos(model, scratch)
        e = target - scratch.site_xpos[sids].ravel()
        err = float(np.max(np.linalg.norm(e.reshape(-1, 3), axis=1)))
        if err < tol_m:
            break
        for k, sid in enumerate(sids):
            mujoco.mj_jacSite(model, scratch, jacp, None, sid)
            J[3 * k : 3 * k + 3] = jacp[:, dadr]
        Jw, ew = J * w[:, None], e * w
        dq = Jw.T @ np.linalg.solve(Jw @ Jw.T + damping * np.eye(len(ew)), ew)
        scratch.qpos[qadr] = np.clip(scratch.qpos[qadr] + np.clip(dq, -0.3, 0.3), lo, hi)
    return IKResult(scratch.qpos[qadr].copy(), err, err < tol_m)
