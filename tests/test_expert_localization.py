"""Localisation: registration recovers a known translation + yaw; the ground-truth localiser returns
the identity on the demo's own layout and the layout change on another."""

from __future__ import annotations

import numpy as np

from okami_expert.localization import GroundTruthLocaliser, _yaw, register_yaw
from okami_expert.planner import Planner


def test_register_yaw_recovers_a_rigid_motion():
    rng = np.random.default_rng(0)
    # an L-shaped object (no symmetry): two boxes of points
    a = rng.uniform([0, 0, 0], [0.12, 0.03, 0.05], (600, 3))
    b = rng.uniform([0, 0.03, 0], [0.03, 0.10, 0.05], (400, 3))
    src = np.vstack([a, b]) + [0.1, -0.2, 1.0]
    R, t = _yaw(np.deg2rad(25.0)), np.array([0.04, 0.03, 0.0])
    tgt = src @ R.T + t
    T, fit = register_yaw(src, tgt)
    assert fit > 0.95
    np.testing.assert_allclose(src @ T[:3, :3].T + T[:3, 3], tgt, atol=0.004)


def test_ground_truth_localiser_on_the_demo_layout_and_another(record_demo, drawer_env):
    plan = Planner().plan_file(record_demo("drawer", 1, 0))
    e = drawer_env.unwrapped
    loc = GroundTruthLocaliser(e, plan.demo["K"], plan.demo["T_world_camera"], plan.demo["image_size_px"])
    cloud = plan.steps[0].arrays["target_cloud_start"].astype(np.float64)
    drawer_env.reset(seed=0)  # the demo was recorded on seed 0's layout
    D = loc.delta("cabinet", cloud)
    assert np.linalg.norm(D[:3, 3]) < 0.01 and abs(np.arctan2(D[1, 0], D[0, 0])) < np.deg2rad(3)
    T0 = e.object_pose("cabinet")
    drawer_env.reset(seed=5)
    D = loc.delta("cabinet", cloud)
    truth = e.object_pose("cabinet") @ np.linalg.inv(T0)
    p = T0[:3, 3]
    assert np.linalg.norm((D[:3, :3] @ p + D[:3, 3]) - (truth[:3, :3] @ p + truth[:3, 3])) < 0.015
