"""Hinged parts a demo's hand swings (a laptop's lid, a door, a box's flap): the hinge, found from the arc
the hand's bearing point draws while it holds the part, and the registration of such an object at test
time over the part's turn as well as the object's pose — a lid opened 10° further than in the demo puts
its edge 3–4 cm away, and a rigid fit of the whole object slides to split the difference. World frame,
metres, radians.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from okami_envs.geometry import rotation_about, yaw_matrix
from okami_expert.registration import (
    FOOTPRINT_MAX_DISAGREEMENT_RAD,
    footprint_register,
    half_turn_gap,
    icp_yaw,
    yaw_inits,
)

MIN_SWEEP_RAD: float = np.deg2rad(20.0)
"""The least turn of a held hand's bearing point about a fitted axis taken as a hinged part's swing (a
pull or a push moves it on a line, far less round any circle)."""
MAX_HINGE_RADIUS_M: float = 0.6
"""The largest radius of a hinged part's swing (a lid, a cabinet door); a straighter path is not a hinge."""
MAX_ARC_RESIDUAL_M: float = 0.015
"""The worst root-mean-square distance of the bearing point from its fitted circle for a hinge (a noisy
reconstruction's hand jitters by ≈ 5 mm)."""
PART_TURNS_RAD: np.ndarray = np.deg2rad(np.arange(-30.0, 30.1, 5.0))
"""The part's turns relative to the demo tried at test time (the Okami envs' lids start within 20° of
each other); the best is then refined by half a step either way."""
COARSE_CORR_M: float = 0.06
"""Correspondence distance of the first ICP round of each fit: a part's wrong turn moves its far edge by
centimetres, more than the fine round reaches (a rigid fit of a laptop from aligned centroids stopped
5–20 cm off with the fine round alone)."""
FINE_CORR_M: float = 0.02
"""Correspondence distance of the second ICP round, and of the fit's score."""


@dataclass(frozen=True)
class Hinge:
    """A hinge a demo's hand turned a part about: ``pivot_m`` (3,) a point on its axis and ``axis`` (3,)
    its unit direction, in the demo's world frame, the axis signed so that the demo's turn is positive;
    ``sweep_rad`` that turn; ``progress``: for each plan step the hold spans, (its frames,) the share of
    the turn done by each frame (0 until the hand takes hold, 1 at the end)."""

    pivot_m: np.ndarray
    axis: np.ndarray
    sweep_rad: float
    progress: dict[int, np.ndarray]

    def rotation(self, angle_rad: float) -> np.ndarray:
        """(4, 4) the part's motion (world) when turned by ``angle_rad`` about the hinge."""
        T = np.eye(4)
        T[:3, :3] = rotation_about(self.axis, angle_rad)
        T[:3, 3] = self.pivot_m - T[:3, :3] @ self.pivot_m
        return T

    def step_progress(self, i: int, n_frames: int) -> np.ndarray:
        """(n_frames,) the share of the demo's turn done at each frame of plan step ``i``: 0 before the
        hold, its own profile during it, 1 after."""
        if i in self.progress:
            return np.asarray(self.progress[i], dtype=np.float64)
        return np.zeros(n_frames) if i < min(self.progress) else np.ones(n_frames)


