"""A reconstruction-noise model for the human motion track, standing in for SLAHMR/HaMeR error on real
video: per-frame joint jitter, a constant wrist-orientation bias, finger noise and smoothing lag.

``level`` scales everything linearly; level 1 is a typical monocular reconstruction (the figures
below), level 0 leaves the track exact. Noise is applied to joint poses; the MANO keypoints are then
recomputed from them, so the two stay consistent.
"""

from __future__ import annotations

import numpy as np

from okami_envs.geometry import rotation_about
from okami_envs.human import skeleton
from okami_envs.human.okami_release import hand_keypoints_from_joints

JITTER_M: float = 0.008  # per-frame Gaussian jitter of every joint position (σ, metres)
WRIST_BIAS_DEG: float = 8.0  # constant rotation of each hand about a random axis (whole-demo bias)
FINGER_M: float = 0.005  # extra per-frame jitter of finger joints (σ, metres)
LAG_ALPHA: float = 0.5  # exponential smoothing weight of the new frame (1 = no lag) at level 1


def apply_reconstruction_noise(
    joints_T_world: np.ndarray, level: float, seed: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """Noisy copy of a (T, 52, 4, 4) joint track and its (T, 2, 21, 3) MANO keypoints."""
    if level < 0:
        raise ValueError(f"noise level must be ≥ 0, got {level}")
    J = joints_T_world.copy()
    if level == 0:
        return J, hand_keypoints_from_joints(J)
    rng = np.random.default_rng(seed)
    T = J.shape[0]
    # wrist-orientation bias: the hand (wrist + fingers) turns rigidly about the wrist
    for side, offset in (("left", skeleton.LEFT_HAND_OFFSET), ("right", skeleton.RIGHT_HAND_OFFSET)):
        w = skeleton.SMPLH_JOINTS.index(f"{side}_wrist")
        Rb = rotation_about(rng.normal(size=3), np.deg2rad(WRIST_BIAS_DEG * level))
        hand = [w] + list(range(offset, offset + 15))
        p_w = J[:, w, :3, 3].copy()
        for j in hand:
            J[:, j, :3, 3] = p_w + (J[:, j, :3, 3] - p_w) @ Rb.T
            J[:, j, :3, :3] = Rb @ J[:, j, :3, :3]
    # smoothing lag
    alpha = 1.0 - (1.0 - LAG_ALPHA) * min(level, 1.0)
    for t in range(1, T):
        J[t, :, :3, 3] = alpha * J[t, :, :3, 3] + (1 - alpha) * J[t - 1, :, :3, 3]
    # jitter
    J[:, :, :3, 3] += rng.normal(0.0, JITTER_M * level, (T, skeleton.N_SMPLH_JOINTS, 3))
    J[:, 22:, :3, 3] += rng.normal(0.0, FINGER_M * level, (T, 30, 3))
    return J, hand_keypoints_from_joints(J)


MASK_BOUNDARY_PX: float = 2.0
"""At level 1, each object's mask boundary moves in or out by up to this many pixels, frame by frame:
a video segmenter's (Cutie's) typical boundary error at 224–480 px."""

MASK_DROP_RATE: float = 0.03
"""At level 1, the share of (object, frame) pairs whose mask is lost altogether (a tracker's dropout);
never in frame 0, where the detector (Grounded-SAM) starts the tracks."""


def apply_mask_noise(
    instance_ids: np.ndarray, level: float, seed: int = 0, keep_ids: tuple[int, ...] = (0, 1)
) -> np.ndarray:
    """Imperfect copy of a (T, H, W) int instance-mask video, as a segmenter and tracker would give it:
    every instance but ``keep_ids`` (background, table) eroded or dilated by a random 0…``level`` ×
    :data:`MASK_BOUNDARY_PX` pixels per frame (dilation claims only ``keep_ids`` pixels; eroded pixels
    become background, id ``keep_ids[0]``), and ``level`` × :data:`MASK_DROP_RATE` of its frames after
    the first lost."""
    import cv2

    if level < 0:
        raise ValueError(f"noise level must be ≥ 0, got {level}")
    out = np.array(instance_ids, copy=True)
    if level == 0:
        return out
    rng = np.random.default_rng(seed + 7919)
    free_id = keep_ids[0]
    r_max = int(round(MASK_BOUNDARY_PX * level))
    ids = [int(i) for i in np.unique(instance_ids) if int(i) not in keep_ids]
    for t in range(out.shape[0]):
        frame = out[t]
        for i in ids:
            mask = instance_ids[t] == i
            if not mask.any():
                continue
            if t > 0 and rng.random() < MASK_DROP_RATE * level:
                frame[mask] = free_id
                continue
            r = int(rng.integers(-r_max, r_max + 1))
            if r == 0:
                continue
            k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * abs(r) + 1, 2 * abs(r) + 1))
            if r < 0:
                frame[mask & ~cv2.erode(mask.astype(np.uint8), k).astype(bool)] = free_id
            else:
                grown = cv2.dilate(mask.astype(np.uint8), k).astype(bool) & ~mask
                frame[grown & np.isin(instance_ids[t], keep_ids)] = i
    return out
