"""Test-time object localisation: the rigid motion ``T_Δ`` (translation + yaw, world frame) that takes
an object from where it was in the demo to where it is now. Three modes, named by what they read
(:data:`LOCALISATIONS`):

* ``vision`` — :class:`VisionLocaliser`: what a real robot has. The head camera's RGB-D, the robot's own
  model at its measured joints (to mask its own pixels) and the plan: the object is found by an
  :class:`~okami_expert.scene_segmentation.ObjectSegmenter` (offline default: clusters above the table
  matched by appearance), its cloud registered to the plan's.
* ``oracle-masks`` — :class:`OracleMaskLocaliser`: the head camera's depth cut by the renderer's instance
  segmentation (simulator truth a real robot lacks), registered the same way.
* ``ground-truth`` — :class:`GroundTruthLocaliser`: the object in its true state rendered, with the robot
  hidden, from where the demo camera stood relative to it under each yaw hypothesis (exact up to symmetry).

Registration (centroid alignment, a yaw search, point-to-point ICP in open3d, projected to translation
+ yaw, scored on surfaces both cameras see) is pure geometry (:mod:`okami_expert.registration`). All
raise :class:`NotVisible` when the object cannot be seen (too few points).
"""

from __future__ import annotations

import mujoco
import numpy as np
from scipy.spatial import cKDTree

from okami_expert.appearance import Appearance
from okami_expert.articulation import Hinge, register_hinged
from okami_expert.plan import Plan, PlanError
from okami_expert.point_clouds import backproject, clean_cloud
from okami_expert.registration import (
    centroid_aligned,
    fitness,
    icp_yaw,
    pick_least_turn,
    register,
    vertical_axis,
    yaw_inits,
)
from okami_expert.scene_segmentation import ClusterSegmenter, ObjectSegmenter, RGBDFrame, robot_pixels
from okami_expert.sim_env import SimEnv

MIN_POINTS: int = 15

GT_YAW_HYPOTHESES: int = 12
"""Ground truth: yaw hypotheses, each fitted to the object seen from where the demo camera would stand."""

GT_REFINED: int = 3
"""Ground truth: the best-scoring hypotheses re-rendered from their fitted motion and fitted again."""

GT_MAX_CORR_M: float = 0.02
"""Ground truth: ICP's correspondence distance (m), the registration module's default."""

LOCALISATIONS: tuple[str, ...] = ("vision", "oracle-masks", "ground-truth")
"""The localisation modes, by what they read: the robot's camera and model / plus the renderer's
segmentation / the simulator's object state."""

LOCALISATION_READS: dict[str, str] = {
    "vision": "head-camera RGB-D + robot model",
    "oracle-masks": "head-camera depth + renderer segmentation (oracle)",
    "ground-truth": "simulator object state (ground truth)",
}


class NotVisible(RuntimeError):
    """An object the plan needs is not (enough) in view."""


