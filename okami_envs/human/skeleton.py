"""Joint and keypoint orders of the human motion track.

* 52 SMPL-H joints: 22 body joints, then 15 left-hand and 15 right-hand joints (SMPL-H's order).
* 21 MANO-ordered keypoints per hand: wrist, then thumb, index, middle, ring, pinky, four each
  (base → tip), as in MANO/OpenPose hand keypoints.
"""

from __future__ import annotations

SMPLH_BODY_JOINTS: tuple[str, ...] = (
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2", "left_ankle",
    "right_ankle", "spine3", "left_foot", "right_foot", "neck", "left_collar", "right_collar", "head",
    "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist",
)  # fmt: skip
SMPLH_FINGER_JOINTS: tuple[str, ...] = tuple(
    f"{f}{k}" for f in ("index", "middle", "pinky", "ring", "thumb") for k in (1, 2, 3)
)
"""SMPL-H/MANO order of the 15 joints of one hand (index, middle, pinky, ring, thumb; base → distal)."""
SMPLH_JOINTS: tuple[str, ...] = (
    SMPLH_BODY_JOINTS
    + tuple(f"left_{j}" for j in SMPLH_FINGER_JOINTS)
    + tuple(f"right_{j}" for j in SMPLH_FINGER_JOINTS)
)
N_SMPLH_JOINTS: int = len(SMPLH_JOINTS)  # 52
LEFT_HAND_OFFSET: int = 22
RIGHT_HAND_OFFSET: int = 37

HANDS: tuple[str, str] = ("left", "right")
"""Order of the hand axis in ``hand_keypoints`` (T, 2, 21, 3): left first, as in SMPL-H."""

MANO_KEYPOINTS: tuple[str, ...] = ("wrist",) + tuple(
    f"{f}_{k}" for f in ("thumb", "index", "middle", "ring", "pinky") for k in ("1", "2", "3", "tip")
)
N_HAND_KEYPOINTS: int = len(MANO_KEYPOINTS)  # 21

# For each finger in MANO keypoint order, the indices of its three joints in SMPLH_FINGER_JOINTS.
MANO_FINGER_FROM_SMPLH: dict[str, tuple[int, int, int]] = {
    "thumb": (12, 13, 14),
    "index": (0, 1, 2),
    "middle": (3, 4, 5),
    "ring": (9, 10, 11),
    "pinky": (6, 7, 8),
}
