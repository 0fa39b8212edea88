"""Spatial relations between two objects' world-frame point clouds (z up, metres).

``contact``: the clouds come within ``contact_m`` of each other. ``over``: the target's centroid
and a fair share of its points lie above the reference, inside its horizontal footprint (a bottle tipped over a
bowl, a lid above a pot, a toy in a basket). Both are what OKAMI calls the target–reference relation;
a plan step records it as ``contact`` or ``non-contact``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

CONTACT_M: float = 0.015
OVER_FRACTION: float = 0.25
OVER_MARGIN_M: float = 0.01


@dataclass(frozen=True)
class Relation:
    """How ``target`` relates to ``reference``: gap in m (closest points), share of the target over it."""

    gap_m: float
    over_fraction: float
    centroid_over: bool = False  # the target's centroid is inside the reference's footprint

    @property
    def contact(self) -> bool:
        return self.gap_m < CONTACT_M

    @property
    def over(self) -> bool:
        return self.centroid_over and self.over_fraction >= OVER_FRACTION

    @property
    def related(self) -> bool:
        return self.contact or self.over

    @property
    def kind(self) -> str | None:
        """'contact', 'non-contact' (over, not touching) or None (unrelated)."""
        return "contact" if self.contact else "non-contact" if self.over else None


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
    return Relation(gap, float(np.mean(inside & above)), centroid_in)
