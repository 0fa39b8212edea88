"""Appearance descriptors: brightness does not change an object's colour, other colours and sizes do;
extents in metres; a JSON round trip; bad input named."""

from __future__ import annotations

import numpy as np
import pytest

from okami_expert.appearance import (
    Appearance,
    colour_distance,
    describe,
    distance,
    horizontal_extent_m,
    top_height_m,
    vertical_extent_m,
)


def _patch(rgb: tuple[int, int, int], scale: float = 1.0, noise: int = 6, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    img = np.clip(np.array(rgb) * scale + rng.integers(-noise, noise + 1, (40, 40, 3)), 0, 255)
    return img.astype(np.uint8)


def _column(radius_m: float, height_m: float, n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(1)
    a, z = rng.uniform(0, np.pi, n), rng.uniform(0.0, height_m, n)  # the half a camera sees
    pts = np.column_stack([radius_m * np.cos(a), radius_m * np.sin(a), 1.0 + z])
    return pts, z


MASK = np.ones((40, 40), bool)


def test_a_dimmer_view_of_the_same_colour_is_the_same_colour():
    pts, h = _column(0.05, 0.05)
    bright = describe(_patch((50, 90, 205)), MASK, pts, h)
    dim = describe(_patch((50, 90, 205), scale=0.4), MASK, pts, h)
    other = describe(_patch((205, 90, 50)), MASK, pts, h)
    assert colour_distance(bright, dim) < 0.3
    assert colour_distance(bright, other) > 0.9
    assert distance(bright, dim) < distance(bright, other)


def test_size_separates_objects_of_one_colour():
    bowl = describe(_patch((50, 90, 205)), MASK, *_column(0.07, 0.05))
    cup = describe(_patch((50, 90, 205)), MASK, *_column(0.02, 0.05))
    tall = describe(_patch((50, 90, 205)), MASK, *_column(0.07, 0.15))
    assert bowl.width_m == pytest.approx(0.14, abs=0.01) and bowl.height_m == pytest.approx(0.05, abs=0.005)
    assert distance(bowl, cup) > 0.5 and distance(bowl, tall) > 0.5


def test_extents():
    assert vertical_extent_m(np.linspace(0.005, 0.1, 50)) == pytest.approx(0.1, abs=0.003)  # stands on the table
    assert vertical_extent_m(np.linspace(0.2, 0.3, 50)) == pytest.approx(0.1, abs=0.003)  # held in the air
    line = np.column_stack([np.linspace(0, 0.3, 100), np.linspace(0, 0.4, 100), np.zeros(100)])
    assert horizontal_extent_m(line) == pytest.approx(0.5, abs=0.01)


def _box_top(side_m: float, top_m: float, n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """A box's top face alone (its sides hidden, as from above), on a table at z = 1 m."""
    rng = np.random.default_rng(2)
    xy = rng.uniform(-side_m / 2, side_m / 2, (n, 2))
    return np.column_stack([xy, np.full(n, 1.0 + top_m)]), np.full(n, top_m)


def test_a_box_seen_from_above_is_as_tall_as_its_top():
    """Seen from above, a box's top alone has no vertical extent: its top's height above the table is the
    height it is matched by, against a side-on view that saw it stand on the table. A box of another
    height still differs."""
    top_pts, top_h = _box_top(0.2, 0.15)
    from_above = describe(_patch((180, 140, 90)), MASK, top_pts, top_h)
    assert from_above.height_m == pytest.approx(0.0, abs=1e-6) and from_above.top_m == pytest.approx(0.15)
    side_pts, side_h = _box_top(0.2, 0.15)
    side_h = np.concatenate([side_h, np.linspace(0.004, 0.15, 200)])  # its front face, down to the table
    side_pts = np.concatenate([side_pts, np.column_stack([np.zeros(200), np.full(200, -0.1), 1.0 + side_h[-200:]])])
    side_on = describe(_patch((180, 140, 90), scale=0.6), MASK, side_pts, side_h)
    assert side_on.height_m == pytest.approx(0.15, abs=0.003)
    assert distance(side_on, from_above) < 0.3
    flat = describe(_patch((180, 140, 90)), MASK, *_box_top(0.2, 0.05))
    assert distance(side_on, flat) > distance(side_on, from_above) + 0.5
    assert top_height_m(np.array([])) == 0.0


def test_json_round_trip_and_bad_input():
    a = describe(_patch((10, 200, 30)), MASK, *_column(0.03, 0.1))
    b = Appearance.from_json(a.to_json())
    assert colour_distance(a, b) < 1e-3 and b.height_m == pytest.approx(a.height_m, abs=1e-4)
    assert b.top_m == pytest.approx(a.top_m, abs=1e-4)
    old = {k: v for k, v in a.to_json().items() if k != "top_m"}  # a plan from before tops were measured
    assert Appearance.from_json(old).top_m == pytest.approx(a.height_m, abs=1e-4)
    with pytest.raises(ValueError, match="chroma_hist"):
        Appearance.from_json({**a.to_json(), "chroma_hist": [1.0, 0.0]})
    with pytest.raises(ValueError, match="uint8"):
        describe(np.zeros((40, 40, 3)), MASK, *_column(0.03, 0.1))
    with pytest.raises(ValueError, match="mask"):
        describe(_patch((1, 2, 3)), np.ones((4, 4), bool), *_column(0.03, 0.1))
