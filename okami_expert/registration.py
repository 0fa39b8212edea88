"""Registering two partial point clouds of one rigid object: the translation + yaw (world frame, metres
and radians) that takes the source cloud onto the target cloud. Pure geometry on clouds; the
localisers that take the clouds from cameras live in :mod:`okami_expert.localization`.

Centroid alignment, a yaw search and point-to-point ICP limited to translation + yaw (:func:`icp_yaw`); each
yaw hypothesis refit and, given both cameras' positions, scored on the surfaces both see. A box-like
object takes its yaw from its vertical faces' directions (:func:`face_yaw`); and when both views show the same
oblong footprint but share no face (a closed box seen from its side and from above), from that footprint
(:func:`footprint_register`). An object symmetric about
a vertical axis (a bottle, a bowl, a cup: :func:`vertical_axis`) has no observable yaw: registering two
partial views of it from different viewpoints turns it by the angle between the viewpoints, which
would swing a warped pour pose round the bowl. Such an object is registered by its axis alone
(:func:`register`): translation, no turn.
"""

from __future__ import annotations

import contextlib
import copy

import cv2
import numpy as np
import open3d as o3d
from scipy.optimize import least_squares
from scipy.spatial import cKDTree
from threadpoolctl import ThreadpoolController

from okami_envs.geometry import yaw_matrix

SCORE_TIE: float = 0.03
"""Registrations scoring within this of the best are equally good (a cylinder fits at every yaw); the
one closest to the preferred yaw wins — the smallest turn explains the view."""


YAW_PENALTY: float = 0.3
"""Score lost per half-turn away from the preferred yaw: a partial view of a near-symmetric object
(a bottle, a bowl, a box) fits several yaws almost equally; the least turn wins unless clearly worse."""


def _turn_from(T: np.ndarray, prefer_yaw: float) -> float:
    """|yaw of ``T`` − ``prefer_yaw``| (rad, ≤ π)."""
    return abs(float(np.angle(np.exp(1j * (np.arctan2(T[1, 0], T[0, 0]) - prefer_yaw)))))


_openmp: ThreadpoolController | None = None


def single_threaded() -> contextlib.AbstractContextManager[object]:
    """While inside, OpenMP runs on one thread: open3d's ICP then sums its correspondences in one order on
    every machine, so a registration does not depend on the core count; and two rollout workers on two
    cores do not each start a team of threads that wait on the other's (that doubled a cabinet's
    registration beside a second worker; alone, one thread is as fast as two)."""
    global _openmp
    if _openmp is None:
        _openmp = ThreadpoolController()  # open3d, imported above, has loaded its OpenMP runtime by now
    return _openmp.limit(limits=1, user_api="openmp")


def least_turn_order(cands: list[tuple[float, np.ndarray]], prefer_yaw: float) -> list[int]:
    """Indices of the (score, (4, 4)) candidates, best first: by the score less :data:`YAW_PENALTY` per
    half-turn from ``prefer_yaw`` (rad), those within :data:`SCORE_TIE` of the best ahead of the rest and
    nearest that yaw first (ties in the candidates' order)."""
    adj = [c[0] - YAW_PENALTY * _turn_from(c[1], prefer_yaw) / np.pi for c in cands]
    best = max(adj)
    tied = sorted(
        (i for i in range(len(cands)) if adj[i] >= best - SCORE_TIE), key=lambda i: _turn_from(cands[i][1], prefer_yaw)
    )
    rest = sorted((i for i in range(len(cands)) if adj[i] < best - SCORE_TIE), key=lambda i: -adj[i])
    return tied + rest


def pick_least_turn(cands: list[tuple[float, np.ndarray]], prefer_yaw: float) -> tuple[np.ndarray, float]:
    """The (score, (4, 4)) candidate with the best score less :data:`YAW_PENALTY` per half-turn from
    ``prefer_yaw`` (rad); of those within :data:`SCORE_TIE` of it, the nearest that yaw: the first of
    :func:`least_turn_order`."""
    score, T = cands[least_turn_order(cands, prefer_yaw)[0]]
    return T, score


def yaw_inits(n_yaw: int, around: float | None, window_rad: float = np.deg2rad(20.0)) -> np.ndarray:
    """Yaw hypotheses: the full circle, or ``n_yaw`` around a previous estimate."""
    if around is None:
        return np.linspace(0.0, 2 * np.pi, n_yaw, endpoint=False)
    return around + np.linspace(-window_rad, window_rad, 5)


def centroid_aligned(yaw_rad: float, source_centroid_m: np.ndarray, target_centroid_m: np.ndarray) -> np.ndarray:
    """(4, 4) the turn by ``yaw_rad`` that takes the source's centroid onto the target's: a hypothesis' start."""
    T = np.eye(4)
    T[:3, :3] = yaw_matrix(yaw_rad)
    T[:3, 3] = target_centroid_m - T[:3, :3] @ source_centroid_m
    return T


