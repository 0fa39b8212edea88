"""Object point clouds in the world frame from one RGB-D frame and an instance mask (back-projection is
:func:`okami_envs.camera.backproject`, re-exported here).

Depth is z-depth in metres along the camera's optical axis (0 = no reading); the camera frame is
OpenCV's (x right, y down, z forward); ``T_world_camera`` maps camera to world coordinates.
"""

from __future__ import annotations

import numpy as np
import open3d as o3d

from okami_envs.camera import backproject


def clean_cloud(
    points_m: np.ndarray, voxel_m: float = 0.004, nb_neighbors: int = 12, std_ratio: float = 2.0
) -> np.ndarray:
    """Voxel-downsample and drop statistical outliers (open3d; ``nb_neighbors=0`` skips the outlier filter).
    Returns (M, 3) float64, M ≤ N."""
    if len(points_m) == 0:
        return np.zeros((0, 3))
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(points_m, dtype=np.float64)))
    if voxel_m > 0:
        pcd = pcd.voxel_down_sample(voxel_m)
    if nb_neighbors > 0 and len(pcd.points) > nb_neighbors + 1:
        pcd, _ = pcd.remove_statistical_outlier(nb_neighbors=nb_neighbors, std_ratio=std_ratio)
    return np.asarray(pcd.points)


def object_cloud(
    depth_m: np.ndarray, mask: np.ndarray, K: np.ndarray, T_world_camera: np.ndarray, voxel_m: float = 0.004
) -> np.ndarray:
    """The cleaned world-frame point cloud (N, 3) of one object's mask in one frame."""
    return clean_cloud(backproject(depth_m, mask, K, T_world_camera), voxel_m=voxel_m)


__all__ = ["backproject", "clean_cloud", "object_cloud"]
