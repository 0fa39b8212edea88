"""The point clouds of a demo's objects frame by frame, and whether (and which of) their points moved:
occlusion-aware, since a point hidden behind a hand in one frame has not moved."""

from __future__ import annotations

import cv2
import numpy as np
from scipy.spatial import cKDTree

from okami_envs.human.demo_file import HumanDemo
from okami_expert.point_clouds import backproject, clean_cloud
from okami_expert.scene_segmentation import TablePlane, trim_mask

HIDDEN_GAP_M: float = 0.005
"""A point is hidden in a frame when something else is at least this much nearer the camera around its pixel."""
OCCLUDED_SHARE: float = 0.8
"""A frame's cloud of an object is occluded or cut short by its mask when it holds less than this share of
the points of an earlier frame's cloud of the object in the same place (:meth:`DemoClouds.fullest_view`)."""
SAME_PLACE_MOVED: float = 0.05
"""An earlier frame shows an object where it is now when at most this share of the points seen now
lies away from that frame's cloud (a drawer opened since moves 17% of its cabinet)."""
SAME_PLACE_SEEN: float = 0.5
"""… judged only when at least this share of the points seen now is in view in the earlier frame."""
SAME_PLACE_MIN_POINTS: int = 20
"""… and only when at least this many points are seen now: a held toy showing 5 points between the
fingers says nothing about where it is."""


