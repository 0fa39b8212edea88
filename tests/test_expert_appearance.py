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


def test_json_round_trip_and_bad_input():
    a = describe(_patch((10, 200, 30)), MASK, *_column(0.03, 0.1))
    b = Appearance.from_json(a.to_json())
    assert colour_distance(a, b) < 1e-3 and b.height_m == pytest.approx(a.height_m, abs=1e-4)
    with pytest.raises(ValueError, match="chroma_hist"):
        Appearance.from_json({**a.to_json(), "chroma_hist": [1.0, 0.0]})
    with pytest.raises(ValueError, match="uint8"):
        describe(np.zeros((40, 40, 3)), MASK, *_column(0.03, 0.1))
    with pytest.raises(ValueError, match="mask"):
        describe(_patch((1, 2, 3)), np.ones((4, 4), bool), *_column(0.03, 0.1))
