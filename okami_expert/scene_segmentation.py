"""Finding the plan's objects in one head-camera RGB-D frame from the camera alone — no renderer
segmentation, no object poses.

The offline default, :class:`ClusterSegmenter`: the robot's own pixels are masked first (the frame's
``robot_mask``, from a robot-only depth render at the measured joint state: what a real robot does with
its URDF); the table is the largest horizontal plane (RANSAC, open3d); the pixels above it are grouped
into clusters (connected in the image, cut where the depth jumps); the clusters are matched to the
plan's objects by appearance (colour and size, :mod:`okami_expert.appearance`), one cluster per object
(Hungarian assignment over all of them), and pieces next to a matched cluster join it when the union
looks more like the object (an open drawer's inside and its cabinet's top); an object no cluster
matches alone is looked for among unions of the pieces left over (a bag's top and its handle).

:class:`ObjectSegmenter` is the interface a learned segmenter plugs into on a real robot (Grounded-SAM,
SAM 2 prompted with the object names, ...): frame + object names → one boolean mask per object found.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol

import cv2
import numpy as np
import open3d as o3d
from scipy.optimize import linear_sum_assignment
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from okami_envs.camera import backproject
from okami_expert.appearance import Appearance, describe, distance

TABLE_INLIER_M: float = 0.002
"""RANSAC inlier distance of the table plane (the simulator's depth is exact to ~0.1 mm; a real depth
camera needs more)."""

ABOVE_TABLE_M: float = 0.003
"""Points at least this high above the table plane belong to objects: low enough to keep a bowl's
5 mm floor (measured: at 8 mm two thirds of the bowl's pixels were cut and it no longer matched)."""

MAX_ABOVE_TABLE_M: float = 0.6
"""Points higher than this above the table are not on it (nothing the robot reaches for stands so tall)."""

DEPTH_JUMP_M: float = 0.025
"""Neighbouring pixels whose depths differ by more than this are on different objects (one in front of
the other). A surface seen at a grazing angle steps ~2 cm a pixel at 80° from the head camera's 224²
pixels, so a smaller jump would cut it; objects side by side are split by the table seen between them."""

MIN_CLUSTER_PX: int = 30
"""Clusters of fewer pixels are noise (a spilt salt grain, an object's sliver behind another)."""

MAX_MATCH_COST: float = 1.3
"""A cluster further than this (:func:`okami_expert.appearance.distance`) from every plan object is
left unmatched: something else on the table."""

ROBOT_DEPTH_TOL_M: float = 0.01
"""A pixel is the robot's where the robot-only render is within this of the measured depth (or nearer)."""


class NoTable(RuntimeError):
    """No horizontal plane in view to stand objects on."""


@dataclass(frozen=True)
class RGBDFrame:
    """One camera frame: ``rgb`` (H, W, 3) uint8, ``depth_m`` (H, W) z-depth in metres, intrinsics ``K``
    (3, 3), ``T_world_camera`` (4, 4, OpenCV camera axes), and ``robot_mask`` (H, W) bool, the robot's own
    pixels (all False when unknown)."""

    rgb: np.ndarray
    depth_m: np.ndarray
    K: np.ndarray
    T_world_camera: np.ndarray
    robot_mask: np.ndarray

    def __post_init__(self) -> None:
        h, w = self.depth_m.shape
        if self.rgb.shape != (h, w, 3):
            raise ValueError(f"rgb must be {(h, w, 3)} to match depth, got {self.rgb.shape}")
        if self.robot_mask.shape != (h, w):
            raise ValueError(f"robot_mask must be {(h, w)}, got {self.robot_mask.shape}")


class ObjectSegmenter(Protocol):
    """Image (+ depth) and object names → one (H, W) bool mask per object found; a name not found is
    left out. A learned segmenter (Grounded-SAM, SAM 2 prompted by name) needs only ``frame.rgb``; the
    offline :class:`ClusterSegmenter` uses depth and the robot mask too."""

    def segment(self, frame: RGBDFrame, names: Sequence[str]) -> dict[str, np.ndarray]: ...


@dataclass(frozen=True)
class TablePlane:
    """The table top: ``normal`` (3,) unit, world frame, pointing up; a point's height above the table
    is ``p · normal + offset_m`` (metres)."""

    normal: np.ndarray
    offset_m: float

    def height_m(self, points_m: np.ndarray) -> np.ndarray:
        return np.asarray(points_m, dtype=np.float64) @ self.normal + self.offset_m


def robot_pixels(depth_m: np.ndarray, robot_depth_m: np.ndarray, tol_m: float = ROBOT_DEPTH_TOL_M) -> np.ndarray:
    """(H, W) bool: where the robot is what the camera sees — its robot-only depth render is in front of,
    or within ``tol_m`` of, the measured depth (pixels without robot render as the far plane), grown by
    one pixel to take the silhouette's edge."""
    robot_depth_m = np.asarray(robot_depth_m)
    drawn = robot_depth_m < 0.999 * float(robot_depth_m.max()) if robot_depth_m.size else robot_depth_m > 0
    mask = drawn & (robot_depth_m <= depth_m + tol_m)
    return cv2.dilate(mask.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)


def fit_table_plane(points_m: np.ndarray, max_planes: int = 3, seed: int = 0) -> tuple[TablePlane, np.ndarray]:
    """The horizontal plane (normal within ~18° of world up) with most of ``points_m`` (N, 3) on it:
    RANSAC (open3d) plane after plane, each one's inliers removed before the next. Returns the plane and
    its inlier mask (N,)."""
    pts = np.asarray(points_m, dtype=np.float64)
    idx = np.arange(len(pts))
    rng = np.random.default_rng(seed)
    if len(idx) > 30000:  # RANSAC on a subsample, the plane's inliers found on all points after
        idx = np.sort(rng.choice(idx, 30000, replace=False))
    o3d.utility.random.seed(seed)
    best: tuple[int, TablePlane] | None = None
    left = idx
    for _ in range(max_planes):
        if len(left) < 100:
            break
        pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts[left]))
        (a, b, c, d), inl = pcd.segment_plane(TABLE_INLIER_M, 3, 200)
        n = np.array([a, b, c])
        norm = float(np.linalg.norm(n))
        n, d = n / norm, d / norm
        if n[2] < 0:
            n, d = -n, -d
        if n[2] > 0.95 and (best is None or len(inl) > best[0]):
            best = (len(inl), TablePlane(n, float(d)))
        left = np.delete(left, inl)
    if best is None:
        raise NoTable(f"no horizontal plane among {len(pts)} points (tried {max_planes} planes)")
    plane = best[1]
    return plane, np.abs(plane.height_m(pts)) < TABLE_INLIER_M