class GroundTruthLocaliser:
    """No vision: perfect perception of the sim's ground truth. The object, in its true test-time state,
    is rendered (depth + segmentation, robot hidden) by a virtual camera that stands where the demo's
    camera stood *relative to the object* under each yaw hypothesis (the demo camera moved by the
    hypothesis' ``T_Δ``), and the plan's cloud is registered to that view: at the true motion both
    clouds show the same sides of the object, so the fit is exact up to the object's symmetry, where a
    view from the demo camera's own pose shows a turned object's other flank (a lying toy turned 70°
    fitted its end-for-end flip better than its true pose)."""

    def __init__(
        self,
        env: SimEnv,
        demo_K: np.ndarray,
        demo_T_world_camera: np.ndarray,
        demo_size_px: tuple[int, int],
        camera: str = "thirdview",
    ) -> None:
        self.env = env
        self.K = np.asarray(demo_K, dtype=np.float64)
        self.T_world_camera = np.asarray(demo_T_world_camera, dtype=np.float64)
        self.size = (int(demo_size_px[0]), int(demo_size_px[1]))
        self.camera = camera
        self.last_fitness: dict[str, float] = {}
        self.last_cloud: dict[str, np.ndarray] = {}
        """Each object's cloud (world, m) its last ``T_Δ`` was registered to: its view from where the demo
        camera stood relative to it (an object symmetric about a vertical axis: from the demo camera)."""

    def rendered_cloud(self, name: str, T_world_camera: np.ndarray | None = None) -> np.ndarray:
        """The object's cloud (world, m) as the demo camera — or a camera of its intrinsics at
        ``T_world_camera`` (OpenCV axes) — would see it now (the robot not drawn)."""
        e = self.env
        m = e.model
        T_wc = self.T_world_camera if T_world_camera is None else np.asarray(T_world_camera, dtype=np.float64)
        cam = m.camera(self.camera).id
        saved = (m.cam_pos[cam].copy(), m.cam_quat[cam].copy(), float(m.cam_fovy[cam]))
        R_mj = T_wc[:3, :3] @ np.diag([1.0, -1.0, -1.0])  # OpenCV → MuJoCo camera axes
        q = np.zeros(4)
        mujoco.mju_mat2Quat(q, R_mj.ravel())
        parent = m.cam_bodyid[cam]
        if parent != 0:
            raise ValueError(f"camera {self.camera!r} must hang off the world body")
        m.cam_pos[cam], m.cam_quat[cam] = T_wc[:3, 3], q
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
        pts = backproject(out["depth"], mask, self.K, T_wc)  # MuJoCo pixels are square: fx = fy, as in the demo
        return clean_cloud(pts, voxel_m=0.004)

    def _now(self, name: str, n_plan_points: int) -> np.ndarray:
        """The object's cloud now (:meth:`rendered_cloud`); NotVisible when it, or the plan's cloud of
        ``n_plan_points``, is too small to register."""
        if n_plan_points < MIN_POINTS:
            raise NotVisible(f"the plan's cloud of {name!r} has {n_plan_points} points")
        now = self.rendered_cloud(name)
        if len(now) < MIN_POINTS:
            raise NotVisible(f"{name!r} is hidden from the demo's viewpoint ({len(now)} points)")
        return now

    def delta(self, name: str, demo_cloud_m: np.ndarray) -> np.ndarray:
        """``T_Δ`` of ``name``: an object symmetric about a vertical axis by its axis (as
        :func:`~okami_expert.registration.register`); any other by :data:`GT_YAW_HYPOTHESES` yaws, each
        fitted (:func:`~okami_expert.registration.icp_yaw`) to the object as seen from the demo camera
        moved by that hypothesis, the best :data:`GT_REFINED` re-rendered from their fitted motion and
        fitted again, and the best-scoring kept (ties to the least turn)."""
        demo = np.asarray(demo_cloud_m, dtype=np.float64)
        now = self._now(name, len(demo))
        if vertical_axis(demo) is not None and vertical_axis(now) is not None:
            T, fit, _ = register(demo, now)  # by the axis alone, as every mode does
        else:
            T, now = self._view_consistent(name, demo, now)
            fit = fitness(demo, T, cKDTree(now))
        self.last_fitness[name] = fit
        self.last_cloud[name] = now
        return T

    def _view_consistent(self, name: str, demo_m: np.ndarray, seen_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The best translation + yaw taking ``demo_m`` onto the object's view from the demo camera moved by
        it, and that view; ``seen_m`` (the view from the demo camera's own pose) gives the first guesses'
        translation."""

        def fit(T0: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
            view = self.rendered_cloud(name, T0 @ self.T_world_camera)
            if len(view) < MIN_POINTS:
                return -np.inf, T0, view
            T, score = icp_yaw(demo_m, view, T0, GT_MAX_CORR_M, 30)
            return score, T, view

        cs, ct = demo_m.mean(axis=0), seen_m.mean(axis=0)
        first = [fit(centroid_aligned(th, cs, ct)) for th in yaw_inits(GT_YAW_HYPOTHESES, None)]
        first.sort(key=lambda c: c[0], reverse=True)
        refined = [fit(T) for _, T, _ in first[:GT_REFINED]]
        refined = [c for c in refined if np.isfinite(c[0])] or [c for c in first[:1] if np.isfinite(c[0])]
        if not refined:
            raise NotVisible(f"{name!r} is hidden from every hypothesised viewpoint")
        views = {id(T): view for _, T, view in refined}
        T, _ = pick_least_turn([(score, T) for score, T, _ in refined], 0.0)
        return T, views[id(T)]

    def delta_hinged(
        self, name: str, static_m: np.ndarray, moving_m: np.ndarray, hinge: Hinge
    ) -> tuple[np.ndarray, float]:
        """``T_Δ`` of an object with a hinged part, and the part's turn from the demo's (rad, about ``hinge``):
        :func:`~okami_expert.articulation.register_hinged` of the plan's static and moving parts."""
        now = self._now(name, len(static_m) + len(moving_m))
        T, turn, fit = register_hinged(static_m, moving_m, now, hinge)
        self.last_fitness[name] = fit
        return T, turn


class _HeadCameraLocaliser:
    """The head camera's cloud of an object registered to the plan's cloud of it; subclasses say where
    the cloud comes from (``demo_T_world_camera``: the demo camera's pose, to register on the surfaces
    both cameras see)."""

    def __init__(self, env: SimEnv, demo_T_world_camera: np.ndarray | None = None) -> None:
        self.env = env
        self.demo_eye_m = (
            None if demo_T_world_camera is None else np.asarray(demo_T_world_camera, dtype=np.float64)[:3, 3]
        )
        self.last_fitness: dict[str, float] = {}
        self.last_cloud: dict[str, np.ndarray] = {}
        """Each object's cloud (world, m) its last ``T_Δ`` was registered to."""
        self._last: dict[str, np.ndarray] = {}

    def observed_cloud(self, name: str) -> np.ndarray:
        raise NotImplementedError

    def _now(self, name: str, n_plan_points: int) -> np.ndarray:
        """The object's head-camera cloud now (:meth:`observed_cloud`); NotVisible when it, or the plan's
        cloud of ``n_plan_points``, is too small to register."""
        test = self.observed_cloud(name)
        if len(test) < MIN_POINTS:
            raise NotVisible(f"{name!r} is not visible to the head camera ({len(test)} points)")
        if n_plan_points < MIN_POINTS:
            raise NotVisible(f"the plan's cloud of {name!r} has {n_plan_points} points")
        return test

    def _last_yaw(self, name: str) -> float | None:
        """The yaw (rad) of ``name``'s last ``T_Δ``, to search near; None before the first."""
        prev = self._last.get(name)
        return None if prev is None else float(np.arctan2(prev[1, 0], prev[0, 0]))

    def delta(self, name: str, demo_cloud_m: np.ndarray) -> np.ndarray:
        test = self._now(name, len(demo_cloud_m))
        T, fit, _ = register(
            demo_cloud_m,
            test,
            around_yaw=self._last_yaw(name),
            source_eye_m=self.demo_eye_m,
            target_eye_m=self.env.camera_params().T_world_camera[:3, 3],
        )
        self.last_fitness[name] = fit
        self.last_cloud[name] = test
        self._last[name] = T
        return T

    def delta_hinged(
        self, name: str, static_m: np.ndarray, moving_m: np.ndarray, hinge: Hinge
    ) -> tuple[np.ndarray, float]:
        """As :meth:`delta`, for an object with a hinged part: also the part's turn from the demo's (rad,
        about ``hinge``; :func:`~okami_expert.articulation.register_hinged`)."""
        test = self._now(name, len(static_m) + len(moving_m))
        T, turn, fit = register_hinged(static_m, moving_m, test, hinge, around_yaw=self._last_yaw(name))
        self.last_fitness[name] = fit
        self._last[name] = T
        return T, turn


class OracleMaskLocaliser(_HeadCameraLocaliser):
    """``oracle-masks``: the head camera's depth cut by the renderer's instance segmentation — the
    simulator says which pixel is which object; a real robot has no such thing."""

    def observed_cloud(self, name: str) -> np.ndarray:
        e = self.env
        out = e.render_camera(depth=True, segmentation=True, rgb=False)
        cam = e.camera_params()
        inst = e.instance_names.index(name)
        pts = backproject(out["depth"], out["segmentation"] == inst, cam.K, cam.T_world_camera)
        return clean_cloud(pts, voxel_m=0.004)


class VisionLocaliser(_HeadCameraLocaliser):
    """``vision``: the head camera's RGB-D and the robot's own model only. Each frame, the robot's
    pixels are masked out (a robot-only depth render at the measured joint state), ``segmenter`` finds
    the objects (default :class:`~okami_expert.scene_segmentation.ClusterSegmenter` over the plan's
    ``appearances``), and the object's cloud is registered to the plan's."""

    def __init__(
        self,
        env: SimEnv,
        appearances: dict[str, Appearance],
        demo_T_world_camera: np.ndarray | None = None,
        segmenter: ObjectSegmenter | None = None,
    ) -> None:
        super().__init__(env, demo_T_world_camera)
        self.appearances = appearances
        self.segmenter: ObjectSegmenter = segmenter or ClusterSegmenter(appearances)
        self._masks: tuple[int, dict[str, np.ndarray]] | None = None

    def frame(self) -> RGBDFrame:
        """The head camera's RGB-D now, with the robot's own pixels."""
        e = self.env
        out = e.render_camera(depth=True, rgb=True)
        cam = e.camera_params()
        robot = robot_pixels(out["depth"], e.render_robot_depth())
        return RGBDFrame(out["rgb"], out["depth"], cam.K, cam.T_world_camera, robot)

    def masks(self) -> dict[str, np.ndarray]:
        """Every plan object found in the current frame (segmented once per frame: a step start asks
        for several objects in one state; the frame, with its robot-only render, is built only then)."""
        key = hash(self.env.render_camera(depth=True, rgb=False)["depth"].tobytes())  # the env's cached frame
        if self._masks is None or self._masks[0] != key:
            self._masks = (key, self.segmenter.segment(self.frame(), list(self.appearances)))
        return self._masks[1]

    def observed_cloud(self, name: str) -> np.ndarray:
        if name not in self.appearances:
            raise NotVisible(f"the plan has no appearance of {name!r} to find it by")
        mask = self.masks().get(name)
        if mask is None:
            return np.zeros((0, 3))
        cam = self.env.camera_params()
        out = self.env.render_camera(depth=True, rgb=False)
        return clean_cloud(backproject(out["depth"], mask, cam.K, cam.T_world_camera), voxel_m=0.004)


def plan_appearances(plan: Plan) -> dict[str, Appearance]:
    """The plan's task-relevant objects' appearances (``objects.<name>.appearance``), for vision."""
    looks = {n: o["appearance"] for n, o in plan.objects.items() if o.get("relevant") and "appearance" in o}
    missing = [n for n in plan.task_relevant_objects if n not in looks]
    if missing:
        raise PlanError(
            f"plan of {plan.demo.get('path')!r}: objects.{missing[0]}.appearance missing (a plan from before "
            "appearances were recorded): re-plan the demo (okami-plan), or localise with oracle-masks / ground-truth"
        )
    return {n: Appearance.from_json(d) for n, d in looks.items()}


def make_localiser(mode: str, env: SimEnv, plan: Plan, segmenter: ObjectSegmenter | None = None):
    """The localiser of ``mode`` (one of :data:`LOCALISATIONS`) for ``plan`` in ``env``."""
    if mode == "vision":
        return VisionLocaliser(env, plan_appearances(plan), plan.demo["T_world_camera"], segmenter)
    if mode == "oracle-masks":
        return OracleMaskLocaliser(env, plan.demo["T_world_camera"])
    if mode == "ground-truth":
        return GroundTruthLocaliser(env, plan.demo["K"], plan.demo["T_world_camera"], plan.demo["image_size_px"])
    raise ValueError(f"localisation must be one of {LOCALISATIONS}, got {mode!r}")
