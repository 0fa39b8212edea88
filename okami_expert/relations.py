"""Spatial relations between two objects' world-frame point clouds (z up, metres).

``contact``: the clouds come within ``contact_m`` of each other. ``over``: the target's centroid
and a fair share of its points lie above the reference, inside its horizontal footprint (a bottle tipped over a
bowl, a lid above a pot). ``inside``: the target's centroid and a fair share of its points lie within the
convex hull of the reference's horizontal footprint, above its lowest points (a toy dropped into a basket,
below its rim but not yet touching what the camera sees of it). All are what OKAMI calls the
target–reference relation; a plan step records it as ``contact`` or ``non-contact``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import Delaunay, QhullError, cKDTree

CONTACT_M: float = 0.015
OVER_FRACTION: float = 0.25
OVER_MARGIN_M: float = 0.01


@dataclass(frozen=True)
class Relation:
    """How ``target`` relates to ``reference``: gap in m (closest points), share of the target over it."""

    gap_m: float
    over_fraction: float
    centroid_over: bool = False  # the target's centroid is inside the reference's footprint
    inside_fraction: float = 0.0  # share of the target within the footprint's hull, above the reference's bottom
    centroid_inside: bool = False  # the target's centroid is within that hull

    @property
    def contact(self) -> bool:
        return self.gap_m < CONTACT_M

    @property
    def over(self) -> bool:
        return self.centroid_over and self.over_fraction >= OVER_FRACTION

    @property
    def inside(self) -> bool:
        return self.centroid_inside and self.inside_fraction >= OVER_FRACTION

    @property
    def related(self) -> bool:
        return self.contact or self.over or self.inside

    @property
    def kind(self) -> str | None:
        """'contact', 'non-contact' (over, not touching) or None (unrelated)."""
        return "contact" if self.contact else "non-contact" if (self.over or self.inside) else None


def relation(target_m: np.ndarray, reference_m: np.ndarray) -> Relation:
    """The relation of the ``target`` cloud (N, 3) to the ``reference`` cloud (M, 3); empty clouds relate to nothing."""
    if len(target_m) == 0 or len(reference_m) == 0:
        return Relation(np.inf, 0.0)
    gap = float(cKDTree(reference_m).query(target_m, k=1)[0].min())
    c = np.median(reference_m[:, :2], axis=0)
    radius = np.percentile(np.linalg.norm(reference_m[:, :2] - c, axis=1), 95) + OVER_MARGIN_M
    top = np.percentile(reference_m[:, 2], 95)
    inside = np.linalg.norm(target_m[:, :2] - c, axis=1) < radius
    above = target_m[:, 2] > top - OVER_MARGIN_M
    centroid_in = bool(np.linalg.norm(np.median(target_m[:, :2], axis=0) - c) < radius)
    in_hull, centroid_in_hull = _in_footprint_hull(target_m, reference_m)
    above_bottom = target_m[:, 2] > np.percentile(reference_m[:, 2], 5)
    return Relation(
        gap, float(np.mean(inside & above)), centroid_in, float(np.mean(in_hull & above_bottom)), centroid_in_hull
    )


def _in_footprint_hull(target_m: np.ndarray, reference_m: np.ndarray) -> tuple[np.ndarray, bool]:
    """Which target points, and whether the target's median, lie within the convex hull of the reference's
    horizontal footprint (no margin); nothing does when the reference's points are degenerate."""
    try:
        hull = Delaunay(reference_m[:, :2])
    except (QhullError, ValueError):
        return np.zeros(len(target_m), dtype=bool), False
    median = np.median(target_m[:, :2], axis=0, keepdims=True)
    return hull.find_simplex(target_m[:, :2]) >= 0, bool(hull.find_simplex(median)[0] >= 0)
