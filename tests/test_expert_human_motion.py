"""Cleaning the motion track: outlier frames are replaced, smoothing keeps the shape, rotations stay rotations."""

from __future__ import annotations

import numpy as np

from okami_envs.geometry import rotation_about
from okami_expert import human_motion


def test_outlier_frame_is_replaced_by_interpolation():
    t = np.linspace(0, 1, 60)
    pos = np.stack([t, 0 * t, 0 * t], axis=1)[:, None, :]  # (T, 1, 3)
    pos[30, 0] += [0.0, 0.3, 0.0]
    clean, bad = human_motion.reject_outliers(pos)
    assert bad[30, 0] and bad.sum() == 1
    np.testing.assert_allclose(clean[30, 0], [t[30], 0, 0], atol=1e-9)


def test_smoothing_keeps_a_quadratic_and_damps_jitter():
    t = np.linspace(0, 2, 61)
    x = np.stack([t**2, t, 0 * t], axis=1)
    np.testing.assert_allclose(human_motion.smooth_positions(x, fps=30.0), x, atol=1e-9)
    noisy = x + np.random.default_rng(0).normal(0, 0.01, x.shape)
    err = lambda y: np.abs(y - x).mean()  # noqa: E731
    assert err(human_motion.smooth_positions(noisy, fps=30.0)) < 0.6 * err(noisy)


def test_smoothed_rotations_are_rotations_near_the_originals():
    rng = np.random.default_rng(1)
    R = np.stack(
        [rotation_about([0, 0, 1], a) @ rotation_about(rng.normal(size=3), 0.05) for a in np.linspace(0, 1, 40)]
    )
    S = human_motion.smooth_rotations(R, fps=30.0)
    np.testing.assert_allclose(S @ np.swapaxes(S, -1, -2), np.broadcast_to(np.eye(3), S.shape), atol=1e-9)
    np.testing.assert_allclose(np.linalg.det(S), 1.0, atol=1e-9)
    ang = np.arccos(np.clip((np.trace(np.swapaxes(S, -1, -2) @ R, axis1=-2, axis2=-1) - 1) / 2, -1, 1))
    assert ang.max() < 0.1