def icp_yaw(
    source_m: np.ndarray,
    target_m: np.ndarray,
    T0: np.ndarray,
    max_corr_m: float,
    iters: int,
    tree: cKDTree | None = None,
) -> tuple[np.ndarray, float]:
    """Translation + yaw ICP from ``T0``: the result (4, 4) and its score (share of source points within
    ``max_corr_m`` of the target minus their normalised mean distance), the better-scoring of full 6-DoF
    ICP projected to translation + yaw (:func:`_icp_projected`) and ICP over translation + yaw alone
    (:func:`_icp_4dof`). The projected fit settles a large, many-faced cloud (a cabinet seen from two
    viewpoints) best; but a flat or small partial view lets 6-DoF ICP tilt it by tens of degrees, and
    dropping a tilt about the world origin moves a cloud a metre away by ~1.7 cm per degree (a snack bag
    landed 46 cm off, every yaw hypothesis matching no point at all), where the 4-DoF fit holds."""
    tree = cKDTree(target_m) if tree is None else tree
    a = _icp_projected(source_m, target_m, T0, max_corr_m, iters, tree)
    b = _icp_4dof(source_m, target_m, T0, max_corr_m, iters, tree)
    return a if a[1] >= b[1] else b


def _icp_projected(
    source_m: np.ndarray,
    target_m: np.ndarray,
    T0: np.ndarray,
    max_corr_m: float,
    iters: int,
    tree: cKDTree,
) -> tuple[np.ndarray, float]:
    """Point-to-point ICP (open3d, 6-DoF) from ``T0``, its rotation projected to yaw and its translation
    kept, then :func:`_fit_translation`."""
    src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(source_m))
    tgt = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(target_m))
    crit = o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=iters)
    with single_threaded():
        res = o3d.pipelines.registration.registration_icp(
            src, tgt, max_corr_m, T0, o3d.pipelines.registration.TransformationEstimationPointToPoint(), crit
        )
    T = np.asarray(res.transformation)
    return _fit_translation(source_m, target_m, yaw_matrix(np.arctan2(T[1, 0], T[0, 0])), T[:3, 3], max_corr_m, tree)


def _icp_4dof(
    source_m: np.ndarray,
    target_m: np.ndarray,
    T0: np.ndarray,
    max_corr_m: float,
    iters: int,
    tree: cKDTree,
) -> tuple[np.ndarray, float]:
    """Point-to-point ICP over translation + yaw alone, from ``T0``'s yaw and translation: each round pairs
    source points with their nearest target points within ``max_corr_m`` and solves the yaw and translation
    that best superpose the pairs in closed form; then :func:`_fit_translation`."""
    yaw = float(np.arctan2(T0[1, 0], T0[0, 0]))
    t = np.asarray(T0[:3, 3], dtype=np.float64).copy()
    for _ in range(iters):
        R = yaw_matrix(yaw)
        d, idx = tree.query(source_m @ R.T + t, k=1, distance_upper_bound=max_corr_m)
        near = d < max_corr_m
        if near.sum() < 3:
            break
        P, Q = source_m[near], target_m[idx[near]]
        pc, qc = P.mean(axis=0), Q.mean(axis=0)
        a, b = P[:, :2] - pc[:2], Q[:, :2] - qc[:2]
        new_yaw = float(
            np.arctan2(np.sum(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]), np.sum(a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1]))
        )
        new_t = qc - yaw_matrix(new_yaw) @ pc
        done = abs(np.angle(np.exp(1j * (new_yaw - yaw)))) < 1e-5 and np.linalg.norm(new_t - t) < 1e-6
        yaw, t = new_yaw, new_t
        if done:
            break
    return _fit_translation(source_m, target_m, yaw_matrix(yaw), t, max_corr_m, tree)


def _fit_translation(
    source_m: np.ndarray,
    target_m: np.ndarray,
    R: np.ndarray,
    t0: np.ndarray,
    max_corr_m: float,
    tree: cKDTree | None = None,
) -> tuple[np.ndarray, float]:
    """The translation for rotation ``R`` that brings ``source`` onto ``target`` (nearest neighbours within
    2 × ``max_corr_m``, three rounds from ``t0``): (4, 4) and the score of :func:`icp_yaw`."""
    tree = cKDTree(target_m) if tree is None else tree
    moved = source_m @ R.T
    t = np.asarray(t0, dtype=np.float64).copy()
    for _ in range(3):
        d, idx = tree.query(moved + t, k=1, distance_upper_bound=2 * max_corr_m)
        near = d < 2 * max_corr_m
        if near.sum() < 3:
            break
        t = np.mean(target_m[idx[near]] - moved[near], axis=0)
    d, _ = tree.query(moved + t, k=1, distance_upper_bound=max_corr_m)  # inf beyond: counts as max_corr_m
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, t
    return T, float(np.mean(d < max_corr_m)) - float(np.mean(np.minimum(d, max_corr_m))) / max_corr_m


