"""Small rotation and interpolation helpers shared by the scripted policies and the human demonstrator."""

from __future__ import annotations

import numpy as np


def rotation_about(axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """3×3 rotation matrix about ``axis`` (normalised here) by ``angle_rad`` (Rodrigues)."""
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle_rad) * K + (1 - np.cos(angle_rad)) * K @ K


def min_jerk(s: np.ndarray | float) -> np.ndarray | float:
    """Minimum-jerk time scaling of progress s ∈ [0, 1] (clipped)."""
    s = np.clip(s, 0.0, 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5
