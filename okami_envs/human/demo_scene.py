"""The scene a human demonstration is recorded in: the task's own table and objects, no robot, a person
standing where the robot stands, and a static RGB-D camera on a tripod across the table.

The person lives in a separate kinematic MuJoCo model (never stepped, so the body costs no physics)
and is drawn into the task scene's pictures (see ``MultiRenderer.render(extra=…)``).
"""

from __future__ import annotations

import mujoco
import numpy as np

from okami_envs import layout, objects, scene
from okami_envs.camera import CameraParams, MultiRenderer, camera_params, look_at_quat
from okami_envs.human import body_model
from okami_envs.tasks.base import Task

DEMO_CAMERA: str = "demo_camera"
DEMO_FPS: int = 30
DEMO_WIDTH, DEMO_HEIGHT = 320, 240
CAMERA_EYE_M = np.array([0.2, -1.3, 1.55])
CAMERA_TARGET_M = np.array([-0.45, 0.0, 1.05])
CAMERA_FOVY_DEG: float = 68.0
STAND_POS_M = np.array([-0.62, 0.0, 0.0])
"""Where the person's feet are: 22 cm behind the table's front edge, facing +x, like the robot."""
BACKGROUND_ID, TABLE_ID, PERSON_ID = 0, 1, 2
SCENE_REVISION: int = 4
"""Bumped whenever recordings change (camera, person, scripts, layouts), so cached bundled demos are
re-recorded. Revision 2: the tripod moved to the person's front-right (a drawer's side is now in view).
Revision 3: the salt bowl's region narrowed to the robot's pour reach, and the person pours by turning the
forearm towards the bowl (the lid tipped away from it before, which carried the hand past the bowl).
Revision 4: the snack bag's foil grips harder (friction 2.5), which changes how it slides and settles in
the snacks demo."""