PIECE_GAP_M: float = 0.05
"""Pieces of a mask farther than this from its largest piece are not the object (:func:`trim_mask`)."""


def trim_mask(
    mask: np.ndarray, depth_m: np.ndarray, K: np.ndarray, T_world_camera: np.ndarray, plane: TablePlane
) -> np.ndarray:
    """The part of an object's (H, W) mask that is the object: above the table, and its depth-connected
    pieces within :data:`PIECE_GAP_M` of the largest, or of a piece kept so (a basket's far wall, joined to
    its front by a side wall). A segmenter's mask that spills past the object's edge (Cutie's, a dilated
    one) takes table pixels and the background seen past the edge; the table is cut by height and the
    background by its distance (an open drawer's front, a piece of its own, stays)."""
    out = np.zeros_like(mask, dtype=bool)
    v, u, pts, _, labels = _pieces_above_table(
        mask & (depth_m > 0) & np.isfinite(depth_m), depth_m, K, T_world_camera, plane
    )
    if len(v) == 0:
        return out
    keep = np.zeros(int(labels.max()) + 1, bool)
    keep[int(np.argmax(np.bincount(labels)))] = True
    grown = True
    while grown:
        tree = cKDTree(pts[keep[labels]])
        near = np.array([not k and _gap_m(tree, pts[labels == lab]) < PIECE_GAP_M for lab, k in enumerate(keep)])
        keep |= near
        grown = bool(near.any())
    sel = keep[labels]
    out[v[sel], u[sel]] = True
    return out


@dataclass
class Cluster:
    """One group of points above the table: its pixels ``mask`` (H, W), world points ``points_m`` (N, 3),
    their heights above the table ``heights_m`` (N,) and its :class:`~okami_expert.appearance.Appearance`."""

    mask: np.ndarray
    points_m: np.ndarray
    heights_m: np.ndarray
    appearance: Appearance


