"""``OkamiEnv``: the Gymnasium environment shared by all Okami tasks.

Physics: MuJoCo at 2 ms, 25 substeps per 20 Hz control step. The arms are MuJoCo position servos
whose gains are refreshed every control step from the joint-space inertia (critically damped, see
:mod:`okami_envs.scene`), with gravity compensation; the hands are the Inspire position actuators,
stiffened so that a hand closes within 0.3 s. robosuite composes the robot and arena; stepping runs
straight in MuJoCo, so ``env.step`` costs little more than the physics itself.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from okami_envs import layout, objects, scene
from okami_envs import robot as gr1
from okami_envs.camera import CameraParams, MultiRenderer, camera_params, look_at_quat
from okami_envs.collision_hulls import COLLISION_HULL_VERTICES, check_hull_vertices, limit_hulls
from okami_envs.tasks.base import Task
from okami_envs.visual_meshes import VISUAL_MESHES
from okami_envs.visual_meshes import lighten as lighten_visual_meshes

OBS_TYPES: tuple[str, ...] = ("state", "pixels", "pixels_agent_pos", "rgbd")
HEAD_CAMERA: str = "robot0_robotview"
"""The head camera (robosuite's ``robot0_robotview`` re-aimed: pitch 70° down, vertical fov 75°)."""
HEAD_CAMERA_KEY: str = "robotview"
VIDEO_CAMERA: str = "thirdview"
"""A third-person camera for videos, in front of and to the right of the table."""
HEAD_PITCH_DEG: float = 70.0
HEAD_FOVY_DEG: float = 75.0

TABLE_APPEARANCES: dict[str, tuple[float, float, float, float] | None] = {
    "default": None,
    "white": (0.92, 0.92, 0.9, 1.0),
    "dark_wood": (0.35, 0.22, 0.12, 1.0),
    "gray": (0.5, 0.5, 0.52, 1.0),
    "green": (0.25, 0.45, 0.3, 1.0),
}

MAX_DISTRACTORS: int = 8
MAX_IMAGE_PX: int = 4096
"""Largest image side (pixels) of any camera; the offscreen buffer is sized to the largest requested."""
PHYSICS_FAULTS: tuple[mujoco.mjtWarning, ...] = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQPOS,
)
"""MuJoCo warnings raised when the state became NaN/Inf/huge: MuJoCo then resets its own state (objects
at the world origin), so the episode ends there."""
SETTLE_STEPS: int = 2
"""Control steps of physics run at reset with the robot holding its ready posture, so objects rest."""

BACKGROUND_ID, TABLE_ID, ROBOT_ID = 0, 1, 2