def fit_circle(points_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
    """The circle through (n, 3) points (n ≥ 3): centre (3,), unit normal of its plane (3,), radius and
    the points' root-mean-square distance from it (m). The plane by SVD, the circle in it by algebraic
    least squares (Kåsa)."""
    P = np.asarray(points_m, dtype=np.float64)
    c0 = P.mean(axis=0)
    _, _, Vt = np.linalg.svd(P - c0, full_matrices=False)
    u, v, n = Vt[0], Vt[1], Vt[2]
    x, y = (P - c0) @ u, (P - c0) @ v
    A = np.stack([2 * x, 2 * y, np.ones_like(x)], axis=1)
    (a, b, c), *_ = np.linalg.lstsq(A, x**2 + y**2, rcond=None)
    r = float(np.sqrt(max(c + a * a + b * b, 0.0)))
    centre = c0 + a * u + b * v
    d_plane = (P - c0) @ n
    d_ring = np.hypot(x - a, y - b) - r
    return centre, n, r, float(np.sqrt(np.mean(d_plane**2 + d_ring**2)))


def fit_hinge(points_m: np.ndarray, held: np.ndarray, steps: list[tuple[int, int]]) -> Hinge | None:
    """The hinge a part turned about, from the (n, 3) path of the point where a hand bears on it over
    consecutive plan steps — ``steps``: (step index, its frame count), in order, n frames in all — and
    the (n,) mask of frames the hand holds it; None when the held path is not an arc of a hinged swing
    (:data:`MIN_SWEEP_RAD`, :data:`MAX_HINGE_RADIUS_M`, :data:`MAX_ARC_RESIDUAL_M`)."""
    held = np.asarray(held, dtype=bool)
    P = np.asarray(points_m, dtype=np.float64)[held]
    if len(P) < 5:
        return None
    centre, n, r, rms = fit_circle(P)
    if r > MAX_HINGE_RADIUS_M or rms > MAX_ARC_RESIDUAL_M:
        return None
    u = P[0] - centre
    u -= (u @ n) * n
    u /= np.linalg.norm(u)
    w = np.cross(n, u)
    ang = np.unwrap(np.arctan2((P - centre) @ w, (P - centre) @ u))
    sweep = float(ang[-1] - ang[0])
    if abs(sweep) < MIN_SWEEP_RAD:
        return None
    if sweep < 0:
        n, ang, sweep = -n, -ang, -sweep
    progress = np.zeros(len(held))
    first = int(np.argmax(held))
    progress[held] = np.clip((ang - ang[0]) / sweep, 0.0, 1.0)
    progress[first:] = np.maximum.accumulate(progress[first:])  # a part a hand has turned stays turned
    cuts = np.cumsum([0] + [k for _, k in steps])
    by_step = {i: progress[a:b] for (i, _), a, b in zip(steps, cuts[:-1], cuts[1:], strict=True)}
    return Hinge(pivot_m=centre, axis=n, sweep_rad=sweep, progress=by_step)


def _turned(static_m: np.ndarray, moving_m: np.ndarray, hinge: Hinge, angle_rad: float) -> np.ndarray:
    M = hinge.rotation(angle_rad)
    return np.vstack([static_m, moving_m @ M[:3, :3].T + M[:3, 3]])


def _fit(src: np.ndarray, target_m: np.ndarray, T0: np.ndarray, tree: cKDTree) -> tuple[np.ndarray, float]:
    """A coarse, then a fine ICP round (translation + yaw) from ``T0``: the result and its score."""
    T, _ = icp_yaw(src, target_m, T0, COARSE_CORR_M, 10, tree)
    return icp_yaw(src, target_m, T, FINE_CORR_M, 15, tree)


def register_hinged(
    static_m: np.ndarray,
    moving_m: np.ndarray,
    target_m: np.ndarray,
    hinge: Hinge,
    around_yaw: float | None = None,
) -> tuple[np.ndarray, float, float]:
    """(4, 4) translation + yaw taking a hinged object from the demo onto ``target_m`` (its test cloud),
    the turn (rad, about ``hinge``, demo frame) its part has relative to the demo, and the fit (share of
    source points within :data:`FINE_CORR_M`). ``static_m`` / ``moving_m``: the demo cloud's parts that
    stayed and that the hand turned. First the object whole, its part at the demo's angle, from each yaw
    hypothesis (the full circle, or near ``around_yaw``; centroids aligned); then, from the best of
    those, each turn of :data:`PART_TURNS_RAD` and half a step either side of the best; then yaws near
    the best again at the best turn. Every fit is a coarse then a fine ICP round. When the object's
    footprint at that turn (or at the demo's) and the test cloud's are the same oblong and that fit's yaw is
    far from theirs
    (:func:`~okami_expert.registration.footprint_register`: ICP superposed faces that are not the same face,
    as two cameras that see a closed box from its side and from above make it), the footprint's pose
    stands and the part's turn is the one whose points it fits best."""
    # work about the target's centroid: ICP's tilt, dropped when its result is projected to translation +
    # yaw, then moves nothing far (about the world origin, 1 m off, 8° of tilt moved the fit by 15 cm)
    c = target_m.mean(axis=0)
    tgt = target_m - c
    tree = cKDTree(tgt)

    def source(turn_rad: float) -> np.ndarray:
        return _turned(static_m, moving_m, hinge, turn_rad) - c

    def from_yaws(src: np.ndarray, around: float | None) -> tuple[np.ndarray, float]:
        best: tuple[np.ndarray, float] | None = None
        for th in yaw_inits(12, around):
            T0 = np.eye(4)
            T0[:3, :3] = yaw_matrix(th)
            T0[:3, 3] = -T0[:3, :3] @ src.mean(axis=0)
            T, score = _fit(src, tgt, T0, tree)
            if best is None or score > best[1]:
                best = (T, score)
        assert best is not None
        return best

    T, score = from_yaws(source(0.0), around_yaw)
    T_start, turn = T, 0.0
    half = 0.5 * float(PART_TURNS_RAD[1] - PART_TURNS_RAD[0])
    candidates = candidates_all = [float(a) for a in PART_TURNS_RAD if a != 0.0]
    for refining in (False, True):
        if refining:  # half a step either side of the best of the grid
            candidates = [turn - half, turn + half]
        for a in candidates:
            T_a, s_a = _fit(source(a), tgt, T_start, tree)
            if s_a > score:
                T, score, turn = T_a, s_a, a
    src = source(turn)
    T_y, s_y = from_yaws(src, float(np.arctan2(T[1, 0], T[0, 0])))
    if s_y > score:
        T = T_y
    prefer = 0.0 if around_yaw is None else around_yaw
    F = footprint_register(src, tgt, prefer)
    if F is None and turn != 0.0:  # a wrong fit's turn swings the part out of the footprint: the demo's
        F = footprint_register(source(0.0), tgt, prefer)
    if F is not None and half_turn_gap(T, F) > FOOTPRINT_MAX_DISAGREEMENT_RAD:
        turns = [0.0, *candidates_all]
        share = [float(np.mean(tree.query(source(a) @ F[:3, :3].T + F[:3, 3], k=1)[0] < FINE_CORR_M)) for a in turns]
        T, turn = F, turns[int(np.argmax(share))]
        src = source(turn)
    d, _ = tree.query(src @ T[:3, :3].T + T[:3, 3], k=1)
    shift = np.eye(4)
    shift[:3, 3] = c
    return shift @ T @ np.linalg.inv(shift), turn, float(np.mean(d < FINE_CORR_M))
