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
