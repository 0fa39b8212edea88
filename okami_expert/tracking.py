"""Object keypoint tracking in a demo video: points sampled inside each object's first-frame mask,
tracked frame to frame with OpenCV's pyramidal Lucas–Kanade and a forward–backward check.

Pixel coordinates are OpenCV's: ``u`` right, ``v`` down, origin at the top-left pixel's centre.
A point is dropped when the backward track misses its start by more than ``fb_max_px`` or when it
leaves its object's mask (an occluding hand, a point sliding onto the background); an object that
has lost more than half of its points is re-seeded inside its current mask, so tracking survives
long occlusions. The per-frame masks come from the demo (renderer segmentation in sim; a
Grounded-SAM + Cutie adapter would supply them for real video).

:class:`PointTracker` is the extension point: a CoTracker adapter would implement ``track`` with the
same inputs and outputs (and could drop the mask check, since CoTracker reports visibility itself).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import cv2
import numpy as np


@dataclass
class Tracks:
    """Tracked keypoints. ``uv`` is (T, N, 2) float32 pixels, NaN where the point is not tracked in
    that frame; ``obj`` (N,) indexes ``names``, the object each point belongs to. A slot whose point
    was lost may be re-seeded later with a new point (``born`` marks the frame)."""

    uv: np.ndarray
    obj: np.ndarray
    names: list[str]
    born: np.ndarray | None = None  # (T, N) bool: the point was (re-)seeded in that frame, not tracked into it

    def valid(self) -> np.ndarray:
        """(T, N) bool: the point is tracked in that frame."""
        return np.isfinite(self.uv[..., 0])


class PointTracker(Protocol):
    def track(
        self,
        rgb: np.ndarray,
        instance_ids: np.ndarray,
        objects: dict[str, int],
        depth_m: np.ndarray | None = None,
        movers: tuple[int, ...] = (),
    ) -> Tracks:
        """Track points on each object of ``objects`` ({name: instance id}) through ``rgb``
        (T, H, W, 3) uint8, given per-frame ``instance_ids`` (T, H, W), optionally depth (T, H, W)
        in metres and the instance ids of ``movers`` (the person) whose boundaries are unreliable."""
        ...


class LucasKanadeTracker:
    """Pyramidal Lucas–Kanade (``cv2.calcOpticalFlowPyrLK``) with a forward–backward check.

    Args:
        points_per_object: keypoints per object (Shi–Tomasi corners first, then random mask pixels).
        win_px: LK window side; levels: pyramid levels above the full image.
        fb_max_px: largest forward–backward error kept.
        mask_tolerance_px: a point within this distance of its object's mask still counts as on it.
        reseed_below: re-seed an object when fewer than this fraction of its points survive.
        occluder_px, occluder_gap_m: with depth, a point within ``occluder_px`` of a pixel more than
            ``occluder_gap_m`` nearer the camera is dropped (it sits on an occluding edge).
    """

    def __init__(
        self,
        points_per_object: int = 48,
        win_px: int = 7,
        levels: int = 3,
        fb_max_px: float = 1.0,
        mask_tolerance_px: int = 1,
        reseed_below: float = 0.5,
        occluder_px: int = 1,
        occluder_gap_m: float = 0.02,
        seed: int = 0,
    ) -> None:
        self.n = points_per_object
        self.lk = dict(
            winSize=(win_px, win_px),
            maxLevel=levels,
            criteria=(cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 30, 0.01),
        )
        self.fb_max_px = fb_max_px
        self.tol = mask_tolerance_px
        self.reseed_below = reseed_below
        self.seed = seed
        self.occluder_px = occluder_px
        self.occluder_gap_m = occluder_gap_m

    def _sample(self, gray: np.ndarray, mask: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
        """Up to ``n`` points (n, 2) inside ``mask``: good features first, random interior pixels after."""
        inner = cv2.erode(mask.astype(np.uint8), np.ones((3, 3), np.uint8))
        if inner.sum() < 4:
            inner = mask.astype(np.uint8)
        pts = cv2.goodFeaturesToTrack(gray, maxCorners=n, qualityLevel=0.01, minDistance=3, mask=inner)
        pts = np.zeros((0, 2), np.float32) if pts is None else pts.reshape(-1, 2)
        if len(pts) < n:
            vs, us = np.nonzero(inner)
            if len(us):
                k = rng.choice(len(us), size=min(n - len(pts), len(us)), replace=False)
                pts = np.concatenate([pts, np.stack([us[k], vs[k]], axis=1).astype(np.float32)])
        return pts.astype(np.float32)

    def track(
        self,
        rgb: np.ndarray,
        instance_ids: np.ndarray,
        objects: dict[str, int],
        depth_m: np.ndarray | None = None,
        movers: tuple[int, ...] = (),
    ) -> Tracks:
        """Also drops points within ``occluder_px`` of a pixel of the instances ``movers`` (the person),
        in front or behind: their motion drags an LK window that straddles the boundary."""
        T = rgb.shape[0]
        rng = np.random.default_rng(self.seed)
        names = list(objects)
        kernel = np.ones((2 * self.tol + 1, 2 * self.tol + 1), np.uint8)
        gray = [cv2.cvtColor(f, cv2.COLOR_RGB2GRAY) for f in rgb]
        H, W = gray[0].shape
        # slots: each object owns `n` columns; re-seeding writes new points into dead slots
        uv = np.full((T, len(names) * self.n, 2), np.nan, np.float32)
        obj = np.repeat(np.arange(len(names)), self.n)
        born = np.zeros(uv.shape[:2], bool)
        for k, name in enumerate(names):
            p = self._sample(gray[0], instance_ids[0] == objects[name], self.n, rng)
            uv[0, k * self.n : k * self.n + len(p)] = p
        for t in range(1, T):
            alive = np.isfinite(uv[t - 1, :, 0])
            if alive.any():
                p0 = uv[t - 1, alive].reshape(-1, 1, 2)
                # (OpenCV's stubs reject None for nextPts, which the function accepts: no initial guess)
                p1, st1, _ = cv2.calcOpticalFlowPyrLK(gray[t - 1], gray[t], p0, None, **self.lk)  # type: ignore[call-overload]
                pb, st2, _ = cv2.calcOpticalFlowPyrLK(gray[t], gray[t - 1], p1, None, **self.lk)  # type: ignore[call-overload]
                fb = np.linalg.norm((pb - p0).reshape(-1, 2), axis=1)
                ok = (st1.ravel() == 1) & (st2.ravel() == 1) & (fb < self.fb_max_px)
                p1 = p1.reshape(-1, 2)
                u, v = np.round(p1[:, 0]).astype(int), np.round(p1[:, 1]).astype(int)
                ok &= (u >= 0) & (u < W) & (v >= 0) & (v < H)
                idx = np.flatnonzero(alive)
                if movers:
                    near_mover = (
                        cv2.dilate(
                            np.isin(instance_ids[t], movers).astype(np.uint8),
                            np.ones((2 * self.occluder_px + 1,) * 2, np.uint8),
                        )
                        > 0
                    )
                for k, name in enumerate(names):
                    sel = ok & (obj[idx] == k)
                    if sel.any():
                        mine = instance_ids[t] == objects[name]
                        on = cv2.dilate(mine.astype(np.uint8), kernel)[v[sel], u[sel]] > 0
                        if (
                            depth_m is not None
                        ):  # beside an occluding edge (a hand in front) a point slides with the occluder
                            on &= ~occluded_edge(depth_m[t], ~mine, self.occluder_gap_m, self.occluder_px)[
                                v[sel], u[sel]
                            ]
                        if movers:
                            on &= ~near_mover[v[sel], u[sel]]
                        sel[np.flatnonzero(sel)[~on]] = False
                    ok[obj[idx] == k] = sel[obj[idx] == k]
                uv[t, idx[ok]] = p1[ok]
            for k, name in enumerate(names):  # re-seed objects that lost too many points
                cols = slice(k * self.n, (k + 1) * self.n)
                dead = ~np.isfinite(uv[t, cols, 0])
                if dead.mean() > 1.0 - self.reseed_below:
                    mask = instance_ids[t] == objects[name]
                    if mask.sum() >= 4:
                        p = self._sample(gray[t], mask, int(dead.sum()), rng)
                        slots = np.flatnonzero(dead)[: len(p)] + k * self.n
                        uv[t, slots] = p[: len(slots)]
                        born[t, slots] = True
        return Tracks(uv=uv, obj=obj, names=names, born=born)


def occluded_edge(depth_m: np.ndarray, others: np.ndarray, gap_m: float, radius_px: int) -> np.ndarray:
    """(H, W) bool: pixels within ``radius_px`` of a pixel of ``others`` (H, W) bool at least ``gap_m`` nearer
    the camera."""
    d = np.where(others & (depth_m > 0), depth_m, np.inf).astype(np.float32)
    nearest = cv2.erode(d, np.ones((2 * radius_px + 1, 2 * radius_px + 1), np.uint8))
    return nearest < depth_m - gap_m


def keypoint_speeds_m_s(
    tracks: Tracks,
    depth_m: np.ndarray,
    instance_ids: np.ndarray,
    objects: dict[str, int],
    K: np.ndarray,
    fps: float,
    max_speed_m_s: float = 3.0,
    top_fraction: float = 0.25,
) -> np.ndarray:
    """(T, n_objects) image-plane speed of each object's keypoints in m/s, frame t-1 to t (row 0 is 0):
    the mean over the fastest ``top_fraction`` of its points of ``|Δuv| · z / f``, with ``z`` the
    median depth of the object's mask in that frame.

    Image-plane, like the paper's keypoint velocities (motion along the optical axis is not seen),
    and scaled by the object's median depth rather than each point's: a point on a depth edge inside
    the object (a drawer's rim against its cabinet) would otherwise jump between two depths. The
    fastest share, not all points: an articulated object (a cabinet whose drawer slides) moves only
    in part; for a rigid object the two are the same. Speeds are capped at ``max_speed_m_s``."""
    T = tracks.uv.shape[0]
    f = 0.5 * (K[0, 0] + K[1, 1])
    disp_px = np.linalg.norm(tracks.uv[1:] - tracks.uv[:-1], axis=-1)  # NaN where either end is lost
    if tracks.born is not None:
        disp_px[tracks.born[1:]] = np.nan  # a re-seeded slot holds a new point, not the old one moved
    out = np.zeros((T, len(tracks.names)))
    for k, name in enumerate(tracks.names):
        z = np.array(
            [
                np.median(depth_m[t][(instance_ids[t] == objects[name]) & (depth_m[t] > 0)])
                if np.any(instance_ids[t] == objects[name])
                else np.nan
                for t in range(1, T)
            ]
        )
        z = np.nan_to_num(z, nan=float(np.nanmedian(z)) if np.isfinite(z).any() else 1.0)
        sp = np.minimum(disp_px[:, tracks.obj == k] * (z[:, None] / f) * fps, max_speed_m_s)
        s = np.sort(np.where(np.isfinite(sp), sp, -1.0), axis=1)[:, ::-1]
        cnt = (s >= 0).sum(axis=1)
        top = np.maximum(1, np.ceil(top_fraction * cnt)).astype(int)
        csum = np.cumsum(np.maximum(s, 0.0), axis=1)
        out[1:, k] = np.where(cnt > 0, csum[np.arange(T - 1), top - 1] / top, 0.0)
    return out