HYPOTHESIS_MAX_POINTS: int = 1000
"""A source cloud larger than this has the full circle's yaw hypotheses ranked on an even subsample of
:data:`HYPOTHESIS_RANK_POINTS` of its points, and only the best :data:`HYPOTHESES_REFINED` fitted on all of
them, each from its own start (:func:`register_yaw`): the result is the full search's wherever the full
search's pick ranks among those on the subsample. A smaller cloud, or a search near a previous estimate
(whose few hypotheses lie too close together for a subsample to rank), has every hypothesis fitted on all
its points. A fit's cost grows with the source's points: a cabinet's 1500-point cloud took 1.5–3 s a
localisation through 12 full fits, a laptop's or a shopping bag's 700 about 1 s."""
HYPOTHESIS_RANK_POINTS: int = 300
HYPOTHESES_REFINED: int = 3


def register_yaw(
    source_m: np.ndarray,
    target_m: np.ndarray,
    n_yaw: int = 12,
    max_corr_m: float = 0.02,
    iters: int = 30,
    around_yaw: float | None = None,
    prefer_yaw: float = 0.0,
    source_eye_m: np.ndarray | None = None,
    target_eye_m: np.ndarray | None = None,
    mutual: _MutualView | None = None,
) -> tuple[np.ndarray, float]:
    """(4, 4) translation + yaw taking ``source`` (N, 3) onto ``target`` (M, 3), and its fitness (share of
    source points within ``max_corr_m`` of the target after alignment). ``around_yaw``: search only
    near this yaw (a previous estimate), not the full circle. With the two cameras' positions (or their
    ``mutual`` view, already built), every hypothesis is refined and scored on the surfaces both
    cameras see (:class:`_MutualView`). Searching the full circle, a source of more than
    :data:`HYPOTHESIS_MAX_POINTS` points has its hypotheses ranked on :data:`HYPOTHESIS_RANK_POINTS` of
    them, and only the best :data:`HYPOTHESES_REFINED` fitted on all, from their own starts."""
    cs, ct = source_m.mean(axis=0), target_m.mean(axis=0)
    tree = cKDTree(target_m)
    if mutual is None:
        mutual = _MutualView.of(source_m, target_m, source_eye_m, target_eye_m)
    prefer = prefer_yaw if around_yaw is None else around_yaw

    def fit(src: np.ndarray, view: _MutualView | None, T0: np.ndarray) -> tuple[float, np.ndarray]:
        T, score = icp_yaw(src, target_m, T0, max_corr_m, iters, tree)
        if view is not None:
            T, score = view.refine(T, max_corr_m=max_corr_m)
        return score, T

    starts = [centroid_aligned(th, cs, ct) for th in yaw_inits(n_yaw, around_yaw)]
    if around_yaw is None and len(source_m) > HYPOTHESIS_MAX_POINTS:
        keep = np.linspace(0, len(source_m) - 1, HYPOTHESIS_RANK_POINTS).round().astype(int)
        view = None if mutual is None else mutual.of_source_points(keep)
        coarse = [fit(source_m[keep], view, T0) for T0 in starts]
        # the best, in the full search's order and from their own starts: its pick, if kept, is picked again
        starts = [starts[i] for i in sorted(least_turn_order(coarse, prefer)[:HYPOTHESES_REFINED])]
    cands = [fit(source_m, mutual, T0) for T0 in starts]
    best, _ = pick_least_turn(cands, prefer)
    return best, fitness(source_m, best, tree, max_corr_m)


def fitness(source_m: np.ndarray, T: np.ndarray, target_tree: cKDTree, max_corr_m: float = 0.02) -> float:
    """Share of ``source`` points that ``T`` brings within ``max_corr_m`` of the target (its k-d tree)."""
    d, _ = target_tree.query(source_m @ T[:3, :3].T + T[:3, 3], k=1)
    return float(np.mean(d < max_corr_m))


def _normals(cloud_m: np.ndarray, radius_m: float, max_nn: int) -> np.ndarray:
    """(N, 3) unit surface normals of a cloud (open3d, unoriented) from neighbourhoods of ``radius_m``."""
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(cloud_m, dtype=np.float64)))
    with single_threaded():
        pcd.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=radius_m, max_nn=max_nn))
    return np.asarray(pcd.normals)


def _normals_towards(cloud_m: np.ndarray, eye_m: np.ndarray) -> np.ndarray:
    """(N, 3) unit surface normals of a cloud (3 cm neighbourhoods: a far camera's cloud comes in rows
    ~1 cm apart, too sparse for smaller ones), turned towards the camera at ``eye_m``."""
    n = _normals(cloud_m, 0.03, 60)
    return n * np.where(np.sum(n * (eye_m - cloud_m), axis=1) < 0, -1.0, 1.0)[:, None]