def depth_components(v: np.ndarray, u: np.ndarray, depth_m: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Connected components of the pixels (``v``, ``u``) (rows, columns; (N,) each) with depths
    ``depth_m`` (N,): 4-neighbours are joined unless their depths jump by more than :data:`DEPTH_JUMP_M`.
    Returns one label per pixel (N,), 0 … n-1.

    In the image rather than in 3D (a DBSCAN of the points): a face seen at a grazing angle has its
    points centimetres apart in depth yet stays one piece in the image (measured: DBSCAN at 1.2 cm cut
    the drawer task's cabinet into 6 clusters)."""
    n = len(v)
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    index = -np.ones(shape, dtype=np.int64)
    index[v, u] = np.arange(n)
    rows, cols = [], []
    for dv, du in ((0, 1), (1, 0)):
        a = index[: shape[0] - dv, : shape[1] - du]
        b = index[dv:, du:]
        both = (a >= 0) & (b >= 0)
        ia, ib = a[both], b[both]
        near = np.abs(depth_m[ia] - depth_m[ib]) < DEPTH_JUMP_M
        rows.append(ia[near])
        cols.append(ib[near])
    r, c = np.concatenate(rows), np.concatenate(cols)
    graph = coo_matrix((np.ones(len(r), dtype=np.int8), (r, c)), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    return labels


def _pieces_above_table(
    valid: np.ndarray,
    depth_m: np.ndarray,
    K: np.ndarray,
    T_world_camera: np.ndarray,
    plane: TablePlane,
    points_m: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The pixels of ``valid`` (H, W, each with a depth reading) standing above the table, as rows, columns,
    world points (N, 3), heights above the table (N,) and :func:`depth_components` labels (N,).
    ``points_m``: the pixels' points, when already back-projected."""
    v, u = np.nonzero(valid)  # backproject keeps this row-major order
    pts = backproject(depth_m, valid, K, T_world_camera) if points_m is None else points_m
    h = plane.height_m(pts)
    above = (h > ABOVE_TABLE_M) & (h < MAX_ABOVE_TABLE_M)
    v, u, pts, h = v[above], u[above], pts[above], h[above]
    return v, u, pts, h, depth_components(v, u, np.asarray(depth_m, dtype=np.float64)[v, u], valid.shape)


def clusters_above_table(frame: RGBDFrame, seed: int = 0) -> tuple[TablePlane, list[Cluster]]:
    """The table plane and the clusters of points standing on or over it (robot pixels excluded),
    largest first."""
    h, w = frame.depth_m.shape
    depth = np.asarray(frame.depth_m, dtype=np.float64)
    far = float(depth.max()) if depth.size else 0.0
    valid = (depth > 0) & (depth < 0.999 * far) & ~frame.robot_mask
    pts = backproject(depth, valid, frame.K, frame.T_world_camera)
    plane, _ = fit_table_plane(pts, seed=seed)
    vv, uu, pts, height, labels = _pieces_above_table(valid, depth, frame.K, frame.T_world_camera, plane, pts)
    if len(pts) == 0:
        return plane, []
    out = []
    for lab in range(int(labels.max()) + 1):
        sel = labels == lab
        if sel.sum() < MIN_CLUSTER_PX:
            continue
        mask = np.zeros((h, w), bool)
        mask[vv[sel], uu[sel]] = True
        out.append(Cluster(mask, pts[sel], height[sel], describe(frame.rgb, mask, pts[sel], height[sel])))
    out.sort(key=lambda c: -len(c.points_m))
    return plane, out


MERGE_GAP_M: float = 0.05
"""A piece touching a matched cluster in the image and this close to it in 3D (nearest points) may be part
of the same object: a cabinet's top and the inside of its open drawer, cut apart by the depth jump
between them, touch in the image and lie 2–3 cm apart (measured; a 2 cm limit left the drawer's inside
out on 3 of 20 layouts and the cabinet's yaw came out 90° wrong on those)."""

MERGE_SLACK: float = 0.05
"""A piece joins when the union looks at most this much less like the object (appearance distance) than
the cluster alone, or still looks like it within :data:`MERGE_MATCH`: the demo's view shows little of an
open drawer's inside, so adding it can cost up to 0.1 against a close match."""

MERGE_MATCH: float = 0.6
"""A union this close to the object (appearance distance) is still the object: half :data:`MAX_MATCH_COST`."""


@dataclass
class ClusterSegmenter:
    """The offline :class:`ObjectSegmenter`: clusters above the table matched to the plan's objects by
    appearance (``appearances``: object name → its look in the demo). Every known object competes for the
    clusters at once, so a cluster goes to the object it resembles most (Hungarian assignment); a cluster
    matching none within ``max_cost`` (a distractor) is nobody's. Unclaimed pieces touching a matched
    cluster in the image and near it in 3D join it while the union looks about as much like the object
    (an articulated object's parts).
    An object that no cluster matches alone is then looked for among unions of the pieces left over (a
    shopping bag's top and its handle, cut apart by the depth jump between them).
    ``last_costs`` keeps the last assignment's costs."""

    appearances: Mapping[str, Appearance]
    max_cost: float = MAX_MATCH_COST
    last_costs: dict[str, float] = field(default_factory=dict)

    def segment(self, frame: RGBDFrame, names: Sequence[str]) -> dict[str, np.ndarray]:
        unknown = [n for n in names if n not in self.appearances]
        if unknown:
            raise KeyError(f"no appearance for {unknown}: the plan knows {sorted(self.appearances)}")
        _, clusters = clusters_above_table(frame)
        known = list(self.appearances)
        self.last_costs = {}
        if not clusters:
            return {}
        cost = np.array([[distance(self.appearances[n], c.appearance) for c in clusters] for n in known])
        rows, cols = linear_sum_assignment(np.minimum(cost, 10.0))
        owner = {int(c): known[r] for r, c in zip(rows, cols, strict=True) if cost[r, c] <= self.max_cost}
        trees = [cKDTree(c.points_m) for c in clusters]
        found: dict[str, list[int]] = {}
        for seed_i, name in owner.items():
            parts, best = self._grow(
                name, seed_i, float(cost[known.index(name), seed_i]), clusters, trees, owner, frame
            )
            self.last_costs[name] = best
            found[name] = parts
        # an object no cluster matched alone may be in pieces (a handle above a box, cut off by the depth
        # jump between them): the free pieces are grown as a matched cluster is, and the best union within
        # ``max_cost`` is the object (a second pass: what matched alone is left as it was)
        for name in [n for n in known if n not in found]:
            taken = set(owner) | {p for parts in found.values() for p in parts}
            grown = [
                self._grow(name, j, float(cost[known.index(name), j]), clusters, trees, taken, frame)
                for j in range(len(clusters))
                if j not in taken
            ]
            parts, best = min(grown, key=lambda g: g[1], default=([], np.inf))
            if best <= self.max_cost:
                self.last_costs[name] = best
                found[name] = parts
        return {n: np.logical_or.reduce([clusters[p].mask for p in found[n]]) for n in names if n in found}

    def _grow(
        self,
        name: str,
        seed_i: int,
        seed_cost: float,
        clusters: list[Cluster],
        trees: list[cKDTree],
        taken: Collection[int],
        frame: RGBDFrame,
    ) -> tuple[list[int], float]:
        """Cluster ``seed_i`` (appearance distance ``seed_cost`` from ``name``) with the pieces not in
        ``taken`` that touch it in the image and lie near it in 3D (:data:`MERGE_GAP_M`), added one at a time
        while the union looks about as much like ``name`` (:data:`MERGE_SLACK`, :data:`MERGE_MATCH`): the
        pieces and the lowest distance met."""
        parts, best = [seed_i], seed_cost
        while True:
            free = [j for j in range(len(clusters)) if j not in taken and j not in parts]
            union = np.logical_or.reduce([clusters[p].mask for p in parts])
            rim = cv2.dilate(union.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
            near = [
                j
                for j in free
                if (rim & clusters[j].mask).any()
                and any(_gap_m(trees[p], clusters[j].points_m) < MERGE_GAP_M for p in parts)
            ]
            if not near:
                return parts, best
            trial = [(self._union_cost(name, clusters, parts + [j], frame.rgb), j) for j in near]
            c_new, j = min(trial)
            if c_new > max(best + MERGE_SLACK, MERGE_MATCH):
                return parts, best
            parts.append(j)
            best = min(best, c_new)

    def _union_cost(self, name: str, clusters: list[Cluster], parts: list[int], rgb: np.ndarray) -> float:
        mask = np.logical_or.reduce([clusters[p].mask for p in parts])
        points = np.concatenate([clusters[p].points_m for p in parts])
        heights = np.concatenate([clusters[p].heights_m for p in parts])
        return distance(self.appearances[name], describe(rgb, mask, points, heights))


def _gap_m(tree: cKDTree, points_m: np.ndarray) -> float:
    """The distance (m) between the nearest points of a cloud (its k-d tree) and ``points_m``."""
    d, _ = tree.query(points_m[:: max(1, len(points_m) // 500)], k=1)
    return float(d.min())
