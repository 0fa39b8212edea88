"""Scene assembly: robosuite composes the GR1 + Inspire hands + table arena, MuJoCo's ``MjSpec`` takes it
from there so that tasks can add their objects programmatically before one compile.

Frames: world frame as in :mod:`okami_envs.robot`; the table top is at height ``TABLE_TOP_Z_M``.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from okami_envs import robot as gr1

TABLE_FULL_SIZE_M: tuple[float, float, float] = (0.8, 1.2, 0.05)
TABLE_OFFSET_M: np.ndarray = np.array([0.0, 0.0, 1.0])
"""Centre of the table top in the world frame (metres). A 1.0 m counter: the GR1 arms are short
(the wrist reaches x ≈ -0.15 m at z ≈ 1.05 m), so a lower table would leave almost no workspace."""
TABLE_TOP_Z_M: float = float(TABLE_OFFSET_M[2])

SIM_TIMESTEP_S: float = 0.002


_ROBOSUITE_NOISE = ("private macro", "setup_macros", "robosuite_models", "mink-based")


def _quiet_robosuite() -> None:
    """Drop robosuite's import-time warnings that do not apply here (no private macro file, no
    robosuite_models, no mink IK: this suite uses neither)."""
    import logging
    import warnings

    warnings.filterwarnings(
        "ignore", message=r"invalid escape sequence", category=SyntaxWarning
    )  # robosuite's ASCII logo
    logger = logging.getLogger("robosuite_logs")
    if not any(getattr(f, "_okami", False) for f in logger.filters):
        noise = logging.Filter()
        noise.filter = lambda record: not any(s in record.getMessage() for s in _ROBOSUITE_NOISE)  # type: ignore[method-assign]
        noise._okami = True  # type: ignore[attr-defined]
        logger.addFilter(noise)


def scene_xml(table_rgba: tuple[float, float, float, float] | None = None, with_robot: bool = True) -> str:
    """The MJCF of robosuite's table arena with (by default) the GR1ArmsOnly robot and Inspire hands,
    no objects.

    Args:
        table_rgba: optional table-top colour.
        with_robot: False for the human-demonstration scenes (the person stands where the robot would).
    """
    _quiet_robosuite()
    from robosuite.models.arenas import TableArena
    from robosuite.models.bases import robot_base_factory
    from robosuite.models.grippers import gripper_factory
    from robosuite.models.robots import create_robot
    from robosuite.models.tasks import ManipulationTask

    robot = create_robot("GR1ArmsOnly", idn=0)
    robot.add_base(base=robot_base_factory(robot.default_base, idn=0))
    robot.update_joints()
    robot.update_actuators()
    for arm, hand in (("right", "InspireRightHand"), ("left", "InspireLeftHand")):
        robot.add_gripper(gripper_factory(hand, idn=f"0_{arm}"), robot.eef_name[arm])
    robot.set_base_xpos(gr1.BASE_POS_M)
    arena = TableArena(table_full_size=TABLE_FULL_SIZE_M, table_friction=(1.0, 5e-3, 1e-4), table_offset=TABLE_OFFSET_M)
    arena.set_origin([0, 0, 0])
    if table_rgba is not None:
        for geom in arena.worldbody.iter("geom"):
            if geom.get("name") == "table_visual":
                geom.set("rgba", " ".join(str(c) for c in table_rgba))
                geom.attrib.pop("material", None)
    task = ManipulationTask(mujoco_arena=arena, mujoco_robots=[robot] if with_robot else [], mujoco_objects=[])
    return task.get_xml()


def table_scene_spec(
    table_rgba: tuple[float, float, float, float] | None = None, with_robot: bool = False
) -> mujoco.MjSpec:
    """The table arena (with the robot if asked) as an editable ``MjSpec`` with the suite's physics
    options: 2 ms timestep, Euler integrator, multi-CCD contacts."""
    spec = mujoco.MjSpec.from_string(scene_xml(table_rgba, with_robot=with_robot))
    spec.option.timestep = SIM_TIMESTEP_S
    # Semi-implicit Euler: the servos' ω·dt = 0.063 is far inside its stability range, and it costs
    # half of implicit-fast per step on the 170-DoF salt scene (0.46 vs 1.0 ms, measured).
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    # Multi-CCD: several contact points for each touching pair of convex geoms (a finger link on the
    # bottle, a flat base on the table). Without it (OkamiEnv(multi_ccd=False)) salt's physics is cheaper
    # but OKAMI pours fewer grains; see the README's speed section.
    spec.option.enableflags |= mujoco.mjtEnableBit.mjENBL_MULTICCD
    return spec


def robot_scene_spec(table_rgba: tuple[float, float, float, float] | None = None) -> mujoco.MjSpec:
    """The robot scene as an editable ``MjSpec`` with the suite's physics options (see
    :func:`table_scene_spec`), gravity compensation on the arms and hands, and the arm motors turned
    into position servos (gains are set at run time, see :func:`set_arm_servo_gains`)."""
    spec = table_scene_spec(table_rgba, with_robot=True)
    for body in spec.bodies:
        if body.name.startswith(("robot0_", "gripper0_")) and body.name not in ("robot0_base",):
            body.gravcomp = 1.0
    arm_names = set(gr1.ARM_JOINTS)
    for act in spec.actuators:
        if act.target in arm_names or f"robot0_{act.target}" in arm_names:
            act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            act.forcerange = act.ctrlrange.copy()
            act.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
            act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
            act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
            act.gainprm[0] = 1.0
            act.biasprm[:3] = [0.0, -1.0, -0.1]
    return spec


@dataclass(frozen=True)
class RobotIndex:
    """Indices of the robot's joints and actuators in a compiled model."""

    arm_qpos: np.ndarray  # (14,) qpos addresses of the arm joints, action order
    arm_dof: np.ndarray  # (14,) dof addresses
    arm_actuators: np.ndarray  # (14,)
    arm_limits_rad: np.ndarray  # (14, 2)
    hand_qpos: np.ndarray  # (24,) right then left hand joints
    hand_actuators: np.ndarray  # (2, 12) right, left
    hand_ctrl_lo: np.ndarray  # (2, 12)
    hand_ctrl_hi: np.ndarray  # (2, 12)
    robot_body_ids: np.ndarray  # all bodies of the robot and hands

    @classmethod
    def from_model(cls, model: mujoco.MjModel) -> RobotIndex:
        jids = [model.joint(n).id for n in gr1.ARM_JOINTS]
        arm_act = []
        for n in gr1.ARM_JOINTS:
            a = [i for i in range(model.nu) if model.actuator_trnid[i, 0] == model.joint(n).id]
            arm_act.append(a[0])
        hand_act = np.zeros((2, 12), dtype=int)
        hand_qpos = []
        for k, side in enumerate(("right", "left")):
            acts = [i for i in range(model.nu) if model.actuator(i).name.startswith(f"gripper0_{side}_")]
            if len(acts) != 12:
                raise RuntimeError(f"expected 12 {side} hand actuators, found {len(acts)}")
            hand_act[k] = acts
            hand_qpos += [
                model.jnt_qposadr[j] for j in range(model.njnt) if model.joint(j).name.startswith(f"gripper0_{side}_")
            ]
        robot_bodies = [b for b in range(model.nbody) if model.body(b).name.startswith(("robot0_", "gripper0_"))]
        return cls(
            arm_qpos=np.array([model.jnt_qposadr[j] for j in jids]),
            arm_dof=np.array([model.jnt_dofadr[j] for j in jids]),
            arm_actuators=np.array(arm_act),
            arm_limits_rad=np.array([model.jnt_range[j] for j in jids]),
            hand_qpos=np.array(hand_qpos),
            hand_actuators=hand_act,
            hand_ctrl_lo=model.actuator_ctrlrange[hand_act, 0].copy(),
            hand_ctrl_hi=model.actuator_ctrlrange[hand_act, 1].copy(),
            robot_body_ids=np.array(robot_bodies),
        )