class _MutualView:
    """Two partial views of one object taken by cameras at ``source_eye_m`` and ``target_eye_m`` (world),
    registered on the surfaces both cameras see: source points whose surface, moved by the current
    ``T``, faces the target's camera, and target points whose surface, moved back, faces the source's.
    A face only one camera sees (a cabinet's top from the head camera, its side from the tripod) would
    otherwise pull the fit towards it by centimetres and turn it by degrees."""

    def __init__(
        self,
        source_m: np.ndarray,
        target_m: np.ndarray,
        source_eye_m: np.ndarray,
        target_eye_m: np.ndarray,
        min_points: int = 30,
    ) -> None:
        self.src, self.tgt = source_m, target_m
        self.eye_s, self.eye_t = source_eye_m, target_eye_m
        self.n_src, self.n_tgt = _normals_towards(source_m, source_eye_m), _normals_towards(target_m, target_eye_m)
        self.min_points = min_points

    @classmethod
    def of(
        cls,
        source_m: np.ndarray,
        target_m: np.ndarray,
        source_eye_m: np.ndarray | None,
        target_eye_m: np.ndarray | None,
    ) -> _MutualView | None:
        """The mutual view of two clouds, or None when either camera's position is unknown."""
        if source_eye_m is None or target_eye_m is None:
            return None
        return cls(
            source_m, target_m, np.asarray(source_eye_m, dtype=np.float64), np.asarray(target_eye_m, dtype=np.float64)
        )

    def of_source_points(self, keep: np.ndarray) -> _MutualView:
        """The same two views with only the source points indexed by ``keep`` (their normals as they were
        estimated on the whole cloud)."""
        view = copy.copy(self)
        view.src, view.n_src = self.src[keep], self.n_src[keep]
        return view

    def seen(self, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Masks of the source and target points the other camera sees too, under ``T``."""
        R, t = T[:3, :3], T[:3, 3]
        seen_s = np.sum((self.n_src @ R.T) * (self.eye_t - (self.src @ R.T + t)), axis=1) > 0
        seen_t = np.sum((self.n_tgt @ R) * (self.eye_s - (self.tgt - t) @ R), axis=1) > 0
        return seen_s, seen_t

    def refine(self, T: np.ndarray, rounds: int = 2, max_corr_m: float = 0.02) -> tuple[np.ndarray, float]:
        """``T`` refit on the mutually seen points, and its score: the lesser of the shares of mutually
        seen source and target points matched within ``max_corr_m``, less their mean distance (normalised)."""
        for _ in range(rounds):
            seen_s, seen_t = self.seen(T)
            if seen_s.sum() < self.min_points or seen_t.sum() < self.min_points:
                return T, -1.0
            T, _ = icp_yaw(self.src[seen_s], self.tgt[seen_t], T, max_corr_m, 30)
        seen_s, seen_t = self.seen(T)
        if seen_s.sum() < self.min_points or seen_t.sum() < self.min_points:
            return T, -1.0
        s, t = self.src[seen_s] @ T[:3, :3].T + T[:3, 3], self.tgt[seen_t]
        d_s, _ = cKDTree(t).query(s, k=1)
        d_t, _ = cKDTree(s).query(t, k=1)
        fit = min(float(np.mean(d_s < max_corr_m)), float(np.mean(d_t < max_corr_m)))
        return T, fit - float(np.mean(np.minimum(np.concatenate([d_s, d_t]), max_corr_m))) / max_corr_m


AXIS_MAX_SPREAD_M: float = 0.002
"""A cloud lies on a surface of revolution when its side points' distance from the fitted vertical axis
varies by at most this (median absolute deviation per 1 cm height band; a box's side faces spread
over centimetres)."""
MIN_SIDE_POINTS: int = 20

AXIS_MAX_OVERHANG_M: float = 0.008
AXIS_MAX_OVERHANG_SHARE: float = 0.1
"""A surface of revolution's points (its top and lid too) all lie within its radius of its axis: a cloud
whose points (98th percentile) reach further beyond the side points' radius than the larger of
``AXIS_MAX_OVERHANG_M`` and this share of that radius is not one (a chip bag's pillowed flank fits an arc
of 9 cm radius that its top overhangs by 1.4 cm; a bottle's and a bowl's clouds, by 0.1–0.4 cm)."""


def vertical_axis(cloud_m: np.ndarray, band_m: float = 0.01) -> np.ndarray | None:
    """(2,) world xy of the vertical axis the object's surface revolves about, or None when the cloud
    (N, 3) is not (part of) a surface of revolution about a vertical axis.

    Only side surfaces count (normals within 45° of horizontal: a top face or a floor is a disc to
    any shape); the axis is the least-squares centre whose distance to the points is constant within
    each height band. Accepted when that distance varies by ≤ ``AXIS_MAX_SPREAD_M``, the radius is
    no larger than the cloud is wide (a flat face fits a huge circle equally well) and no point overhangs
    the radius (:data:`AXIS_MAX_OVERHANG_SHARE`)."""
    if len(cloud_m) < MIN_SIDE_POINTS:
        return None
    every = np.asarray(cloud_m)
    P = every[np.abs(_normals(cloud_m, 0.015, 30)[:, 2]) < np.sqrt(0.5)]
    if len(P) < MIN_SIDE_POINTS:
        return None
    band = np.unique(np.floor((P[:, 2] - P[:, 2].min()) / band_m).astype(int), return_inverse=True)[1]
    count = np.bincount(band)

    def residual(c: np.ndarray) -> np.ndarray:
        r = np.hypot(P[:, 0] - c[0], P[:, 1] - c[1])
        return r - (np.bincount(band, r) / count)[band]

    c0 = P[:, :2].mean(axis=0)
    fits = [least_squares(residual, c0 + d) for d in 0.03 * np.array([[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1]])]
    c = min(fits, key=lambda f: f.cost).x
    radius = float(np.median(np.hypot(P[:, 0] - c[0], P[:, 1] - c[1])))
    width = float(np.ptp(P[:, :2], axis=0).max())
    if np.median(np.abs(residual(c))) > AXIS_MAX_SPREAD_M or radius > width:
        return None
    reach = float(np.percentile(np.hypot(every[:, 0] - c[0], every[:, 1] - c[1]), 98))
    if reach - radius > max(AXIS_MAX_OVERHANG_M, AXIS_MAX_OVERHANG_SHARE * radius):
        return None
    return c


FACE_CLUSTER_MIN: float = 0.6
"""A cloud has box-like faces when the yaws of its vertical faces' normals, taken modulo 90°, agree this
well (mean resultant length of 4·yaw; uniform directions — a cylinder, a sphere — give ≈ 0)."""
MAX_FACE_CORRECTION_RAD: float = np.deg2rad(30.0)


def face_yaw(cloud_m: np.ndarray, normals: np.ndarray | None = None) -> float | None:
    """The yaw (rad, modulo 90°) of a box-like object's vertical faces from its cloud (N, 3) — or from
    its (N, 3) surface normals (3 cm neighbourhoods, either sign) when given — or None
    when its vertical surfaces do not face four ways 90° apart. Any visible side faces tell it, so
    two cameras that see different faces of one cabinet agree on it to a degree or so, where ICP on
    the faces both see (a thin frame, a top seen at a grazing angle) left 5–17°."""
    if len(cloud_m) < MIN_SIDE_POINTS:
        return None
    n = _normals(cloud_m, 0.03, 60) if normals is None else normals
    n = n[np.abs(n[:, 2]) < 0.3]
    if len(n) < MIN_SIDE_POINTS:
        return None
    z = np.mean(np.exp(4j * np.arctan2(n[:, 1], n[:, 0])))
    return float(np.angle(z) / 4) if abs(z) >= FACE_CLUSTER_MIN else None


def _face_refine(
    source_m: np.ndarray, target_m: np.ndarray, T: np.ndarray, mutual: _MutualView | None, max_corr_m: float = 0.02
) -> np.ndarray:
    """``T`` with its yaw set by the two clouds' face yaws (the multiple of 90° nearest ``T``'s yaw) and
    its translation refit, when both clouds are box-like and the correction is under 30°; else ``T``."""
    phi_s = face_yaw(
        source_m, None if mutual is None else mutual.n_src
    )  # the mutual view's normals, turned to a camera
    phi_t = face_yaw(target_m, None if mutual is None else mutual.n_tgt)
    if phi_s is None or phi_t is None:
        return T
    yaw0 = float(np.arctan2(T[1, 0], T[0, 0]))
    d = phi_t - phi_s
    yaw = d + np.pi / 2 * np.round((yaw0 - d) / (np.pi / 2))
    if abs(np.angle(np.exp(1j * (yaw - yaw0)))) > MAX_FACE_CORRECTION_RAD:
        return T
    src, tgt = source_m, target_m
    if mutual is not None:
        seen_s, seen_t = mutual.seen(T)
        if seen_s.sum() >= mutual.min_points and seen_t.sum() >= mutual.min_points:
            src, tgt = source_m[seen_s], target_m[seen_t]
    R = yaw_matrix(yaw)
    c = src.mean(
        axis=0
    )  # keep the source's centroid where T put it, then refit the translation under the corrected yaw
    return _fit_translation_to_planes(src, tgt, R, T[:3, :3] @ c + T[:3, 3] - R @ c, max_corr_m)


def _fit_translation_to_planes(
    source_m: np.ndarray, target_m: np.ndarray, R: np.ndarray, t0: np.ndarray, max_corr_m: float, rounds: int = 5
) -> np.ndarray:
    """(4, 4) rotation ``R`` with the translation (from ``t0``) that puts the rotated source points on
    the target's local planes (point-to-plane least squares over neighbours within ``max_corr_m``,
    damped towards the current translation along directions no plane constrains). A face only one
    cloud has — a drawer pulled out further than in the demo — then cannot drag the fit along the
    faces it lies beside, as nearest-neighbour averaging does."""
    tree = cKDTree(target_m)
    n_t = _normals(target_m, 0.03, 60)
    moved = source_m @ R.T
    t = np.asarray(t0, dtype=np.float64).copy()
    for _ in range(rounds):
        d, idx = tree.query(moved + t, k=1)
        near = d < max_corr_m
        if near.sum() < 3:
            break
        A = n_t[idx[near]]
        r = np.sum(A * (target_m[idx[near]] - moved[near] - t), axis=1)
        step = np.linalg.solve(A.T @ A + 1e-2 * np.eye(3), A.T @ r)
        t = t + step
        if np.linalg.norm(step) < 1e-4:
            break
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, t
    return T


def register(
    source_m: np.ndarray,
    target_m: np.ndarray,
    around_yaw: float | None = None,
    source_eye_m: np.ndarray | None = None,
    target_eye_m: np.ndarray | None = None,
) -> tuple[np.ndarray, float, bool]:
    """(4, 4) translation + yaw taking ``source`` onto ``target``, its fitness, and whether the object is
    axisymmetric. Both clouds on a surface of revolution about a vertical axis: the translation from
    one axis to the other (z from the clouds' tops), no yaw; else :func:`register_yaw`, refined on the
    surfaces both cameras see when their positions are given."""
    a_src, a_tgt = vertical_axis(source_m), vertical_axis(target_m)
    tree = cKDTree(target_m)
    if a_src is None or a_tgt is None:
        mutual = _MutualView.of(source_m, target_m, source_eye_m, target_eye_m)
        T, _ = register_yaw(source_m, target_m, around_yaw=around_yaw, mutual=mutual)
        T = _face_refine(source_m, target_m, T, mutual)
        F = footprint_register(source_m, target_m, 0.0 if around_yaw is None else around_yaw)
        if F is not None and half_turn_gap(T, F) > FOOTPRINT_MAX_DISAGREEMENT_RAD:
            T = F  # the fit superposed faces that are not the same face: the footprint outranks it
        return T, fitness(source_m, T, tree), False
    T = np.eye(4)
    T[:2, 3] = a_tgt - a_src
    T[2, 3] = np.percentile(target_m[:, 2], 95) - np.percentile(source_m[:, 2], 95)
    return T, fitness(source_m, T, tree), True


FOOTPRINT_MATCH_M: float = 0.015
"""Two views show one object's whole footprint when the minimum-area rectangles round their horizontal
footprints agree in both side lengths to this (a closed box seen from its side shows two whole walls,
from above its whole top: the same 26 × 20 cm to 1 mm; a cabinet's front and top from the head camera
against its front and side from the tripod differ by 3–10 cm)."""

FOOTPRINT_MIN_OBLONG_M: float = 0.02
"""A footprint rectangle gives a yaw (modulo a half-turn) only when its sides differ by this: a square's,
or a disc's (a plate), turns by quarter-turns or freely."""

FOOTPRINT_MAX_DISAGREEMENT_RAD: float = np.deg2rad(3.0)
"""A registration's yaw further than this (modulo a half-turn) from the footprint's is overruled by it. Where
both views show the same oblong outline, the footprint's yaw was within 0.3° of the truth on every view
pair tried (a shopping bag, a laptop, a basket), where ICP left up to 12° (the bag seen on no common face,
or with the hand over its handle) or a quarter-turn; within it, ICP's finer translation stays."""

FOOTPRINT_CELL_M: float = 0.01


def footprint_rectangle(cloud_m: np.ndarray) -> tuple[np.ndarray, tuple[float, float], float]:
    """The minimum-area rectangle round a cloud's (N, 3) horizontal footprint (OpenCV's
    ``minAreaRect``): its centre (2,) world xy (m), its (long, short) side lengths (m) and the long
    side's yaw (rad, modulo π)."""
    (cx, cy), (w, h), a_deg = cv2.minAreaRect(np.ascontiguousarray(np.asarray(cloud_m, dtype=np.float32)[:, :2]))
    a = float(np.deg2rad(a_deg))
    if w < h:
        w, h, a = h, w, a + np.pi / 2
    return np.array([cx, cy], dtype=np.float64), (float(w), float(h)), a


def footprint_register(source_m: np.ndarray, target_m: np.ndarray, prefer_yaw: float = 0.0) -> np.ndarray | None:
    """(4, 4) translation + yaw taking ``source`` onto ``target`` by their footprints alone, or None
    unless both are the same oblong rectangle (:data:`FOOTPRINT_MATCH_M`, :data:`FOOTPRINT_MIN_OBLONG_M`).

    The yaw turns one rectangle's long side onto the other's, by the turn nearest ``prefer_yaw`` (rad) of
    the two a half-turn apart (a rectangle cannot tell them); the footprint centres coincide; the height
    is :func:`top_height_offset`'s. For two views that see different faces of an object (no face to
    superpose), yet each its whole outline from above or across two walls."""
    if min(len(source_m), len(target_m)) < MIN_SIDE_POINTS:
        return None
    c_s, (l_s, w_s), a_s = footprint_rectangle(source_m)
    c_t, (l_t, w_t), a_t = footprint_rectangle(target_m)
    if abs(l_s - l_t) > FOOTPRINT_MATCH_M or abs(w_s - w_t) > FOOTPRINT_MATCH_M:
        return None
    if min(l_s - w_s, l_t - w_t) < FOOTPRINT_MIN_OBLONG_M:
        return None
    turn = a_t - a_s
    turn = turn + np.pi * np.round((prefer_yaw - turn) / np.pi)
    R = yaw_matrix(turn)
    T = np.eye(4)
    T[:3, :3] = R
    T[:2, 3] = c_t - (R @ np.array([*c_s, 0.0]))[:2]
    T[2, 3] = top_height_offset(np.asarray(source_m) @ R.T + T[:3, 3], np.asarray(target_m))
    return T


def top_height_offset(source_m: np.ndarray, target_m: np.ndarray, cell_m: float = FOOTPRINT_CELL_M) -> float:
    """The height (m) that lifts ``source`` (N, 3) onto ``target`` (M, 3), already superposed in xy: the
    median, over the ``cell_m`` grid cells both footprints cover, of the two clouds' highest points'
    difference. Both cameras look down on the object, so each sees the top of what it sees (a wall's rim,
    a lid's edge); their centroids or lowest points lie on different faces (a side camera sees the walls
    down to the table, the head camera the top and a handle above it). 0 when no cell is shared."""

    def tops(P: np.ndarray) -> dict[tuple[int, int], float]:
        ij = np.floor(P[:, :2] / cell_m).astype(np.int64)
        keys, inv = np.unique(ij, axis=0, return_inverse=True)
        top = np.full(len(keys), -np.inf)
        np.maximum.at(top, inv.ravel(), P[:, 2])
        return {(int(a), int(b)): float(z) for (a, b), z in zip(keys, top, strict=True)}

    ts, tt = tops(source_m), tops(target_m)
    shared = [tt[k] - ts[k] for k in ts.keys() & tt.keys()]
    return float(np.median(shared)) if shared else 0.0


def half_turn_gap(A: np.ndarray, B: np.ndarray) -> float:
    """|yaw(A) − yaw(B)| modulo a half-turn (rad, 0 … π/2)."""
    d = np.arctan2(A[1, 0], A[0, 0]) - np.arctan2(B[1, 0], B[0, 0])
    return float(abs(np.angle(np.exp(2j * d))) / 2)


ELONGATED_RATIO: float = 1.5
"""A cloud is elongated when the spread (standard deviation) of its horizontal footprint along its long
axis is at least this many times that across it (a lying toy seen whole or from a side: 1.8–2.2)."""


def long_axis(cloud_m: np.ndarray) -> tuple[float, float] | None:
    """The yaw (rad, modulo π) of an elongated cloud's long horizontal axis, and the cloud's length along
    it (m, 5th–95th percentile); None when the footprint is not elongated (:data:`ELONGATED_RATIO`) or
    the cloud has fewer than ``MIN_SIDE_POINTS`` points."""
    xy = np.asarray(cloud_m, dtype=np.float64)[:, :2]
    if len(xy) < MIN_SIDE_POINTS:
        return None
    xy = xy - xy.mean(axis=0)
    _, sv, Vt = np.linalg.svd(xy, full_matrices=False)
    if sv[0] < ELONGATED_RATIO * sv[1]:
        return None
    lo, hi = np.percentile(xy @ Vt[0], [5, 95])
    return float(np.arctan2(Vt[0, 1], Vt[0, 0])), float(hi - lo)


def least_turn_across(
    source_m: np.ndarray,
    target_m: np.ndarray,
    fingers_yaw_rad: float,
    half_turn: bool = False,
    skew_rad: float = 0.0,
) -> tuple[np.ndarray, float] | None:
    """For a hand that wraps an elongated object across its middle: (4, 4) the translation + yaw taking
    the ``source`` cloud's footprint middle (:func:`footprint_centre`) onto the ``target``'s, turned the
    least that brings fingers pointing at ``fingers_yaw_rad`` (world, horizontal) across the target's long
    axis (:func:`long_axis`), and that turn (rad, |·| ≤ 90°); with ``half_turn``, the other turn that does
    so, π further round the other way (90° ≤ |·| ≤ 180°); with ``skew_rad`` > 0, the least turn that brings
    them within that angle of square across it (the fingers keep the person's angle where it is within
    that). None when either cloud is not elongated.
    A power grasp's fingers curl round a bar's axis, so the hand goes across it wherever the person's
    hand pointed (a reconstructed wrist is 8° off, a person's compliant fingers hold at 45° too); the
    least turn keeps the palm's orientation in the arm's reach; and a half-turn of the object changes
    nothing."""
    if skew_rad < 0.0:
        raise ValueError(f"skew_rad must be >= 0, got {skew_rad}")
    a_s, a_t = long_axis(source_m), long_axis(target_m)
    if a_s is None or a_t is None:
        return None
    turn = float(np.angle(np.exp(2j * (a_t[0] + np.pi / 2 - fingers_yaw_rad))) / 2)  # modulo π, in (-π/2, π/2]
    if half_turn:
        turn -= float(np.copysign(np.pi, turn))
    turn = float(np.copysign(max(0.0, abs(turn) - skew_rad), turn))
    R = yaw_matrix(turn)
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = footprint_centre(target_m, a_t[0]) - R @ footprint_centre(source_m, a_s[0])
    return T, turn


def footprint_centre(cloud_m: np.ndarray, axis_yaw_rad: float) -> np.ndarray:
    """(3,) the middle of a cloud's horizontal footprint along and across the axis at ``axis_yaw_rad``
    (5th–95th percentile each), at the cloud's top (95th percentile height): a partial view's centroid
    leans towards the side the camera sees, its extent's middle less (a convex object's extremes across
    the view are on its silhouette); and a camera above sees an object's top from anywhere but its flanks
    from one side, so the mean height of a view depends on where the camera stood."""
    P = np.asarray(cloud_m, dtype=np.float64)
    u = np.array([np.cos(axis_yaw_rad), np.sin(axis_yaw_rad)])
    v = np.array([-u[1], u[0]])
    mid = [0.5 * float(np.sum(np.percentile(P[:, :2] @ w, [5, 95]))) for w in (u, v)]
    return np.array([*(mid[0] * u + mid[1] * v), float(np.percentile(P[:, 2], 95))])


CREST_TOP_SHARE: float = 0.6
"""The crest of a lying object is fitted to its cloud's points within this share of the cloud's height
range (5th–95th percentile) of its top: its rounded upper part, not the flanks that meet the support."""
CREST_MIN_CURVATURE: float = 4.0
"""The fitted height's coefficient of v² across the axis (1/m, ``z ≈ c₀ + c₁·v + c₂·v² + c₃·u + c₄·u²``)
must be below minus this for the top to count as rounded across: a 6 cm wide, 4.5 cm thick pillow fits
−15 to −23; a flat top fits near 0, and its crest is nowhere in particular."""
CREST_MIN_CURVATURE_ALONG: float = 2.0
"""The same for u² along the axis, for the crest to give the middle along it too: the chip and snack bags'
pillows fit −4.5 to −6.3; a bar's straight top fits near 0 and keeps its extent's middle along it."""
CREST_MAX_RMS_M: float = 0.002
"""…and the fit must leave at most this RMS height residual (m): the chip and snack bags' tops fit within
0.4–1.4 mm (head camera, and the demo's cloud moved), a box's top with its flank 2.8–7 mm, the plush toy's
lumpy back 3.4–5.4 mm (whose grasp keeps the footprint's middle it was tuned on)."""


def crest_centre(cloud_m: np.ndarray, axis_yaw_rad: float) -> np.ndarray:
    """(3,) :func:`footprint_centre`, moved onto the crest of the object's rounded top: the vertex of a
    quadratic fitted to the top's height across and along the axis at ``axis_yaw_rad``. A camera sees
    one flank and one end of a lying pillow and not the others, so even its extent's middle leans
    0.7–1.4 cm towards that camera across it and 1.3–2.4 cm along it; the crest of a top that is
    symmetric about its middle is there however unevenly it is seen (within 2.5 mm across and 6 mm
    along on the chips and the snack bag). A top that the fit does not call rounded
    (:data:`CREST_MIN_CURVATURE`, :data:`CREST_MAX_RMS_M`), or a crest outside the footprint, keeps the
    extent's middle; so does the position along a top that is not rounded along its axis
    (:data:`CREST_MIN_CURVATURE_ALONG`)."""
    P = np.asarray(cloud_m, dtype=np.float64)
    centre = footprint_centre(P, axis_yaw_rad)
    u = np.array([np.cos(axis_yaw_rad), np.sin(axis_yaw_rad)])
    v = np.array([-u[1], u[0]])
    lo, hi = np.percentile(P[:, 2], [5, 95])
    top = P[P[:, 2] > hi - CREST_TOP_SHARE * (hi - lo)]
    if len(top) < 8:
        return centre
    a, b = top[:, :2] @ v, top[:, :2] @ u
    A = np.stack([np.ones_like(a), a, a * a, b, b * b], axis=1)
    c = np.linalg.lstsq(A, top[:, 2], rcond=None)[0]
    rms_m = float(np.sqrt(np.mean((top[:, 2] - A @ c) ** 2)))
    if c[2] > -CREST_MIN_CURVATURE or rms_m > CREST_MAX_RMS_M:
        return centre
    rounded = [(v, 1)] + ([(u, 3)] if c[4] <= -CREST_MIN_CURVATURE_ALONG else [])
    for w, k in rounded:
        crest = -c[k] / (2.0 * c[k + 1])
        w_lo, w_hi = np.percentile(P[:, :2] @ w, [5, 95])
        if w_lo <= crest <= w_hi:
            centre[:2] += (crest - float(centre[:2] @ w)) * w
    return centre
