"""The warping equations: the warped trajectory starts at the robot's pose, ends at the transformed
demo end pose, and keeps the demo's shape when nothing moved."""

from __future__ import annotations

import numpy as np

from okami_envs.geometry import rotation_about
from okami_expert.warping import object_delta, path_warp_weights, warp_trajectory, warp_weights


def _T(R, p):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def _demo(n=40):
    t = np.linspace(0, 1, n)
    return np.stack(
        [
            _T(
                rotation_about([0, 0, 1], 0.5 * s) @ rotation_about([1, 0, 0], 0.2),
                [0.1 + 0.2 * s, -0.2 + 0.1 * np.sin(3 * s), 1.1 + 0.05 * s],
            )
            for s in t
        ]
    )


def test_start_and_end_land_on_the_transformed_points():
    X = _demo()
    T_obj_demo = _T(rotation_about([0, 0, 1], 0.3), [0.25, -0.1, 1.0])
    T_obj_test = _T(rotation_about([0, 0, 1], -0.4), [0.15, 0.05, 1.0])
    D = object_delta(T_obj_test, T_obj_demo)
    S = _T(rotation_about([0, 1, 0], 0.3), [-0.05, -0.25, 1.2])
    W = warp_trajectory(X, S, D)
    np.testing.assert_allclose(W[0], S, atol=1e-12)
    np.testing.assert_allclose(W[-1], D @ X[-1], atol=1e-12)
    # the hand ends in the same pose relative to the object as in the demo
    np.testing.assert_allclose(np.linalg.inv(T_obj_test) @ W[-1], np.linalg.inv(T_obj_demo) @ X[-1], atol=1e-12)
    # rotations stay rotations
    R = W[:, :3, :3]
    np.testing.assert_allclose(R @ np.swapaxes(R, 1, 2), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)


def test_identity_warp_keeps_the_demo_and_translation_shifts_it():
    X = _demo()
    np.testing.assert_allclose(warp_trajectory(X, X[0], np.eye(4)), X, atol=1e-12)
    shift = _T(np.eye(3), [0.05, -0.02, 0.0])
    W = warp_trajectory(X, shift @ X[0], shift)
    np.testing.assert_allclose(W[:, :3, 3] - X[:, :3, 3], np.broadcast_to([0.05, -0.02, 0.0], (len(X), 3)), atol=1e-12)


def test_weights():
    a = warp_weights(11)
    assert a[0] == 0.0 and a[-1] == 1.0 and np.all(np.diff(a) >= 0)
    np.testing.assert_allclose(warp_weights(5, "linear"), np.linspace(0, 1, 5))


def test_explicit_end_pose():
    X = _demo()
    S, E = X[0].copy(), X[-1].copy()
    E[:3, 3] += [0.02, 0.03, -0.01]
    W = warp_trajectory(X, S, np.eye(4), T_world_end=E)
    np.testing.assert_allclose(W[0], S, atol=1e-12)
    np.testing.assert_allclose(W[-1], E, atol=1e-12)


def test_settled_warp_keeps_the_end_of_the_demo_relative_to_the_object():
    X = _demo()
    S = X[0].copy()
    S[:3, 3] += [0.2, -0.1, 0.05]
    D = np.eye(4)
    D[:3, 3] = [0.03, 0.02, 0.0]
    a = warp_weights(len(X), settle_fraction=0.4)
    W = warp_trajectory(X, S, D, alpha=a)
    late = a == 1.0
    assert late.sum() >= 0.4 * len(X) - 1
    np.testing.assert_allclose(W[late], D @ X[late], atol=1e-12)


def test_path_weights_hold_through_a_lift_and_advance_with_the_carry():
    """A lift of 12 cm then a carry of 30 cm: the warp stays at 0 through the lift and rises with the
    distance carried; a path with no horizontal travel is weighted by its length, a still one by time."""
    lift = np.column_stack([np.zeros(5), np.zeros(5), np.linspace(0.0, 0.12, 5)])
    carry = np.column_stack([np.linspace(0.05, 0.3, 6), np.zeros(6), np.full(6, 0.12)])
    a = path_warp_weights(np.concatenate([lift, carry]))
    np.testing.assert_allclose(a[:5], 0.0)
    assert np.all(np.diff(a) >= 0) and a[-1] == 1.0 and 0.3 < a[7] < 0.7
    settled = path_warp_weights(np.concatenate([lift, carry]), settle_fraction=0.35)
    assert settled[-2] == 1.0 and settled[5] > a[5]  # done before the carry's end, and sooner
    np.testing.assert_allclose(path_warp_weights(lift), np.array([0.0, 0.104, 0.5, 0.896, 1.0]), atol=1e-3)
    np.testing.assert_allclose(path_warp_weights(np.zeros((5, 3))), warp_weights(5))