class DemoScene:
    """A task scene for recording human demonstrations.

    Args:
        task: the task class; ``instance`` selects its object variation.
        shape: the person's body size.
    """

    def __init__(
        self,
        task: type[Task],
        shape: body_model.BodyShape,
        instance: str = "default",
        width: int = DEMO_WIDTH,
        height: int = DEMO_HEIGHT,
        distractors: int = 0,
        distractor_seed: int = 0,
    ) -> None:
        self.task = task(instance=instance)
        self.width, self.height = width, height
        spec = scene.table_scene_spec()
        spec.worldbody.add_camera(
            name=DEMO_CAMERA, pos=CAMERA_EYE_M, quat=look_at_quat(CAMERA_EYE_M, CAMERA_TARGET_M), fovy=CAMERA_FOVY_DEG
        )
        self.task.build(spec)
        self.distractors = layout.add_distractors(spec, distractors, np.random.default_rng(distractor_seed))
        self.fps = DEMO_FPS
        hand_scale = shape.height_m / body_model.REFERENCE_HEIGHT_M * shape.arm_scale
        for side in ("left", "right"):
            # the hand's contact proxy: a mocap box over palm and proximal fingers, in the hand frame (x fingers, y
            # palm normal, z lateral)
            c = spec.worldbody.add_body(name=f"hand_collider_{side}", mocap=True, pos=[0, 0, -1])
            # Thicker than a palm (its front face is the palm surface, the rest extends behind the hand) and,
            # with priority so its stiff solref is not averaged with the other geom's, a fast push cannot sink through
            # a thin drawer front.
            c.add_geom(
                name=f"hand_collider_{side}_palm",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=np.array([0.06, 0.03, 0.042]) * hand_scale,
                pos=np.array([0.06, -0.017, 0.0]) * hand_scale,
                group=3,
                rgba=[0, 0, 0, 0],
                friction=[1.5, 0.01, 0.001],
                solref=[0.004, 1.0],
                priority=1,
            )
            for obj in self.task.graspable_objects:
                spec.add_equality(
                    type=mujoco.mjtEq.mjEQ_WELD,
                    name1=f"hand_collider_{side}",
                    name2=obj,
                    objtype=mujoco.mjtObj.mjOBJ_BODY,
                    active=False,
                    name=f"grasp_{side}_{obj}",
                )
        for side in ("left", "right"):
            # the curled fingers' contact proxy (a bar across the distal finger joints, index to pinky): it
            # collides only while the hand is hooked over an edge (the recorder switches it on). Added after
            # every other body, so the ids (and contact order) of the rest of the scene do not change.
            f = spec.worldbody.add_body(name=f"finger_collider_{side}", mocap=True, pos=[0, 0, -1.2])
            f.add_geom(
                name=f"finger_collider_{side}_bar",
                type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                size=[0.011 * hand_scale, 0.03 * hand_scale, 0],
                group=3,
                rgba=[0, 0, 0, 0],
                friction=[1.5, 0.01, 0.001],
                contype=0,
                conaffinity=0,
                solref=[0.004, 1.0],
                priority=1,
            )
        spec.visual.quality.offsamples = 0
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        objects.catch_grains(self.model, np.zeros(0, dtype=int))
        self.task.bind(self.model)
        self.collider_body = {s: self.model.body(f"hand_collider_{s}").id for s in ("left", "right")}
        self.finger_body = {s: self.model.body(f"finger_collider_{s}").id for s in ("left", "right")}
        self.weld_id = {
            (s, o): self.model.equality(f"grasp_{s}_{o}").id
            for s in ("left", "right")
            for o in self.task.graspable_objects
        }
        self.shape = shape
        hspec = mujoco.MjSpec()
        body_model.add_human(hspec, shape, pos_m=STAND_POS_M)
        self.human_model = hspec.compile()
        self.human_data = mujoco.MjData(self.human_model)
        mujoco.mj_kinematics(self.human_model, self.human_data)
        self.instance_names: tuple[str, ...] = (
            ("background", "table", "person") + self.task.object_names + tuple(d.name for d in self.distractors)
        )
        body_to_inst = np.zeros(self.model.nbody, dtype=np.int32)
        body_to_inst[self.model.body("table").id] = TABLE_ID
        for inst, name in enumerate(self.instance_names[3:], start=3):
            body_to_inst[scene.bodies_of(self.model, name)] = inst
        self._renderer = MultiRenderer(self.model, body_to_inst[self.model.geom_bodyid])
        self._lookalike_rgb = layout.object_colours(self.model, self.task.object_names)

    def reset(self, seed: int) -> None:
        """Lay the objects (and distractors) out as ``Okami<Task>`` does for the same seed and distractor settings."""
        rng = np.random.default_rng(seed)
        mujoco.mj_resetData(self.model, self.data)
        for name, pos, yaw in layout.sample_layout(self.task, self.distractors, rng, scene.TABLE_TOP_Z_M):
            layout.set_body_pose(self.model, self.data, name, pos, yaw)
        layout.recolour_distractors(self.model, self.distractors, rng, self._lookalike_rgb)
        self.task.reset(self.model, self.data, rng)
        mujoco.mj_forward(self.model, self.data)

    def camera_params(self) -> CameraParams:
        return camera_params(self.model, self.data, DEMO_CAMERA, self.width, self.height)

    def render(self, depth: bool = True, segmentation: bool = True) -> dict[str, np.ndarray]:
        """RGB (and depth in metres, instance ids) of the tripod camera, the person included."""
        return self._renderer.render(
            self.data,
            DEMO_CAMERA,
            self.width,
            self.height,
            depth=depth,
            segmentation=segmentation,
            extra=[(self.human_model, self.human_data, PERSON_ID)],
        )

    def human_joint_poses(self) -> np.ndarray:
        """(52, 4, 4) world poses of the person's SMPL-H joints (from the kinematic model)."""
        from okami_envs.human import skeleton

        out = np.tile(np.eye(4), (skeleton.N_SMPLH_JOINTS, 1, 1))
        for k, j in enumerate(skeleton.SMPLH_JOINTS):
            b = self.human_model.body("human_" + j).id
            out[k, :3, :3] = self.human_data.xmat[b].reshape(3, 3)
            out[k, :3, 3] = self.human_data.xpos[b]
        return out

    def close(self) -> None:
        self._renderer.close()
