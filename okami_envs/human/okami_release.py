"""Load the OKAMI release's own human demonstrations into :class:`~okami_envs.human.HumanDemo`.

The release stores the RGB-D video in the same hdf5 layout as ours (``data/human_demo/obs/
agentview_rgb|agentview_depth``, ``data.attrs["data_config"]``) and the reconstructed human motion
separately, as a per-frame list (``smplh_traj``) of ``{"body": (52, 4, 4) SMPL-H joint transforms in the
world frame, "left_fingers" / "right_fingers": (15, 4, 4) finger joints relative to the wrist}``.

MANO's 21 keypoints per hand are derived from the 15 finger joints: each finger's three joints, plus a
fingertip extrapolated from the last phalanx (``TIP_RATIO`` × its length), since SMPL-H has no tip joints.
"""

from __future__ import annotations

import pickle
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from okami_envs.human import skeleton
from okami_envs.human.demo_file import OBS, DemoFileError, HumanDemo, attr_str, read_data_config, read_dataset

TIP_RATIO: float = 0.8
"""Distal-phalanx-to-fingertip length as a fraction of the middle-to-distal joint distance."""


def hand_keypoints_from_joints(joints_T_world: np.ndarray) -> np.ndarray:
    """(T, 52, 4, 4) SMPL-H joints → (T, 2, 21, 3) MANO keypoints [left, right], world frame."""
    T = joints_T_world.shape[0]
    out = np.zeros((T, 2, skeleton.N_HAND_KEYPOINTS, 3))
    for h, (side, offset) in enumerate((("left", skeleton.LEFT_HAND_OFFSET), ("right", skeleton.RIGHT_HAND_OFFSET))):
        out[:, h, 0] = joints_T_world[:, skeleton.SMPLH_JOINTS.index(f"{side}_wrist"), :3, 3]
        fingers = joints_T_world[:, offset : offset + 15, :3, 3]
        for k, name in enumerate(("thumb", "index", "middle", "ring", "pinky")):
            a, b, c = (fingers[:, i] for i in skeleton.MANO_FINGER_FROM_SMPLH[name])
            out[:, h, 1 + 4 * k : 5 + 4 * k] = np.stack([a, b, c, c + TIP_RATIO * (c - b)], axis=1)
    return out


def joints_from_smplh_traj(frames: list[dict[str, Any]], where: str = "smplh_traj") -> np.ndarray:
    """Per-frame ``{body, left_fingers, right_fingers}`` → (T, 52, 4, 4) world joint poses; the hand joints
    are recomposed as wrist pose × finger-relative pose, so the two stay consistent."""
    if not frames:
        raise DemoFileError(f"{where}: empty trajectory")
    out = []
    for t, fr in enumerate(frames):
        try:
            body = np.asarray(fr["body"], dtype=np.float64)
            lf, rf = np.asarray(fr["left_fingers"], dtype=np.float64), np.asarray(fr["right_fingers"], dtype=np.float64)
        except (KeyError, TypeError) as e:
            raise DemoFileError(f"{where}: frame {t} lacks body/left_fingers/right_fingers ({e!r})") from e
        if body.shape[-2:] != (4, 4) or body.shape[0] < 22 or lf.shape != (15, 4, 4) or rf.shape != (15, 4, 4):
            raise DemoFileError(
                f"{where}: frame {t}: expected body (≥22, 4, 4), fingers (15, 4, 4); got {body.shape}, {lf.shape}, "
                f"{rf.shape}"
            )
        joints = np.tile(np.eye(4), (skeleton.N_SMPLH_JOINTS, 1, 1))
        joints[:22] = body[:22]
        for fingers, side, offset in (
            (lf, "left", skeleton.LEFT_HAND_OFFSET),
            (rf, "right", skeleton.RIGHT_HAND_OFFSET),
        ):
            joints[offset : offset + 15] = body[skeleton.SMPLH_JOINTS.index(f"{side}_wrist")] @ fingers
        out.append(joints)
    return np.stack(out)


def load_smplh_traj(path: str | Path) -> list[dict[str, Any]]:
    """Read a smplh_traj file: a pickle or ``.npy`` holding the per-frame list of dicts, or an ``.npz``
    with arrays ``body`` (T, 52, 4, 4), ``left_fingers`` and ``right_fingers`` (T, 15, 4, 4).
    (Pickles execute code when loaded: only open files you trust.)"""
    path = Path(path)
    if path.suffix == ".npz":
        z = np.load(path)
        return [
            {"body": z["body"][t], "left_fingers": z["left_fingers"][t], "right_fingers": z["right_fingers"][t]}
            for t in range(len(z["body"]))
        ]
    if path.suffix == ".npy":
        return list(np.load(path, allow_pickle=True))
    with open(path, "rb") as f:
        return list(pickle.load(f))


def load_okami_release(
    rgbd_path: str | Path,
    smplh_traj: str | Path | list[dict[str, Any]],
    fps: float = 30.0,
    depth_units: str | None = None,
) -> HumanDemo:
    """Build a :class:`HumanDemo` from the release's RGB-D hdf5 and its smplh_traj.

    Args:
        depth_units: 'mm' or 'm'; by default taken from the dataset's ``units`` attribute if present,
            else 'mm' for integer depth and 'm' for float depth.
    """
    where = str(rgbd_path)
    frames = smplh_traj if isinstance(smplh_traj, list) else load_smplh_traj(smplh_traj)
    with h5py.File(rgbd_path, "r") as f:
        rgb = read_dataset(f, OBS + "/agentview_rgb", where, ndim=4, dtype=np.uint8, last=3, what="(T, H, W, 3) uint8")
        depth = read_dataset(
            f, OBS + "/agentview_depth", where, ndim=3, shape=rgb.shape[:3], what=f"(T, H, W) = {rgb.shape[:3]}"
        )
        units = depth_units or (
            attr_str(f[OBS + "/agentview_depth"].attrs["units"])
            if "units" in f[OBS + "/agentview_depth"].attrs
            else ("mm" if np.issubdtype(depth.dtype, np.integer) else "m")
        )
        cfg = read_data_config(f, where)
    if len(frames) != rgb.shape[0]:
        raise DemoFileError(f"{where}: the video has {rgb.shape[0]} frames but the smplh_traj has {len(frames)}")
    joints = joints_from_smplh_traj(frames)
    return HumanDemo(
        rgb=rgb,
        depth_m=depth.astype(np.float32) * (1e-3 if units == "mm" else 1.0),
        fps=fps,
        joints_T_world=joints,
        hand_keypoints=hand_keypoints_from_joints(joints),
        meta={"source": "okami_release"},
        **cfg,
    )
