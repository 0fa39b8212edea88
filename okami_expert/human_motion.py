"""Cleaning the human motion track before it is sliced into plan steps: outlier frames are rejected
(a joint that jumps away from its running median is replaced by interpolation) and positions are
smoothed with a Savitzky–Golay filter; joint orientations are smoothed by a windowed chordal mean.

Shapes: joints ``(T, J, 4, 4)`` world poses; keypoints ``(T, ..., 3)`` world positions, metres.
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import median_filter
from scipy.signal import savgol_filter

OUTLIER_M: float = 0.05
"""A position further than this from its 5-frame running median is an outlier frame for that point."""


def reject_outliers(pos_m: np.ndarray, threshold_m: float = OUTLIER_M) -> tuple[np.ndarray, np.ndarray]:
    """Replace outlier samples of a (T, ..., 3) position track by linear interpolation over time.
    Returns the cleaned track and the (T, ...) bool mask of rejected samples."""
    T = pos_m.shape[0]
    flat = pos_m.reshape(T, -1, 3)
    med = median_filter(flat, size=(5, 1, 1), mode="nearest")
    bad = np.linalg.norm(flat - med, axis=-1) > threshold_m
    out = flat.copy()
    t = np.arange(T)
    for j in np.flatnonzero(bad.any(axis=0)):
        good = ~bad[:, j]
        if good.sum() >= 2:
            for k in range(3):
                out[:, j, k] = np.interp(t, t[good], flat[good, j, k])
    return out.reshape(pos_m.shape), bad.reshape(pos_m.shape[:-1])


def smooth_positions(pos_m: np.ndarray, fps: float, window_s: float = 0.25, order: int = 3) -> np.ndarray:
    """Savitzky–Golay smoothing along time of a (T, ..., 3) track (a no-op on tracks too short to filter)."""
    T = pos_m.shape[0]
    w = int(round(window_s * fps)) | 1
    w = min(w, T if T % 2 else T - 1)
    if w <= order:
        return pos_m.copy()
    return savgol_filter(pos_m, w, order, axis=0, mode="interp")


def smooth_rotations(R: np.ndarray, fps: float, window_s: float = 0.2) -> np.ndarray:
    """Windowed chordal mean of a (T, ..., 3, 3) rotation track, projected back onto SO(3)."""
    T = R.shape[0]
    h = max(0, int(round(window_s * fps / 2)))
    if h == 0 or T < 3:
        return R.copy()
    c = np.cumsum(np.concatenate([np.zeros_like(R[:1]), R]), axis=0)
    lo = np.clip(np.arange(T) - h, 0, T)
    hi = np.clip(np.arange(T) + h + 1, 0, T)
    M = c[hi] - c[lo]
    U, _, Vt = np.linalg.svd(M)
    D = np.ones(M.shape[:-1])
    D[..., -1] = np.sign(np.linalg.det(U @ Vt))
    return (U * D[..., None, :]) @ Vt


def clean_joints(joints_T_world: np.ndarray, fps: float) -> tuple[np.ndarray, int]:
    """Outlier-rejected, smoothed copy of a (T, J, 4, 4) joint track; also the number of rejected samples."""
    out = joints_T_world.copy()
    pos, bad = reject_outliers(joints_T_world[..., :3, 3])
    out[..., :3, 3] = smooth_positions(pos, fps)
    out[..., :3, :3] = smooth_rotations(joints_T_world[..., :3, :3], fps)
    return out, int(bad.sum())


def clean_keypoints(keypoints_m: np.ndarray, fps: float) -> tuple[np.ndarray, int]:
    """Outlier-rejected, smoothed copy of a (T, ..., 3) keypoint track; also the number of rejected samples."""
    pos, bad = reject_outliers(keypoints_m)
    return smooth_positions(pos, fps), int(bad.sum())


def speed_m_s(pos_m: np.ndarray, fps: float) -> np.ndarray:
    """(T, ...) speed of a (T, ..., 3) track, m/s, by central differences."""
    if pos_m.shape[0] < 2:
        return np.zeros(pos_m.shape[:-1])
    return np.linalg.norm(np.gradient(pos_m, axis=0), axis=-1) * fps


def angular_speed_rad_s(R: np.ndarray, fps: float) -> np.ndarray:
    """(T, ...) angular speed of a (T, ..., 3, 3) rotation track, rad/s (central: the mean of the two
    neighbouring steps)."""
    if R.shape[0] < 2:
        return np.zeros(R.shape[:-2])
    rel = np.swapaxes(R[:-1], -1, -2) @ R[1:]
    ang = np.arccos(np.clip((np.trace(rel, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)) * fps
    out = np.zeros(R.shape[:-2])
    out[0], out[-1] = ang[0], ang[-1]
    out[1:-1] = 0.5 * (ang[:-1] + ang[1:])
    return out