class OkamiEnv(gym.Env):
    """GR1 + Inspire hands at a table, doing one :class:`~okami_envs.tasks.base.Task`.

    Args:
        task: the task class.
        obs_type: one of ``OBS_TYPES``: ``state`` (agent_pos + object poses + task state),
            ``pixels`` (``{"robotview": HxWx3}``), ``pixels_agent_pos`` (LeRobot's
            ``{"pixels": {"robotview": ...}, "agent_pos": (26,)}``), ``rgbd`` (pixels_agent_pos plus
            ``depth`` in metres, ``segmentation`` instance ids and ``camera`` intrinsics/extrinsics).
        render_mode: None or ``"rgb_array"`` (the third-person video camera).
        width, height: head-camera resolution in pixels (default 224×224).
        render_width, render_height: video-camera resolution.
        distractors: number of clutter objects placed without overlap (0–8).
        distractor_seed: seed of the distractors' shapes and sizes (fixed for the env's life; their
            positions and colours are resampled every reset).
        instance: object variation, one of the task's ``instances``.
        table: table appearance, one of ``TABLE_APPEARANCES``.
        visual_meshes: ``"light"`` (default) draws the robot with simplified display meshes (10% of
            their triangles: a 224² head-camera frame renders ~4× faster on a CPU) or ``"full"`` with
            the meshes as shipped; physics is the same either way (:mod:`okami_envs.visual_meshes`).
        collision_hull_vertices: None (default) collides the hands' meshes through their convex hulls as
            shipped (700–1200 vertices each); an int ≥ 4 keeps every colliding mesh's hull to at most that
            many vertices, a faster and slightly thinner contact (:mod:`okami_envs.collision_hulls`).
        multi_ccd: True (default) turns on MuJoCo's multi-CCD, several contact points for each touching pair
            of convex geoms (a flat cylinder's base on the table, a finger link on a bottle); False, one
            point a pair: cheaper contacts, measured in ``benchmarks/salt_physics_probe.py``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}
    control_freq_hz: int = 20

    def __init__(
        self,
        task: str | type[Task],
        *,
        obs_type: str = "pixels_agent_pos",
        render_mode: str | None = None,
        width: int = 224,
        height: int = 224,
        render_width: int = 480,
        render_height: int = 360,
        distractors: int = 0,
        distractor_seed: int = 0,
        instance: str = "default",
        table: str = "default",
        visual_meshes: str = "light",
        collision_hull_vertices: int | None = COLLISION_HULL_VERTICES,
        multi_ccd: bool = True,
    ) -> None:
        from okami_envs.tasks import TASKS

        if isinstance(task, str):
            if task not in TASKS:
                raise ValueError(f"unknown task {task!r}; valid: {sorted(TASKS)}")
            task = TASKS[task]
        if obs_type not in OBS_TYPES:
            raise ValueError(f"obs_type {obs_type!r} not in {OBS_TYPES}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r} not in [None, 'rgb_array']")
        if table not in TABLE_APPEARANCES:
            raise ValueError(f"unknown table {table!r}; valid: {sorted(TABLE_APPEARANCES)}")
        if visual_meshes not in VISUAL_MESHES:
            raise ValueError(f"visual_meshes {visual_meshes!r} not in {list(VISUAL_MESHES)}")
        for name, px in (
            ("width", width),
            ("height", height),
            ("render_width", render_width),
            ("render_height", render_height),
        ):
            _check_int(name, px, 1, MAX_IMAGE_PX)
        _check_int("distractors", distractors, 0, MAX_DISTRACTORS)
        _check_int("distractor_seed", distractor_seed, 0, None)
        check_hull_vertices(collision_hull_vertices)
        if not isinstance(multi_ccd, (bool, np.bool_)):
            raise ValueError(f"multi_ccd must be True or False, got {multi_ccd!r}")
        self.task: Task = task(instance=instance)
        self.obs_type: str = obs_type
        self.render_mode: str | None = render_mode
        self.width, self.height = int(width), int(height)
        self.render_width, self.render_height = int(render_width), int(render_height)
        self.n_distractors = int(distractors)
        self.action_names: tuple[str, ...] = gr1.ACTION_NAMES

        # --- build and compile the scene once ---
        spec = scene.robot_scene_spec(TABLE_APPEARANCES[table])
        if visual_meshes == "light":
            lighten_visual_meshes(spec)
        self.visual_meshes: str = visual_meshes
        self.collision_hull_vertices: int | None = collision_hull_vertices
        self.multi_ccd: bool = bool(multi_ccd)
        if not multi_ccd:
            spec.option.enableflags &= ~int(mujoco.mjtEnableBit.mjENBL_MULTICCD)
        eye = np.array([0.15, -0.95, 1.55])
        spec.worldbody.add_camera(
            name=VIDEO_CAMERA, pos=eye, quat=look_at_quat(eye, np.array([-0.3, 0.0, 1.1])), fovy=50
        )
        self._exclude_forearm_palm_contacts(spec)
        self.task.build(spec)
        self._distractor_specs = layout.add_distractors(
            spec, self.n_distractors, np.random.default_rng(distractor_seed)
        )
        limit_hulls(spec, collision_hull_vertices)  # after the task's and distractors' geoms are in
        spec.visual.quality.offsamples = 0  # no MSAA: llvmpipe renders 1.7× faster (92 → 54 ms at 224², measured)
        spec.visual.global_.offwidth = max(640, self.width, self.render_width)
        spec.visual.global_.offheight = max(480, self.height, self.render_height)
        self.model: mujoco.MjModel = spec.compile()
        self._spec = spec
        self.data = mujoco.MjData(self.model)
        self.index = scene.RobotIndex.from_model(self.model)
        scene.scale_hand_gains(self.model, self.index)
        scene.hide_robot_collision_geoms(self.model, self.index)
        objects.catch_grains(self.model, self.index.robot_body_ids)
        self.task.bind(self.model)
        self._substeps = int(round(1.0 / (self.control_freq_hz * self.model.opt.timestep)))
        self._aim_head_camera()
        self._hand_dof_idx = gr1.HAND_ACTUATOR_DOF
        self._arm_madr = self.model.dof_Madr[self.index.arm_dof]
        self._hand_joint_qpos = self.model.jnt_qposadr[
            self.model.actuator_trnid[self.index.hand_actuators, 0]
        ]  # (2, 12)

        # segmentation ids: 0 background, 1 table, 2 robot, then task objects, then distractors
        self.instance_names: tuple[str, ...] = (
            ("background", "table", "robot") + self.task.object_names + tuple(d.name for d in self._distractor_specs)
        )
        self._object_body_ids = {n: self.model.body(n).id for n in self.instance_names[3:]}
        self._lookalike_rgb = layout.object_colours(self.model, self.task.object_names)
        self._renderer = MultiRenderer(self.model, self._geom_instance_table())

        lo, hi = self.index.arm_limits_rad[:, 0], self.index.arm_limits_rad[:, 1]
        self.action_space = spaces.Box(
            low=np.concatenate([lo, np.zeros(12)]).astype(np.float32),
            high=np.concatenate([hi, np.ones(12)]).astype(np.float32),
            dtype=np.float32,
        )
        self.observation_space = self._make_observation_space()
        self._clip_count = 0
        self._rate_limited_count = 0
        self._arm_cmd_rad = gr1.READY_ARM_QPOS_RAD.copy()
        self._hand_cmd = np.zeros(12)
        self._needs_reset = True
        self._state_version = 0
        self._head_frame: tuple[int, dict[str, np.ndarray]] | None = None
        self.render_passes = 0
        """Head-camera render calls that reached the renderer (the rest were served from the frame cache)."""

    # ------------------------------------------------------------------------------------------------
    # construction helpers
    @staticmethod
    def _exclude_forearm_palm_contacts(spec: mujoco.MjSpec) -> None:
        for side, s in (("right", "r"), ("left", "l")):
            for arm_body in (
                f"robot0_{s}_lower_arm_pitch",
                f"robot0_{s}_hand_yaw",
                f"robot0_{s}_hand_roll",
                f"robot0_{s}_hand_pitch",
            ):
                for hand_body in (f"gripper0_{side}_{side}_hand", f"gripper0_{side}_{s}_palm"):
                    spec.add_exclude(bodyname1=arm_body, bodyname2=hand_body)

    def _aim_head_camera(self) -> None:
        m, d = self.model, self.data
        mujoco.mj_forward(m, d)
        cam = m.camera(HEAD_CAMERA).id
        eye = d.cam_xpos[cam].copy()
        pitch = np.deg2rad(HEAD_PITCH_DEG)
        q_world = look_at_quat(eye, eye + np.array([np.cos(pitch), 0.0, -np.sin(pitch)]))
        q_parent = d.xquat[m.cam_bodyid[cam]]
        q_parent_inv = np.zeros(4)
        mujoco.mju_negQuat(q_parent_inv, q_parent)
        q_local = np.zeros(4)
        mujoco.mju_mulQuat(q_local, q_parent_inv, q_world)
        m.cam_quat[cam] = q_local
        m.cam_fovy[cam] = HEAD_FOVY_DEG

    def _geom_instance_table(self) -> np.ndarray:
        m = self.model
        body_to_inst = np.zeros(m.nbody, dtype=np.int32)
        body_to_inst[m.body("table").id] = TABLE_ID
        body_to_inst[self.index.robot_body_ids] = ROBOT_ID
        for inst, name in enumerate(self.instance_names[3:], start=3):
            body_to_inst[scene.bodies_of(m, name)] = inst
        return body_to_inst[m.geom_bodyid]

    def _make_observation_space(self) -> spaces.Space:
        img = spaces.Box(0, 255, (self.height, self.width, 3), np.uint8)
        agent_pos = spaces.Box(-np.inf, np.inf, (gr1.ACTION_DIM,), np.float32)
        if self.obs_type == "state":
            n = gr1.ACTION_DIM + 7 * (len(self.instance_names) - 3) + len(self.task.extra_state(self.model, self.data))
            return spaces.Box(-np.inf, np.inf, (n,), np.float32)
        if self.obs_type == "pixels":
            return spaces.Dict({HEAD_CAMERA_KEY: img})
        base = {"pixels": spaces.Dict({HEAD_CAMERA_KEY: img}), "agent_pos": agent_pos}
        if self.obs_type == "rgbd":
            base["depth"] = spaces.Dict({HEAD_CAMERA_KEY: spaces.Box(0, np.inf, (self.height, self.width), np.float32)})
            base["segmentation"] = spaces.Dict(
                {HEAD_CAMERA_KEY: spaces.Box(0, len(self.instance_names) - 1, (self.height, self.width), np.int32)}
            )
            base["camera"] = spaces.Dict(
                {
                    HEAD_CAMERA_KEY: spaces.Dict(
                        {
                            "K": spaces.Box(0, np.inf, (3, 3), np.float32),
                            "T_world_camera": spaces.Box(-np.inf, np.inf, (4, 4), np.float32),
                        }
                    )
                }
            )
        return spaces.Dict(base)

    # ------------------------------------------------------------------------------------------------
    # gym API
    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[Any, dict]:
        super().reset(seed=seed)
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        d.qpos[self.index.arm_qpos] = gr1.READY_ARM_QPOS_RAD
        self._arm_cmd_rad = gr1.READY_ARM_QPOS_RAD.copy()
        self._hand_cmd = np.zeros(12)
        self._apply_action(gr1.READY_ACTION)
        self._place_objects(self.np_random)
        self.task.reset(m, d, self.np_random)
        mujoco.mj_forward(m, d)
        for _ in range(SETTLE_STEPS):
            self._physics_step()
        self._clip_count = 0
        self._rate_limited_count = 0
        self._state_version += 1
        if self._physics_fault():
            raise RuntimeError(f"{self.task.env_id}: the physics went unstable while the layout of seed {seed} settled")
        self._needs_reset = False
        return self._observation(), self._info()

    def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict]:
        """One 20 Hz control step. A physics fault (MuJoCo found the state NaN/Inf/huge and reset it)
        ends the episode: ``truncated``, ``info["physics_unstable"]``, never a success; stepping on
        after it, or before the first ``reset``, raises ``gymnasium.error.ResetNeeded``."""
        if self._needs_reset:
            raise gym.error.ResetNeeded(
                f"{self.task.env_id}: call reset() before step() (at the start, and after a physics fault)"
            )
        action = self._validate_action(action)
        self._apply_action(action)
        self._physics_step()
        if self._physics_fault():
            self._needs_reset = True
            info = {**self._info(), "is_success": False, "physics_unstable": True}
            return self._observation(), 0.0, False, True, info
        info = self._info()
        success = bool(info["is_success"])
        return self._observation(), float(success), success, False, info

    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array":
            return None
        return self._renderer.render(self.data, VIDEO_CAMERA, self.render_width, self.render_height)["rgb"]

    def close(self) -> None:
        self._renderer.close()

    # ------------------------------------------------------------------------------------------------
    # action
    def _validate_action(self, action: np.ndarray) -> np.ndarray:
        a = np.asarray(action, dtype=np.float64)
        if a.shape != (gr1.ACTION_DIM,):
            raise ValueError(
                f"action must have shape ({gr1.ACTION_DIM},) = [right arm 7, left arm 7, right hand 6, left hand 6]; "
                f"got shape {a.shape}"
            )
        bad = np.flatnonzero(~np.isfinite(a))
        if bad.size:
            i = int(bad[0])
            raise ValueError(
                f"action[{i}] ({gr1.ACTION_NAMES[i]}) is {a[i]}; all {gr1.ACTION_DIM} entries must be finite"
            )
        return a

    def _apply_action(self, a: np.ndarray) -> None:
        """Clip arm targets to the joint limits, then move each commanded joint target at most
        ``ARM_MAX_SPEED_RAD_S`` and each hand closure at most ``HAND_MAX_CLOSURE_PER_S`` per second of
        control from where it was last commanded (both counted in ``info``)."""
        lo, hi = self.index.arm_limits_rad[:, 0], self.index.arm_limits_rad[:, 1]
        q_target = a[gr1.ARM_SLICE]
        self._clip_count += int(np.count_nonzero((q_target < lo) | (q_target > hi)))
        step_rad = np.clip(q_target, lo, hi) - self._arm_cmd_rad
        max_rad = gr1.ARM_MAX_SPEED_RAD_S / self.control_freq_hz
        self._rate_limited_count += int(np.count_nonzero(np.abs(step_rad) > max_rad + 1e-9))
        self._arm_cmd_rad = self._arm_cmd_rad + np.clip(step_rad, -max_rad, max_rad)
        self.data.ctrl[self.index.arm_actuators] = self._arm_cmd_rad
        hand = np.clip(np.concatenate([a[gr1.RIGHT_HAND_SLICE], a[gr1.LEFT_HAND_SLICE]]), 0.0, 1.0)
        max_closure = gr1.HAND_MAX_CLOSURE_PER_S / self.control_freq_hz
        self._hand_cmd = self._hand_cmd + np.clip(hand - self._hand_cmd, -max_closure, max_closure)
        for k in range(2):
            closure = self._hand_cmd[6 * k : 6 * k + 6][self._hand_dof_idx]
            self.data.ctrl[self.index.hand_actuators[k]] = self.index.hand_ctrl_lo[k] + closure * (
                self.index.hand_ctrl_hi[k] - self.index.hand_ctrl_lo[k]
            )

    def _physics_step(self) -> None:
        scene.set_arm_servo_gains(self.model, self.data, self.index)
        mujoco.mj_step(self.model, self.data, nstep=self._substeps)
        self._state_version += 1

    def _physics_fault(self) -> bool:
        """Whether MuJoCo flagged the state as NaN/Inf/huge since the last ``mj_resetData``."""
        return any(self.data.warning[w].number > 0 for w in PHYSICS_FAULTS)

    # ------------------------------------------------------------------------------------------------
    # layout
    def _place_objects(self, rng: np.random.Generator) -> None:
        for name, pos, yaw in layout.sample_layout(self.task, self._distractor_specs, rng, scene.TABLE_TOP_Z_M):
            self.set_object_pose(name, pos, yaw)
        layout.recolour_distractors(self.model, self._distractor_specs, rng, self._lookalike_rgb)

    def set_object_pose(self, name: str, pos_world_m: np.ndarray, yaw_rad: float) -> None:
        """Put object ``name``'s body frame at ``pos_world_m`` with yaw ``yaw_rad`` (free or fixed body)."""
        layout.set_body_pose(self.model, self.data, name, pos_world_m, yaw_rad)
        self._state_version += 1

    # ------------------------------------------------------------------------------------------------
    # simulator state (robomimic-style ``states``)
    def model_xml(self) -> str:
        """The MJCF of the compiled scene (robot, table, task objects, distractors) before the env's
        load-time edits (gains, camera aim), as robomimic stores ``model_file``."""
        return self._spec.to_xml()

    def get_state(self) -> np.ndarray:
        """The flattened simulator state from which :meth:`set_state` restores this exact moment of the
        episode: MuJoCo's ``mjSTATE_INTEGRATION`` (time, qpos, qvel, act, warm start, ctrl, …) followed by
        the 14 arm joints' inertia diagonal the next step's servo gains are computed from (MuJoCo leaves
        it from the last substep, which a fresh ``mj_forward`` would not reproduce)."""
        spec = mujoco.mjtState.mjSTATE_INTEGRATION
        out = np.empty(mujoco.mj_stateSize(self.model, spec))
        mujoco.mj_getState(self.model, self.data, out, spec)
        return np.concatenate([out, self.data.qM[self._arm_madr]])

    def set_state(self, state: np.ndarray) -> None:
        """Restore a state from :meth:`get_state`, including the env's own command state (the speed
        limits move on from the commands in ``ctrl``), so that stepping on from it continues the recorded
        episode. The layout's fixed bodies (a cabinet) and distractor colours are not in a MuJoCo state:
        ``reset(seed=…)`` the episode's layout seed first (same task, distractors and instance)."""
        spec = mujoco.mjtState.mjSTATE_INTEGRATION
        state = np.asarray(state, dtype=np.float64)
        n = mujoco.mj_stateSize(self.model, spec)
        if state.shape != (n + len(self._arm_madr),):
            raise ValueError(
                f"state must have shape ({n + len(self._arm_madr)},) for {self.task.env_id} with this model "
                f"(get_state's); got {state.shape}"
            )
        mujoco.mj_setState(self.model, self.data, state[:n], spec)
        mujoco.mj_forward(self.model, self.data)
        self.data.qM[self._arm_madr] = state[n:]
        self._arm_cmd_rad = self.data.ctrl[self.index.arm_actuators].copy()
        self._hand_cmd = self._closures(self.data.ctrl[self.index.hand_actuators])
        self._needs_reset = False
        self._state_version += 1

    # ------------------------------------------------------------------------------------------------
    # ground truth, observation, info
    def object_pose(self, name: str) -> np.ndarray:
        """(4, 4) ``T_world_object`` of a task object or distractor."""
        b = self._object_body_ids[name]
        T = np.eye(4)
        T[:3, :3] = self.data.xmat[b].reshape(3, 3)
        T[:3, 3] = self.data.xpos[b]
        return T

    def object_poses(self) -> dict[str, np.ndarray]:
        """Ground-truth ``T_world_object`` (4, 4) of every task object and distractor."""
        return {n: self.object_pose(n) for n in self._object_body_ids}

    def camera_params(
        self, camera: str = HEAD_CAMERA, width: int | None = None, height: int | None = None
    ) -> CameraParams:
        """Intrinsics and ``T_world_camera`` of ``camera`` (default: the head camera at obs resolution)."""
        return camera_params(self.model, self.data, camera, width or self.width, height or self.height)

    def render_camera(
        self,
        camera: str = HEAD_CAMERA,
        width: int | None = None,
        height: int | None = None,
        depth: bool = False,
        segmentation: bool = False,
        rgb: bool = True,
    ) -> dict[str, np.ndarray]:
        """Render any camera of the scene; see :meth:`okami_envs.camera.MultiRenderer.render`.

        The head camera at observation size is rendered at most once per modality per simulator state:
        what was already rendered since the last physics step (the observation's RGB, the expert's depth
        and segmentation) is served again, and only the missing passes run."""
        width, height = width or self.width, height or self.height
        if camera != HEAD_CAMERA or (width, height) != (self.width, self.height):
            return self._renderer.render(self.data, camera, width, height, depth, segmentation, rgb)
        want = {k for k, on in (("rgb", rgb), ("depth", depth), ("segmentation", segmentation)) if on}
        cached = self._head_frame[1] if self._head_frame and self._head_frame[0] == self._state_version else {}
        missing = want - cached.keys()
        if missing:
            self.render_passes += 1
            new = self._renderer.render(
                self.data, camera, width, height, "depth" in missing, "segmentation" in missing, "rgb" in missing
            )
            cached = {**cached, **new}
            self._head_frame = (self._state_version, cached)
        return {k: cached[k].copy() for k in want}  # copies: a caller's edits never reach the cache

    def render_robot_depth(
        self, camera: str = HEAD_CAMERA, width: int | None = None, height: int | None = None
    ) -> np.ndarray:
        """(H, W) float32 z-depth (m) of the robot alone at its current joint state, everything else left
        out (far plane there): the robot's own model seen by its camera, which a real robot can compute
        from its URDF and joint encoders, to mask its own pixels out of what the camera sees."""
        width, height = width or self.width, height or self.height
        m = self.model
        others = ~np.isin(m.geom_bodyid, self.index.robot_body_ids)
        alpha = m.geom_rgba[others, 3].copy()
        try:
            m.geom_rgba[others, 3] = 0.0  # the renderer skips fully transparent geoms
            self.render_passes += 1
            return self._renderer.render(self.data, camera, width, height, True, False, False)["depth"]
        finally:
            m.geom_rgba[others, 3] = alpha

    def agent_pos(self) -> np.ndarray:
        """(26,) measured robot state in action layout: arm joint angles [rad], hand closures [0, 1]."""
        closure = self._closures(self.data.qpos[self._hand_joint_qpos])
        return np.concatenate([self.data.qpos[self.index.arm_qpos], closure]).astype(np.float32)

    def _closures(self, hand_values: np.ndarray) -> np.ndarray:
        """(12,) closures [right 6, left 6] in [0, 1] of (2, 12) hand actuator values (joint positions or
        their position commands, rad): each action dof's actuators averaged over their ranges."""
        frac = (hand_values - self.index.hand_ctrl_lo) / (self.index.hand_ctrl_hi - self.index.hand_ctrl_lo)
        idx = self._hand_dof_idx
        return np.stack([np.bincount(idx, weights=f) / np.bincount(idx) for f in frac]).ravel()

    def _observation(self) -> Any:
        if self.obs_type == "state":
            poses = []
            for b in self._object_body_ids.values():
                poses += [self.data.xpos[b], self.data.xquat[b]]
            return np.concatenate([self.agent_pos(), *poses, self.task.extra_state(self.model, self.data)]).astype(
                np.float32
            )
        rgbd = self.obs_type == "rgbd"
        frame = self.render_camera(depth=rgbd, segmentation=rgbd)
        if self.obs_type == "pixels":
            return {HEAD_CAMERA_KEY: frame["rgb"]}
        obs = {"pixels": {HEAD_CAMERA_KEY: frame["rgb"]}, "agent_pos": self.agent_pos()}
        if rgbd:
            cam = self.camera_params()
            obs["depth"] = {HEAD_CAMERA_KEY: frame["depth"]}
            obs["segmentation"] = {HEAD_CAMERA_KEY: frame["segmentation"]}
            obs["camera"] = {
                HEAD_CAMERA_KEY: {
                    "K": cam.K.astype(np.float32),
                    "T_world_camera": cam.T_world_camera.astype(np.float32),
                }
            }
        return obs

    def _info(self) -> dict[str, Any]:
        info: dict[str, Any] = {
            "is_success": bool(self.task.success(self.model, self.data)),
            "n_clipped_arm_targets": self._clip_count,
            "n_rate_limited_arm_targets": self._rate_limited_count,
            "physics_unstable": False,
        }
        info.update(self.task.metrics(self.model, self.data))
        return info


def _check_int(name: str, value: Any, lo: int, hi: int | None) -> None:
    """Raise ``ValueError`` naming ``name`` unless ``value`` is an integer in [lo, hi] (hi None: no bound)."""
    ok = (
        isinstance(value, (int, np.integer))
        and not isinstance(value, bool)
        and value >= lo
        and (hi is None or value <= hi)
    )
    if not ok:
        bound = f"[{lo}, {hi}]" if hi is not None else f">= {lo}"
        raise ValueError(f"{name}={value!r} must be an integer {bound}")
