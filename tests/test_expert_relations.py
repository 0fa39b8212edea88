"""Target–reference relations from point clouds: contact, over (non-contact), none."""

from __future__ import annotations

import numpy as np

from okami_expert.relations import relation


def _box(center, half, n=400, seed=0):
    rng = np.random.default_rng(seed)
    return np.asarray(center) + rng.uniform(-1, 1, (n, 3)) * np.asarray(half)


def _ring(center, radius, height, n=400):
    a = np.linspace(0, 2 * np.pi, n)
    z = np.linspace(0, height, n) % height
    return np.asarray(center) + np.stack([radius * np.cos(a), radius * np.sin(a), z], axis=1)


def test_stacked_boxes_are_in_contact():
    r = relation(
        _box([0, 0, 0.135], [0.03, 0.03, 0.03], n=3000), _box([0, 0, 0.05], [0.05, 0.05, 0.055], n=3000, seed=1)
    )  # touching at z = 0.105
    assert r.contact and r.kind == "contact"


def test_bottle_tipped_over_a_bowl_is_non_contact():
    bowl = _ring([0.2, 0.1, 1.0], 0.07, 0.05)
    bottle = _box([0.22, 0.1, 1.12], [0.05, 0.015, 0.015])  # lying above the bowl, 5 cm over its rim
    r = relation(bottle, bowl)
    assert not r.contact and r.over and r.kind == "non-contact"


def test_far_or_empty_is_unrelated():
    assert relation(_box([0.5, 0, 1.0], [0.02] * 3), _ring([0, 0, 1.0], 0.07, 0.05)).kind is None
    assert relation(np.zeros((0, 3)), _ring([0, 0, 1.0], 0.07, 0.05)).kind is None


def _open_box(center, half_xy, height, n=2000, seed=2):
    """Points on an open box's floor and four walls (a basket), its floor at ``center``'s z."""
    rng = np.random.default_rng(seed)
    cx, cy, cz = center
    hx, hy = half_xy
    floor = np.c_[rng.uniform(cx - hx, cx + hx, n), rng.uniform(cy - hy, cy + hy, n), np.full(n, cz)]
    z = rng.uniform(cz, cz + height, n)
    walls = [np.c_[np.full(n, cx + s * hx), rng.uniform(cy - hy, cy + hy, n), z] for s in (-1, 1)] + [
        np.c_[rng.uniform(cx - hx, cx + hx, n), np.full(n, cy + s * hy), z] for s in (-1, 1)
    ]
    return np.concatenate([floor, *walls])


def test_a_toy_dropped_into_a_basket_is_inside_it_before_it_lands():
    """Well below the rim, 2.5 cm off the floor and off the walls: not contact, not over, but inside (non-contact);
    the same toy beside the basket is unrelated though it is within the basket's enclosing circle."""
    basket = _open_box([0.0, 0.0, 1.0], (0.09, 0.13), 0.08)
    falling = _box([0.02, 0.03, 1.04], [0.03, 0.05, 0.015])
    r = relation(falling, basket)
    assert not r.contact and not r.over and r.inside and r.kind == "non-contact"
    beside = _box([0.0, 0.155, 1.03], [0.004, 0.004, 0.02])  # off its long side: in its circle, not its hull
    r = relation(beside, basket)
    assert r.centroid_over and not r.inside and r.kind is None
