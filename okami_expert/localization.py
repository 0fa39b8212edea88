"""Test-time object localisation: the rigid motion ``T_Δ`` (translation + yaw, world frame) that takes
an object from where it was in the demo to where it is now.

* :class:`VisionLocaliser` — the object's partial cloud from the robot head camera (depth +
  segmentation) is registered to the plan's cloud of the object (centroid alignment, a yaw search,
  then point-to-point ICP in open3d, projected to translation + yaw).
* :class:`GroundTruthLocaliser` — no vision: the object in its true state, rendered from the demo
  camera's viewpoint with the robot hidden, registered to the plan's cloud the same way.

Both raise :class:`NotVisible` when the object cannot be seen (too few points).
"""

from __future__ import annotations

import mujoco
import numpy as np
import open3d as o3d
from scipy.spatial import cKDTree

from okami_envs.geometry import rotation_about
from okami_expert.point_clouds import backproject, clean_cloud

MIN_POINTS: int = 15
SCORE_TIE: float = 0.03
"""Registrations scoring within this of the best are equally good (a cylinder fits at every yaw); the
one closest to the preferred yaw wins — the smallest turn explains the view."""


YAW_PENALTY: float = 0.3
"""Score lost per half-turn away from the preferred yaw: a partial view of a near-symmetric object
(a bottle, a bowl, a box) fits several yaws almost equally; the least turn wins unless clearly worse."""


def _pick(cands: list[tuple[float, np.ndarray]], prefer_yaw: float) -> tuple[np.ndarray, float]:
    dist = lambda T: abs(np.angle(np.exp(1j * (np.arctan2(T[1, 0], T[0, 0]) - prefer_yaw))))  # noqa: E731
    adj = [(c[0] - YAW_PENALTY * dist(c[1]) / np.pi, c) for c in cands]
    best = max(a for a, _ in adj)
    ties = [c for a, c in adj if a >= best - SCORE_TIE]
    score, T = min(ties, key=lambda c: dist(c[1]))
    return T, score


class NotVisible(RuntimeError):
    """An object the plan needs is not (enough) in view."""


def _yaw(theta: float) -> np.ndarray:
    """3×3 rotation about world z."""
    return rotation_about(np.array([0.0, 0.0, 1.0]), theta)


def _yaw_inits(n_yaw: int, around: float | None, window_rad: float = np.deg2rad(20.0)) -> np.ndarray:
    """Yaw hypotheses: the full circle, or ``n_yaw`` around a previous estimate."""
    if around is None:
        return np.linspace(0.0, 2 * np.pi, n_yaw, endpoint=False)
    return around + np.linspace(-window_rad, window_rad, 5)


def register_yaw(source_m: np.ndarray, target_m: np.ndarray, n_yaw: int = 12, max_corr_m: float = 0.02, iters: int = 30,
                 around_yaw: float | None = None, prefer_yaw: float = 0.0) -> tuple[np.ndarray, float]:
    """(4, 4) translation + yaw taking ``source`` (N, 3) onto ``target`` (M, 3), and its fitness (share of
    source points within ``max_corr_m`` of the target after alignment). ``around_yaw``: search only
    near this yaw (a previous estimate), not the full circle."""
    src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(source_m))
    tgt = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(target_m))
    cs, ct = source_m.mean(axis=0), target_m.mean(axis=0)
    tree = cKDTree(target_m)
    cands: list[tuple[float, np.ndarray]] = []
    crit = o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=iters)
    for th in _yaw_inits(n_yaw, around_yaw):
        T0 = np.eye(4)
        T0[:3, :3] = _yaw(th)
        T0[:3, 3] = ct - _yaw(th) @ cs
        res = o3d.pipelines.registration.registration_icp(src, tgt, max_corr_m, T0, o3d.pipelines.registration.TransformationEstimationPointToPoint(), crit)
        R = np.asarray(res.transformation)[:3, :3]
        Ry = _yaw(np.arctan2(R[1, 0], R[0, 0]))
        moved = source_m @ Ry.T
        t = np.asarray(res.transformation)[:3, 3]
        for _ in range(3):  # re-fit the translation for the yaw-only rotation
            d, idx = tree.query(moved + t, k=1)
            near = d < 2 * max_corr_m
            if near.sum() < 3:
                break
            t = np.mean(target_m[idx[near]] - moved[near], axis=0)
        d, _ = tree.query(moved + t, k=1)
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = Ry, t
        cands.append((float(np.mean(d < max_corr_m)) - float(np.mean(np.minimum(d, max_corr_m))) / max_corr_m, T))  # fitness minus normalised distance
    best, _ = _pick(cands, prefer_yaw if around_yaw is None else around_yaw)
    d, _ = tree.query(source_m @ best[:3, :3].T + best[:3, 3], k=1)
    return best, float(np.mean(d < max_corr_m))


