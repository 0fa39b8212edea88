"""Head-camera geometry: projection agrees with segmentation, back-projected depth with the scene."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from okami_envs.env import HEAD_CAMERA_KEY


@pytest.mark.parametrize("task", ["salt", "drawer", "laptop", "toy", "snacks", "bagging"])
def test_object_point_projects_onto_its_segment(rgbd_envs, task):
    env = rgbd_envs[task]
    for seed in range(3):
        obs, _ = env.reset(seed=seed)
        seg = obs["segmentation"][HEAD_CAMERA_KEY]
        cam = env.camera_params()
        for name in env.task.object_names:
            inst = env.instance_names.index(name)
            # a point on the object's visible top surface: the highest point of its top geoms
            body = env.model.body(name).id
            geoms = [
                g
                for g in range(env.model.ngeom)
                if env.model.body_rootid[env.model.geom_bodyid[g]] == body and env.model.geom_group[g] < 3
            ]
            top = max(geoms, key=lambda g: env.data.geom_xpos[g][2])
            u, v = np.round(cam.project(env.data.geom_xpos[top])[0]).astype(int)
            assert 0 <= u < cam.width and 0 <= v < cam.height
            patch = seg[max(v - 1, 0) : v + 2, max(u - 1, 0) : u + 2]
            assert (patch == inst).any(), f"{name} (id {inst}) not at its projected pixel {(u, v)}: {np.unique(patch)}"


@pytest.mark.parametrize("task", ["salt", "drawer", "laptop", "toy", "snacks", "bagging"])
def test_backprojected_depth_lands_on_the_true_surface(rgbd_envs, task):
    """Back-project depth at 400 random pixels and compare with the surface point that a ray cast
    through the same pixel hits (``mj_ray`` against the rendered geoms)."""
    env = rgbd_envs[task]
    obs, _ = env.reset(seed=1)
    depth = obs["depth"][HEAD_CAMERA_KEY]
    cam = env.camera_params()
    np.testing.assert_allclose(obs["camera"][HEAD_CAMERA_KEY]["K"], cam.K, rtol=1e-6)
    np.testing.assert_allclose(obs["camera"][HEAD_CAMERA_KEY]["T_world_camera"], cam.T_world_camera, atol=1e-6)
    rng = np.random.default_rng(0)
    v, u = rng.integers(0, cam.height, 400), rng.integers(0, cam.width, 400)
    mask = np.zeros_like(depth, dtype=bool)
    mask[v, u] = True
    vv, uu = np.nonzero(mask)
    pts = cam.backproject(depth, mask)
    groups = np.array([1, 1, 1, 0, 0, 0], dtype=np.uint8)
    geomid = np.zeros(1, dtype=np.int32)
    origin = cam.T_world_camera[:3, 3]
    errs = []
    for p, vi, ui in zip(pts, vv, uu, strict=True):
        ray_cam = np.array([(ui - cam.cx) / cam.fx, (vi - cam.cy) / cam.fy, 1.0])
        ray = cam.T_world_camera[:3, :3] @ ray_cam
        dist = mujoco.mj_ray(env.model, env.data, origin, ray / np.linalg.norm(ray), groups, 1, -1, geomid)
        if dist < 0 or dist > 3.0:
            continue
        errs.append(np.linalg.norm(origin + dist * ray / np.linalg.norm(ray) - p))
    errs = np.array(errs)
    assert len(errs) > 300
    assert np.percentile(errs, 99) < 0.01, np.sort(errs)[-5:]


def test_camera_frame_convention(drawer_env):
    """OpenCV camera frame: +z looks forward and down at the table, +x points to the robot's right."""
    cam = drawer_env.camera_params()
    R = cam.T_world_camera[:3, :3]
    assert R[2, 2] < -0.8  # optical axis points down
    assert R[1, 0] < -0.9  # image x (right) is world -y (the robot's right)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-9)


def test_head_camera_sees_both_hands_at_ready_and_the_whole_workspace(drawer_rgbd):
    """Both palms project inside the image at the ready posture, and so do the corners of the union of
    all placement regions (every task), at table height."""
    from okami_envs import ik
    from okami_envs.tasks import TASKS

    env = drawer_rgbd
    env.reset(seed=0)
    cam = env.camera_params()
    for side in ("right", "left"):
        u, v = cam.project(env.data.site_xpos[env.model.site(ik.KNUCKLE_SITES[side]).id])[0]
        assert 0 <= u < cam.width and 0 <= v < cam.height, (side, u, v)
    for task in TASKS.values():
        for region in task().placements().values():
            for x in region.x_range_m:
                for y in region.y_range_m:
                    u, v = cam.project(np.array([x, y, 1.0]))[0]
                    assert 0 <= u < cam.width and 0 <= v < cam.height, (task.name, x, y, u, v)


def test_single_pass_depth_matches_mujocos_depth_pass(drawer_rgbd):
    """Depth read from the RGB frame's buffer equals MuJoCo's own depth-only pass."""
    env = drawer_rgbd
    env.reset(seed=2)
    ours = env.render_camera(depth=True)["depth"]
    theirs = env.render_camera(depth=True, rgb=False)["depth"]  # falls back to Renderer's depth pass
    near = theirs < 3.0
    assert near.mean() > 0.5
    assert np.abs(ours[near] - theirs[near]).max() < 2e-3
