"""What an object looks like, to recognise it again in another camera's view without a segmentation model:
its colour (a histogram of rg chromaticity, r/(r+g+b) and g/(r+g+b), which brightness does not change)
and its size above the table.

The plan stores one :class:`Appearance` per demo object, measured in the demo's first frame through the
demo's masks; at test time :mod:`okami_expert.scene_segmentation` measures the same descriptor on every
cluster above the table and :func:`distance` ranks them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

CHROMA_BINS: int = 16
"""Bins per chromaticity axis (r and g chromaticity, 0…1). Chromaticity rather than CIE-Lab a*b*:
measured, the demo scene lights the bowl 2.5× dimmer than the robot's scene, which moved its a*b*
histogram to a Bhattacharyya distance of 0.78 from itself."""

HEIGHT_SCALE_M: float = 0.03
"""A height or width difference of this much (or of a quarter of the object's, if more) costs half as
much as wholly different colours."""


@dataclass(frozen=True)
class Appearance:
    """Colour and size of one object in one view. ``chroma_hist``: (CHROMA_BINS², ) normalised rg-chromaticity
    histogram of its pixels; ``height_m``: its vertical extent (from the table when it stands on it);
    ``top_m``: the height of its top above the table (its height when it stands on the table with its
    sides hidden: a box seen from above); ``width_m``: its horizontal extent along its longest axis
    (metres); ``n_px``: pixels seen. Brightness
    is left out: the demo's scene lights an object differently from the robot's (measured: the bowl 2.5×
    dimmer), as a phone's exposure differs from a robot camera's."""

    chroma_hist: np.ndarray
    height_m: float
    width_m: float
    n_px: int
    top_m: float = -1.0
    """Negative: not measured (a plan from before it was), taken as ``height_m``."""

    def __post_init__(self) -> None:
        if self.top_m < 0:
            object.__setattr__(self, "top_m", self.height_m)

    def to_json(self) -> dict[str, Any]:
        return {
            "chroma_hist": [round(float(v), 5) for v in self.chroma_hist],
            "height_m": round(self.height_m, 4),
            "width_m": round(self.width_m, 4),
            "n_px": self.n_px,
            "top_m": round(self.top_m, 4),
        }

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> Appearance:
        h = np.asarray(d["chroma_hist"], dtype=np.float32)
        if h.shape != (CHROMA_BINS * CHROMA_BINS,):
            raise ValueError(f"appearance.chroma_hist must have {CHROMA_BINS * CHROMA_BINS} bins, got shape {h.shape}")
        return cls(h, float(d["height_m"]), float(d["width_m"]), int(d["n_px"]), float(d.get("top_m", -1.0)))


def vertical_extent_m(height_above_table_m: np.ndarray, rests_within_m: float = 0.02) -> float:
    """An object's height from its points' heights above the table (m): top minus bottom, the bottom
    being the table when the lowest point is within ``rests_within_m`` of it (the points next to the
    table are cut away with the table)."""
    h = np.asarray(height_above_table_m, dtype=np.float64)
    if h.size == 0:
        return 0.0
    bottom = float(np.percentile(h, 0.5))
    return top_height_m(h) - (0.0 if bottom < rests_within_m else bottom)


def top_height_m(height_above_table_m: np.ndarray) -> float:
    """The height (m) of an object's top above the table, from its points' heights (99.5th percentile,
    so that a stray point does not count): 0 for no points."""
    h = np.asarray(height_above_table_m, dtype=np.float64)
    return float(np.percentile(h, 99.5)) if h.size else 0.0


def horizontal_extent_m(points_m: np.ndarray) -> float:
    """The span (m) of world points (N, 3) along their longest horizontal axis (0.5th to 99.5th
    percentile: near the whole span, so that adding a part to an object never narrows it, as the 2nd to
    98th did when an open drawer's inside joined its cabinet)."""
    xy = np.asarray(points_m, dtype=np.float64)[:, :2]
    if len(xy) < 3:
        return 0.0
    xy = xy - xy.mean(axis=0)
    _, _, vt = np.linalg.svd(xy, full_matrices=False)
    along = xy @ vt[0]
    return float(np.percentile(along, 99.5) - np.percentile(along, 0.5))


def describe(rgb: np.ndarray, mask: np.ndarray, points_m: np.ndarray, height_above_table_m: np.ndarray) -> Appearance:
    """The appearance of the object at ``mask`` (H, W) bool in ``rgb`` (H, W, 3) uint8, given its world
    points (N, 3) and their heights above the table (N,), metres."""
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"rgb must be (H, W, 3) uint8, got {rgb.shape} {rgb.dtype}")
    if mask.shape != rgb.shape[:2]:
        raise ValueError(f"mask must be {rgb.shape[:2]}, got {mask.shape}")
    px = rgb[mask].astype(np.float32)
    n = len(px)
    chroma = px[:, :2] / np.maximum(px.sum(axis=1, keepdims=True), 1.0)
    hist, _, _ = np.histogram2d(chroma[:, 0], chroma[:, 1], bins=CHROMA_BINS, range=[[0, 1], [0, 1]])
    hist = cv2.GaussianBlur(hist.astype(np.float32), (3, 3), 0.8)  # a colour near a bin edge counts in both bins
    hist = hist.ravel() / max(float(hist.sum()), 1e-9)
    return Appearance(
        hist.astype(np.float32),
        vertical_extent_m(height_above_table_m),
        horizontal_extent_m(points_m),
        n,
        top_height_m(height_above_table_m),
    )


def colour_distance(a: Appearance, b: Appearance) -> float:
    """0 (same colours) … 1 (no colour in common): the Bhattacharyya distance of the two chromaticity
    histograms."""
    if a.n_px == 0 or b.n_px == 0:
        return 1.0
    return float(cv2.compareHist(a.chroma_hist, b.chroma_hist, cv2.HISTCMP_BHATTACHARYYA))


def distance(demo: Appearance, seen: Appearance) -> float:
    """How unlike the demo's object a seen cluster is: colour distance plus half the height and width
    differences in units of :data:`HEIGHT_SCALE_M` (or a quarter of the demo's size, if more), each
    capped at 2. 0 = identical. A view that does not show an object's bottom (a box seen from above, its
    sides hidden) cannot tell its vertical extent from its top's height above the table: the height
    compared is whichever reading of each view (:attr:`Appearance.height_m` or ``top_m``) agrees best."""

    def size_cost(a_m: float, b_m: float) -> float:
        return min(abs(a_m - b_m) / max(HEIGHT_SCALE_M, 0.25 * a_m), 2.0)

    height_cost = min(size_cost(a, b) for a in (demo.height_m, demo.top_m) for b in (seen.height_m, seen.top_m))
    return colour_distance(demo, seen) + 0.5 * height_cost + 0.5 * size_cost(demo.width_m, seen.width_m)