class GroundTruthLocaliser:
    """No vision: perfect perception of the sim's ground truth. The object, in its true test-time state,
    is rendered (depth + segmentation, robot hidden) by a virtual camera placed where the demo's camera
    stood, and the plan's cloud is registered to that view: the same viewpoint, so the two partial
    clouds show the same sides of the object and translation + yaw come out exact up to its symmetry."""

    def __init__(self, env, demo_K: np.ndarray, demo_T_world_camera: np.ndarray, demo_size_px: tuple[int, int], camera: str = "thirdview") -> None:
        self.env = env
        self.K = np.asarray(demo_K, dtype=np.float64)
        self.T_world_camera = np.asarray(demo_T_world_camera, dtype=np.float64)
        self.size = (int(demo_size_px[0]), int(demo_size_px[1]))
        self.camera = camera
        self.last_fitness: dict[str, float] = {}

    def rendered_cloud(self, name: str) -> np.ndarray:
        """The object's cloud as the demo camera would see it now (the robot not drawn)."""
        e = self.env
        m = e.model
        cam = m.camera(self.camera).id
        saved = (m.cam_pos[cam].copy(), m.cam_quat[cam].copy(), float(m.cam_fovy[cam]))
        R_mj = self.T_world_camera[:3, :3] @ np.diag([1.0, -1.0, -1.0])  # OpenCV → MuJoCo camera axes
        q = np.zeros(4)
        mujoco.mju_mat2Quat(q, R_mj.ravel())
        parent = m.cam_bodyid[cam]
        if parent != 0:
            raise ValueError(f"camera {self.camera!r} must hang off the world body")
        m.cam_pos[cam], m.cam_quat[cam] = self.T_world_camera[:3, 3], q
        m.cam_fovy[cam] = float(np.degrees(2 * np.arctan(self.size[1] / 2 / self.K[1, 1])))
        robot = np.isin(m.geom_bodyid, e.index.robot_body_ids)
        alpha = m.geom_rgba[robot, 3].copy()
        try:
            m.geom_rgba[robot, 3] = 0.0  # the robot stands where the person stood: perfect perception sees through it
            mujoco.mj_camlight(m, e.data)  # the renderer reads the camera's world pose from data
            out = e.render_camera(self.camera, self.size[0], self.size[1], depth=True, segmentation=True, rgb=False)
        finally:
            m.cam_pos[cam], m.cam_quat[cam], m.cam_fovy[cam] = saved
            m.geom_rgba[robot, 3] = alpha
            mujoco.mj_camlight(m, e.data)
        inst = e.instance_names.index(name)
        mask = out["segmentation"] == inst
        pts = backproject(out["depth"], mask, self.K, self.T_world_camera)  # MuJoCo pixels are square: fx = fy, as in the demo
        return clean_cloud(pts, voxel_m=0.004)

    def delta(self, name: str, demo_cloud_m: np.ndarray) -> np.ndarray:
        if len(demo_cloud_m) < MIN_POINTS:
            raise NotVisible(f"the plan's cloud of {name!r} has {len(demo_cloud_m)} points")
        now = self.rendered_cloud(name)
        if len(now) < MIN_POINTS:
            raise NotVisible(f"{name!r} is hidden from the demo's viewpoint ({len(now)} points)")
        T, fit = register_yaw(demo_cloud_m, now)
        self.last_fitness[name] = fit
        return T


class VisionLocaliser:
    """The head camera's view of the object registered to the plan's cloud of it."""

    def __init__(self, env) -> None:
        self.env = env
        self.last_fitness: dict[str, float] = {}
        self._last: dict[str, np.ndarray] = {}

    def observed_cloud(self, name: str) -> np.ndarray:
        e = self.env
        out = e.render_camera(depth=True, segmentation=True)
        cam = e.camera_params()
        inst = e.instance_names.index(name)
        pts = backproject(out["depth"], out["segmentation"] == inst, cam.K, cam.T_world_camera)
        return clean_cloud(pts, voxel_m=0.004)

    def delta(self, name: str, demo_cloud_m: np.ndarray) -> np.ndarray:
        test = self.observed_cloud(name)
        if len(test) < MIN_POINTS:
            raise NotVisible(f"{name!r} is not visible to the head camera ({len(test)} points)")
        if len(demo_cloud_m) < MIN_POINTS:
            raise NotVisible(f"the plan's cloud of {name!r} has {len(demo_cloud_m)} points")
        prev = self._last.get(name)
        T, fit = register_yaw(demo_cloud_m, test, around_yaw=None if prev is None else float(np.arctan2(prev[1, 0], prev[0, 0])))
        self.last_fitness[name] = fit
        self._last[name] = T
        return T
