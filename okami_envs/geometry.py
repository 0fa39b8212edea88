"""Rotations, hand frames and interpolation shared by the envs, the human demonstrator and the expert.

Quaternions are MuJoCo's (w, x, y, z); rotation matrices act on column vectors (``R_world_frame``).
A hand frame's columns are: fingers (wrist → knuckles), palm normal (the side the fingers close
towards), and fingers × normal."""

from __future__ import annotations

import mujoco
import numpy as np
import numpy.typing as npt


def rotation_about(axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """3×3 rotation matrix about ``axis`` (normalised here) by ``angle_rad`` (Rodrigues)."""
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle_rad) * K + (1 - np.cos(angle_rad)) * K @ K


def arc_between(p0_m: np.ndarray, p1_m: np.ndarray, pivot_m: np.ndarray, axis: np.ndarray, s: float) -> np.ndarray:
    """The point at progress ``s`` ∈ [0, 1] on the arc about the line through ``pivot_m`` along ``axis``
    from ``p0_m`` to ``p1_m`` (world frame, metres): the angle about the line, the distance from it and
    the position along it are interpolated linearly (the short way round). A hand closing a hinged lid
    moves like this."""
    u = np.asarray(axis, dtype=np.float64)
    u = u / np.linalg.norm(u)
    r0, r1 = np.asarray(p0_m) - pivot_m, np.asarray(p1_m) - pivot_m
    a0, a1 = float(r0 @ u), float(r1 @ u)
    q0, q1 = r0 - a0 * u, r1 - a1 * u
    n0, n1 = float(np.linalg.norm(q0)), float(np.linalg.norm(q1))
    if n0 < 1e-9 or n1 < 1e-9:
        return (1 - s) * np.asarray(p0_m) + s * np.asarray(p1_m)
    angle = float(np.arctan2(np.cross(q0, q1) @ u, q0 @ q1))
    radial = rotation_about(u, s * angle) @ (q0 / n0)
    return pivot_m + ((1 - s) * a0 + s * a1) * u + ((1 - s) * n0 + s * n1) * radial


def min_jerk(s: np.ndarray | float) -> np.ndarray | float:
    """Minimum-jerk time scaling of progress s ∈ [0, 1] (clipped)."""
    s = np.clip(s, 0.0, 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def yaw_matrix(yaw_rad: float) -> np.ndarray:
    """3×3 rotation about world z by ``yaw_rad``."""
    c, s = np.cos(yaw_rad), np.sin(yaw_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def horizontal_unit(v: npt.ArrayLike, fallback: npt.ArrayLike | None = None) -> np.ndarray:
    """(3,) the unit vector along ``v``'s horizontal part (world z dropped); ``fallback`` (or zeros) where
    ``v`` is within 1e-6 of vertical. A hand slides and is laid out along where its fingers point over
    the table, not into it."""
    h = np.array(v, dtype=np.float64).reshape(3)
    h[2] = 0.0
    n = float(np.linalg.norm(h))
    if n > 1e-6:
        return h / n
    return np.zeros(3) if fallback is None else np.asarray(fallback, dtype=np.float64).reshape(3)


def yaw_quat(yaw_rad: float) -> np.ndarray:
    """Quaternion (w, x, y, z) of a rotation about world z."""
    return np.array([np.cos(yaw_rad / 2), 0.0, 0.0, np.sin(yaw_rad / 2)])


def quat_to_mat(quat_wxyz: np.ndarray) -> np.ndarray:
    """3×3 rotation matrix of a unit quaternion (w, x, y, z)."""
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(quat_wxyz, dtype=np.float64))
    return mat.reshape(3, 3)


def mat_to_quat(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a 3×3 rotation matrix."""
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, dtype=np.float64).ravel())
    return q


def palm_normal(fingers: npt.ArrayLike, across: npt.ArrayLike, side: str) -> np.ndarray:
    """(…, 3) the palm normal of a ``side`` ('left' or 'right') hand from its fingers direction and the
    pinky → index direction ``across`` (the index sits on the fingers × normal side of a right hand and
    the normal × fingers side of a left hand); not normalised."""
    f, a = np.asarray(fingers, dtype=np.float64), np.asarray(across, dtype=np.float64)
    return np.cross(a, f) if side == "right" else np.cross(f, a)


def hand_frame(fingers: npt.ArrayLike, normal: npt.ArrayLike) -> np.ndarray:
    """(…, 3, 3) ``R_world_hand`` (columns: fingers, palm normal, fingers × normal) from a fingers direction
    and a palm normal, both (…, 3): the normal is made orthogonal to the fingers, both normalised."""
    f = np.asarray(fingers, dtype=np.float64)
    f = f / np.linalg.norm(f, axis=-1, keepdims=True)
    n = np.asarray(normal, dtype=np.float64)
    n = n - f * np.sum(n * f, axis=-1, keepdims=True)
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    return np.stack([f, n, np.cross(f, n)], axis=-1)


ACROSS_MAX_SKEW_RAD: float = np.deg2rad(35.0)
"""How far from square across an elongated object's body a hand taking it from above may point its fingers."""


def across_body(R_world_obj: np.ndarray, side: str, max_skew_rad: float = ACROSS_MAX_SKEW_RAD) -> np.ndarray:
    """Where the ``side`` hand taking an elongated object (a toy, a snack bag: its long axis its local x)
    from above points its fingers (world frame, horizontal): across its body (its local y), within
    ``max_skew_rad`` of square, as near as that allows to forward-and-inward (45° from world +x
    towards the midline), where a palm-down hand reaches without twisting its wrist."""
    y = R_world_obj[:, 1]
    phi_y = float(np.arctan2(y[1], y[0]))
    phi_natural = np.pi / 4 if side == "right" else -np.pi / 4
    wrap = lambda a: (a + np.pi) % (2 * np.pi) - np.pi  # noqa: E731
    phi = min((phi_y, phi_y + np.pi), key=lambda c: abs(wrap(phi_natural - c)))
    phi += float(np.clip(wrap(phi_natural - phi), -max_skew_rad, max_skew_rad))
    return np.array([np.cos(phi), np.sin(phi), 0.0])