def scale_hand_gains(model: mujoco.MjModel, index: RobotIndex, scale: float = gr1.HAND_GAIN_SCALE) -> None:
    """Stiffen the Inspire hand position actuators (kp and the matching bias) by ``scale``."""
    ids = index.hand_actuators.ravel()
    model.actuator_gainprm[ids, 0] *= scale
    model.actuator_biasprm[ids, 1] *= scale


def set_arm_servo_gains(model: mujoco.MjModel, data: mujoco.MjData, index: RobotIndex) -> None:
    """Critically damped joint servos from the current joint-space inertia diagonal.

    kp_i = ω² M_ii [N·m/rad], kv_i = 2 ω M_ii [N·m·s/rad] with ω = ``ARM_SERVO_OMEGA_RAD_S``.
    Needs ``data.qM`` to be current (any mj_step/mj_forward leaves it so).
    """
    # qM is stored sparse; the diagonal of dof i sits at dof_Madr[i].
    m_diag = data.qM[model.dof_Madr[index.arm_dof]] + 0.0
    w = gr1.ARM_SERVO_OMEGA_RAD_S
    kp = w * w * m_diag
    kv = 2.0 * w * m_diag
    model.actuator_gainprm[index.arm_actuators, 0] = kp
    model.actuator_biasprm[index.arm_actuators, 1] = -kp
    model.actuator_biasprm[index.arm_actuators, 2] = -kv


HIDDEN_GROUP: int = 3


def hide_robot_collision_geoms(model: mujoco.MjModel, index: RobotIndex) -> None:
    """Move the robot's collision geoms (robosuite's group 0) to ``HIDDEN_GROUP`` so that cameras show
    only its visual meshes. Done after compile: robosuite computes inertia from group 0 only, and task
    objects keep their geoms in group 0 so that they both collide and render."""
    robot_geom = np.isin(model.geom_bodyid, index.robot_body_ids) & (model.geom_group == 0)
    model.geom_group[robot_geom] = HIDDEN_GROUP


def bodies_of(model: mujoco.MjModel, root_name: str) -> np.ndarray:
    """Ids of every body of the object whose root body is ``root_name`` (the root and its descendants)."""
    return np.flatnonzero(model.body_rootid == model.body(root_name).id)
