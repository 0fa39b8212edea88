"""Back-projection lands on the right world points; cleaning drops an outlier and thins by voxel."""

from __future__ import annotations

import numpy as np

from okami_expert.point_clouds import backproject, clean_cloud, object_cloud


def test_backprojection_of_a_fronto_parallel_plane():
    H, W = 60, 80
    K = np.array([[50.0, 0, 39.5], [0, 50.0, 29.5], [0, 0, 1]])
    T_world_camera = np.eye(4)
    T_world_camera[:3, 3] = [1.0, 2.0, 3.0]
    T_world_camera[:3, :3] = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]  # camera looks down the world's -z
    depth = np.full((H, W), 2.0, np.float32)
    mask = np.zeros((H, W), bool)
    mask[29:31, 39:41] = True
    p = backproject(depth, mask, K, T_world_camera)
    assert p.shape == (4, 3)
    np.testing.assert_allclose(p[:, 2], 1.0)  # 2 m below a camera at z = 3
    np.testing.assert_allclose(
        p[:, :2].mean(axis=0), [1.0, 2.0], atol=1e-9
    )  # the centre pixel's ray is the optical axis


def test_clean_cloud_drops_outliers_and_downsamples():
    rng = np.random.default_rng(0)
    pts = np.vstack([rng.uniform(0, 0.1, (3000, 3)), [[1.0, 1.0, 1.0]]])
    out = clean_cloud(pts, voxel_m=0.01)
    assert len(out) < 1200 and np.all(out.max(axis=0) < 0.2)


def test_object_cloud_ignores_missing_depth():
    depth = np.zeros((10, 10), np.float32)
    depth[:5] = 1.0
    K = np.array([[10.0, 0, 4.5], [0, 10.0, 4.5], [0, 0, 1]])
    assert len(backproject(depth, np.ones((10, 10), bool), K, np.eye(4))) == 50
    cloud = object_cloud(depth, np.ones((10, 10), bool), K, np.eye(4), voxel_m=0.0)
    assert 0 < len(cloud) <= 50 and np.all(cloud[:, 2] == 1.0)
