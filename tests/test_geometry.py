"""``okami_envs.geometry``: the hinge arc a hand follows when it swings a lid, and the horizontal direction
of a hand's fingers."""

from __future__ import annotations

import numpy as np
import pytest

from okami_envs.geometry import ACROSS_MAX_SKEW_RAD, across_body, arc_between, horizontal_unit, rotation_about


def test_arc_about_a_hinge_keeps_its_radius_and_ends_where_asked():
    pivot, axis = np.array([0.1, -0.2, 1.0]), np.array([0.0, -1.0, 0.0])
    p0 = pivot + np.array([0.0, 0.05, 0.2])  # 20 cm up from the hinge, 5 cm along it
    p1 = pivot + rotation_about(axis, -np.deg2rad(100.0)) @ np.array([0.0, 0.0, 0.2]) + np.array([0.0, 0.02, 0.0])
    np.testing.assert_allclose(arc_between(p0, p1, pivot, axis, 0.0), p0, atol=1e-12)
    np.testing.assert_allclose(arc_between(p0, p1, pivot, axis, 1.0), p1, atol=1e-12)
    for s in np.linspace(0, 1, 11):
        p = arc_between(p0, p1, pivot, axis, s)
        radial = (p - pivot) - ((p - pivot) @ -axis) * -axis
        assert np.linalg.norm(radial) == pytest.approx(0.2), s
        assert (p - pivot) @ -axis == pytest.approx(0.05 + s * (0.02 - 0.05)), s
    mid = arc_between(p0, p1, pivot, axis, 0.5) - pivot
    np.testing.assert_allclose(mid[[0, 2]], rotation_about(axis, -np.deg2rad(50.0))[[0, 2]] @ [0, 0, 0.2], atol=1e-12)


def test_arc_through_the_axis_falls_back_to_a_line():
    pivot, axis = np.zeros(3), np.array([0.0, 0.0, 1.0])
    p = arc_between(np.zeros(3), np.array([0.1, 0.0, 0.0]), pivot, axis, 0.5)
    np.testing.assert_allclose(p, [0.05, 0.0, 0.0])


def test_horizontal_unit_drops_the_vertical_and_falls_back_when_vertical():
    np.testing.assert_allclose(horizontal_unit([3.0, 4.0, 10.0]), [0.6, 0.8, 0.0])
    np.testing.assert_allclose(horizontal_unit([0.0, 0.0, -1.0]), np.zeros(3))
    np.testing.assert_allclose(horizontal_unit([0.0, 0.0, -1.0], fallback=[0.0, 0.0, -1.0]), [0, 0, -1])


@pytest.mark.parametrize(("side", "y_sign"), [("right", 1.0), ("left", -1.0)])
def test_fingers_go_across_the_body_forward_and_inward(side, y_sign):
    """Across the object's body, the way that points forward and towards the midline; square across it when
    that is within the allowed skew, else turned by at most the skew."""
    R_along_x = np.eye(3)  # the object's nose along world +x: across is ±y
    f = across_body(R_along_x, side)
    skew = ACROSS_MAX_SKEW_RAD  # square across is 90° from forward: turned by the skew towards 45°
    np.testing.assert_allclose(f, [np.sin(skew), y_sign * np.cos(skew), 0.0], atol=1e-9)
    yaw = np.deg2rad(-45.0) * y_sign  # nose forward-outward: square across it is 45° inward
    Rz = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
    np.testing.assert_allclose(across_body(Rz, side), [np.sqrt(0.5), y_sign * np.sqrt(0.5), 0.0], atol=1e-9)