class DemoClouds:
    """Per-(object, frame) world point clouds of a demo's objects (metres), computed on demand and cached,
    and the motion tests on them. ``ids``: object name → instance id in the demo's masks; ``voxel_m``: the
    clouds' voxel size; ``moved_m``: a point farther than this from the object's other cloud has moved;
    ``plane``: the table, to trim each mask to its object (:func:`~okami_expert.scene_segmentation.trim_mask`:
    a segmenter's mask spills onto the table and the background behind the object's edge)."""

    def __init__(
        self, demo: HumanDemo, ids: dict[str, int], voxel_m: float, moved_m: float, plane: TablePlane | None = None
    ) -> None:
        if demo.instance_ids is None:
            raise ValueError("DemoClouds needs a demo with instance masks")
        self.demo, self.ids, self.voxel_m, self.moved_m, self.plane = demo, ids, voxel_m, moved_m, plane
        self.instance_ids: np.ndarray = demo.instance_ids
        self._cache: dict[tuple[str, int], np.ndarray] = {}
        self._moving_part: dict[str, float] = {}

    def get(self, name: str | None, t: int, clean: bool = True) -> np.ndarray:
        """The cloud of ``name`` in frame ``t``: voxel-downsampled, and outlier-filtered when ``clean``
        (motion tests use unfiltered clouds: the filter drops different points of differently occluded views)."""
        if name is None or name not in self.ids:
            return np.zeros((0, 3))
        key = (name if clean else "raw:" + name, int(t))
        if key not in self._cache:
            d = self.demo
            mask = self.instance_ids[t] == self.ids[name]
            if self.plane is not None:
                mask = trim_mask(mask, d.depth_m[t], d.K, d.T_world_camera, self.plane)
            pts = backproject(d.depth_m[t], mask, d.K, d.T_world_camera)
            self._cache[key] = (
                clean_cloud(pts, self.voxel_m) if clean else clean_cloud(pts, self.voxel_m, nb_neighbors=0)
            )
        return self._cache[key]

    def fullest_view(self, name: str | None, t: int, stride: int = 2) -> int:
        """The frame whose cloud of ``name`` stands for it at frame ``t``: ``t`` itself, unless its cloud is
        occluded (a hand or arm in front) or cut short by its mask (:data:`OCCLUDED_SHARE`) and an earlier
        frame (every ``stride``-th) shows the object in the same place (:data:`SAME_PLACE_MOVED`: all but a
        few of the points seen at ``t`` lie on that frame's cloud) more fully; then the fullest such frame (the latest
        of equals). The plan's cloud of an object is what the robot registers its own view to: a partial
        one lets a box-like basket fit its view a quarter-turn off."""
        if name is None or name not in self.ids:
            return t
        pts_now = self.get(name, t, clean=False)
        if len(pts_now) < SAME_PLACE_MIN_POINTS:
            return t
        n_now = len(self.get(name, t))
        best, n_best = t, n_now
        for t2 in range(t - stride, -1, -stride):
            other = self.get(name, t2, clean=False)
            # the cleaned cloud holds at most the raw one's points: a raw view too small is skipped unfiltered
            if len(other) < 5 or len(other) <= n_best or n_now >= OCCLUDED_SHARE * len(other):
                continue
            n2 = len(self.get(name, t2))
            if n2 <= n_best or n_now >= OCCLUDED_SHARE * n2:
                continue
            moved, seen = self._moved_mask(pts_now, other, t2, name, self.moved_m)
            # positive evidence only: most of what is seen now is in view in frame t2, and lies on it
            if seen.sum() >= SAME_PLACE_SEEN * len(pts_now) and np.mean(moved[seen]) <= SAME_PLACE_MOVED:
                best, n_best = t2, n2
        return best

    def _nearest_other(self, name: str, t: int) -> np.ndarray:
        """(H, W) depth of the nearest pixel of anything but ``name`` in a 5×5 neighbourhood (inf where none)."""
        key = ("~" + name, int(t))
        if key not in self._cache:
            d = self.demo
            others = (self.instance_ids[t] != self.ids[name]) & (d.depth_m[t] > 0)
            self._cache[key] = cv2.erode(
                np.where(others, d.depth_m[t], np.inf).astype(np.float32), np.ones((5, 5), np.uint8)
            )
        return self._cache[key]

    def moving_part(self, name: str, step: int = 5) -> float:
        """The largest share of ``name``'s points ever moved from where they were in frame 0: 1 for an
        object carried away, the drawer's share of a cabinet, 0 for an object that never moves."""
        if name not in self._moving_part:
            T = self.demo.n_frames
            shares = [self.moved_share(name, 0, t, self.moved_m) for t in range(step, T, step)]
            self._moving_part[name] = float(np.nanmax(shares)) if np.isfinite(shares).any() else 0.0
        return self._moving_part[name]

    def static_part(self, name: str | None, t0: int, step: int = 5, min_share: float = 0.5) -> np.ndarray:
        """The points of ``name``'s frame-``t0`` cloud that never moved in the demo (within ``moved_m`` of
        the object's cloud in every ``step``-th frame where they are not hidden): a cabinet without its
        drawer. An object that moved as a whole (less than ``min_share`` static) is returned whole."""
        pts = self.get(name, t0)
        if name is None or len(pts) == 0:
            return pts
        moved = np.zeros(len(pts), bool)
        for t in range(0, self.demo.n_frames, step):
            other = self.get(name, t, clean=False)
            if len(other) >= 5:
                moved |= self._moved_mask(pts, other, t, name, self.moved_m)[0]
        return pts[~moved] if np.mean(~moved) >= min_share else pts

    def moved_share(self, name: str, a: int, b: int, moved_m: float) -> float:
        """Share of ``name``'s points that moved between frames ``a`` and ``b`` by more than ``moved_m``.

        Both ways, the larger: points of one frame's cloud are checked against the other frame's cloud,
        except those that the other frame shows hidden behind something nearer the camera (a hand over
        the bottle hides its points; they have not moved). NaN when the object is (almost) out of sight."""
        pa, pb = self.get(name, a, clean=False), self.get(name, b, clean=False)
        if len(pa) < 5 or len(pb) < 5:
            return float("nan")
        return max(self._moved_from(pb, pa, a, name, moved_m), self._moved_from(pa, pb, b, name, moved_m))

    def _moved_from(self, pts: np.ndarray, other: np.ndarray, t_other: int, name: str, moved_m: float) -> float:
        moved, seen = self._moved_mask(pts, other, t_other, name, moved_m)
        return float(np.mean(moved[seen])) if seen.sum() >= 5 else 0.0

    def _moved_mask(
        self, pts: np.ndarray, other: np.ndarray, t_other: int, name: str, moved_m: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Per point of ``pts``: moved (farther than ``moved_m`` from ``other``, the cloud of frame ``t_other``,
        not hidden there behind something nearer the camera, and not on a surface that frame shows at its
        pixel and depth outside every object's mask), and seen (not hidden)."""
        d = self.demo
        far = cKDTree(other).query(pts, k=1)[0] > moved_m
        T_cw = np.linalg.inv(d.T_world_camera)
        pc = pts @ T_cw[:3, :3].T + T_cw[:3, 3]
        H, W = d.depth_m.shape[1:]
        u = np.round(pc[:, 0] / pc[:, 2] * d.fx + d.cx).astype(int)
        v = np.round(pc[:, 1] / pc[:, 2] * d.fy + d.cy).astype(int)
        inside = (u >= 0) & (u < W) & (v >= 0) & (v < H) & (pc[:, 2] > 0)
        hidden = np.zeros(len(pts), bool)
        hidden[inside] = self._nearest_other(name, t_other)[v[inside], u[inside]] < pc[inside, 2] - HIDDEN_GAP_M
        seen = ~hidden
        # a point the other frame shows a surface at (its pixel, its depth) that no object's mask claims was
        # cut off by that frame's mask boundary (a segmenter's mask shrinks and grows frame to frame), not
        # moved: a snack bag's rim, eroded in one frame, read 75% of the bag moved while the hand hovered
        unclaimed = np.zeros(len(pts), bool)
        iv, iu = v[inside], u[inside]
        unclaimed[inside] = (np.abs(d.depth_m[t_other][iv, iu] - pc[inside, 2]) < moved_m) & ~np.isin(
            self.instance_ids[t_other][iv, iu], list(self.ids.values())
        )
        return far & seen & ~unclaimed, seen
