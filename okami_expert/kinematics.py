"""A pinocchio model of the GR1's two arms, built from the compiled MuJoCo model of an Okami env.

Torso and head are frozen (GR1ArmsOnly welds them); the 14 arm hinges become revolute joints in the
action order (right arm 7, then left arm 7); every other body is folded into fixed placements. The
world frame is MuJoCo's world frame. Frames, per side ∈ {right, left}:

    {side}_shoulder   the upper arm after the three shoulder joints (robot0_{s}_upper_arm_yaw)
    {side}_elbow      the forearm after the elbow (robot0_{s}_lower_arm_pitch)
    {side}_wrist      robosuite's grip site at the hand's flange (gripper0_{side}_grip_site)
    {side}_hand       the hand frame: origin at the wrist site, columns (fingers, palm normal, fingers × normal),
                      the convention of :class:`okami_envs.scripted.HandFrame` and of the human demo's hands
    {side}_palm       the hand frame moved to the palm centre (the mean of the wrist site and the
                      four finger-base sites)
    {side}_forearm_centre  the centre of the forearm's collision box (robot0_{s}_hand_yaw's geom)
    torso             the centre of the torso's collision box (robot0_torso_waist_roll's geom), fixed

Built from the MuJoCo model rather than parsed from MJCF: pin's MJCF parser put site frames 120°
off and returned an empty model for a full scene (see shared/NOTES.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
import pinocchio as pin

from okami_envs import robot as gr1
from okami_envs.geometry import hand_frame, palm_normal, quat_to_mat

ARM_JOINTS: tuple[str, ...] = tuple(gr1.RIGHT_ARM_JOINTS) + tuple(gr1.LEFT_ARM_JOINTS)
FINGER_BASE_SITES = ("index_proximal", "middle_proximal", "ring_proximal", "pinky_proximal")
FINGER_DISTAL_SITES = ("index_distal", "middle_distal", "ring_distal", "pinky_distal")
OPPOSED_SITES = ("thumb_distal", "index_distal", "middle_distal")
"""The distal sites of the thumb and the two fingers it closes against (:func:`opposition_in_palm`)."""
CLOSURE_GRID: np.ndarray = np.linspace(0.0, 1.0, 11)
"""The finger closures (0 open … 1 closed, the action's scale) :func:`distal_in_palm` tabulates."""


TORSO_BODY = "robot0_torso_waist_roll"


def collision_geom(m: mujoco.MjModel, body: str) -> int:
    """The id of ``body``'s first colliding geom (the GR1's links each carry one box)."""
    b = m.body(body).id
    for g in range(m.ngeom):
        if m.geom_bodyid[g] == b and (m.geom_contype[g] or m.geom_conaffinity[g]):
            return g
    raise ValueError(f"body {body} has no colliding geom")


def _se3(R: np.ndarray, p: np.ndarray) -> pin.SE3:
    return pin.SE3(np.asarray(R, dtype=np.float64), np.asarray(p, dtype=np.float64))


@dataclass
class ArmKinematics:
    """The pinocchio model (``model``, ``data``) plus the MuJoCo addresses of its joints."""

    model: pin.Model
    data: pin.Data
    qpos_adr: np.ndarray  # (14,) MuJoCo qpos addresses of the arm joints, in pinocchio's q order
    frame_ids: dict[str, int]
    torso_radius_m: float = 0.0
    """The radius of the torso collision box's bounding sphere (about the ``torso`` frame), m."""

    @classmethod
    def from_mujoco(cls, m: mujoco.MjModel, d: mujoco.MjData | None = None) -> ArmKinematics:
        """Build from a compiled model of an Okami env (``d``: the state the hands are read in, open by default)."""
        if d is None:
            d = mujoco.MjData(m)
            mujoco.mj_kinematics(m, d)
        model = pin.Model()
        model.name = "gr1_arms"
        arm = {m.joint(n).id: n for n in ARM_JOINTS}
        placed: dict[int, tuple[int, pin.SE3]] = {0: (0, pin.SE3.Identity())}  # mj body → (pin joint, T_joint_body)
        qadr = {}
        for b in range(1, m.nbody):
            parent = int(m.body_parentid[b])
            if parent not in placed:
                continue
            jp, T_jp = placed[parent]
            T = T_jp * _se3(quat_to_mat(m.body_quat[b]), m.body_pos[b])
            joints = list(range(m.body_jntadr[b], m.body_jntadr[b] + m.body_jntnum[b])) if m.body_jntnum[b] > 0 else []
            mine = [j for j in joints if j in arm]
            if mine:
                j = mine[0]
                if m.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE or len(joints) != 1:
                    raise ValueError(f"arm joint {arm[j]} must be the only hinge of body {m.body(b).name}")
                anchor = _se3(np.eye(3), m.jnt_pos[j])
                lo, hi = m.jnt_range[j]
                jid = model.addJoint(
                    jp,
                    pin.JointModelRevoluteUnaligned(*m.jnt_axis[j]),
                    T * anchor,
                    arm[j],
                    np.array([100.0]),
                    np.array([10.0]),
                    np.array([lo]),
                    np.array([hi]),
                )
                model.appendBodyToJoint(jid, pin.Inertia.Random(), pin.SE3.Identity())
                placed[b] = (jid, anchor.inverse())
                qadr[arm[j]] = int(m.jnt_qposadr[j])
            elif joints:
                continue  # fingers, objects: not part of the arm model
            else:
                placed[b] = (jp, T)
        if len(qadr) != len(ARM_JOINTS):
            raise ValueError(f"found {len(qadr)} of the {len(ARM_JOINTS)} arm joints in the MuJoCo model")
        names = [model.names[i] for i in range(1, model.njoints)]
        if names != list(ARM_JOINTS):
            raise ValueError(f"joint order {names} is not the action order {list(ARM_JOINTS)}")

        def add(name: str, mj_body: int, T_body_frame: pin.SE3) -> int:
            jid, T_jb = placed[mj_body]
            return model.addFrame(pin.Frame(name, jid, T_jb * T_body_frame, pin.FrameType.OP_FRAME))

        frame_ids = {}
        for side in gr1.SIDES:
            s = side[0]
            frame_ids[f"{side}_shoulder"] = add(
                f"{side}_shoulder", m.body(f"robot0_{s}_upper_arm_yaw").id, pin.SE3.Identity()
            )
            frame_ids[f"{side}_elbow"] = add(
                f"{side}_elbow", m.body(f"robot0_{s}_lower_arm_pitch").id, pin.SE3.Identity()
            )
            w = m.site(f"gripper0_{side}_grip_site").id
            wb = int(m.site_bodyid[w])
            T_b_w = _se3(quat_to_mat(m.site_quat[w]), m.site_pos[w])
            frame_ids[f"{side}_wrist"] = add(f"{side}_wrist", wb, T_b_w)
            # the hand frame from the finger-base sites, in the wrist site's frame (hand as in `d`)
            R_w = d.site_xmat[w].reshape(3, 3)
            loc = {
                n: R_w.T @ (d.site_xpos[m.site(f"gripper0_{side}_site_{s}_{n}").id] - d.site_xpos[w])
                for n in FINGER_BASE_SITES
            }
            f = loc["middle_proximal"]
            R_w_h = hand_frame(f, palm_normal(f, loc["index_proximal"] - loc["pinky_proximal"], side))
            frame_ids[f"{side}_hand"] = add(f"{side}_hand", wb, T_b_w * _se3(R_w_h, np.zeros(3)))
            palm = np.mean([np.zeros(3)] + list(loc.values()), axis=0)
            frame_ids[f"{side}_palm"] = add(f"{side}_palm", wb, T_b_w * _se3(R_w_h, palm))
            g = collision_geom(m, f"robot0_{s}_hand_yaw")
            frame_ids[f"{side}_forearm_centre"] = add(
                f"{side}_forearm_centre", int(m.geom_bodyid[g]), _se3(np.eye(3), m.geom_pos[g])
            )
        g_torso = collision_geom(m, TORSO_BODY)
        frame_ids["torso"] = add("torso", int(m.geom_bodyid[g_torso]), _se3(np.eye(3), m.geom_pos[g_torso]))
        return cls(
            model=model,
            data=model.createData(),
            qpos_adr=np.array([qadr[n] for n in ARM_JOINTS]),
            frame_ids=frame_ids,
            torso_radius_m=float(m.geom_rbound[g_torso]),
        )

    # --- queries ----------------------------------------------------------------------------------
    def q_from_qpos(self, qpos: np.ndarray) -> np.ndarray:
        """(14,) arm angles, rad, from a MuJoCo ``qpos``."""
        return np.asarray(qpos)[self.qpos_adr].astype(np.float64)

    def forward(self, q: np.ndarray) -> None:
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, dtype=np.float64))

    def pose(self, frame: str) -> np.ndarray:
        """(4, 4) ``T_world_frame`` after :meth:`forward`."""
        return self.data.oMf[self.frame_ids[frame]].homogeneous.copy()

    def fk(self, q: np.ndarray, frame: str) -> np.ndarray:
        self.forward(q)
        return self.pose(frame)

    @property
    def lower(self) -> np.ndarray:
        return self.model.lowerPositionLimit.copy()

    @property
    def upper(self) -> np.ndarray:
        return self.model.upperPositionLimit.copy()


def _hand_drives(
    m: mujoco.MjModel, side: str, thumb: bool, kin: ArmKinematics | None = None
) -> tuple[mujoco.MjData, np.ndarray, list[int], np.ndarray]:
    """For posing the ``side`` hand in ``m`` at its home configuration: the data, ``T_world_palm``
    (4, 4), the hand's finger actuators (with the thumb's or without) and their joints' qpos addresses.
    ``kin``: ``m``'s arm kinematics when the caller has them (building them is the cost here); they are
    left posed at the home configuration."""
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    kin = ArmKinematics.from_mujoco(m, d) if kin is None else kin
    T = kin.fk(kin.q_from_qpos(d.qpos), f"{side}_palm")
    drives = [
        a
        for a in range(m.nu)
        if m.actuator(a).name.startswith(f"gripper0_{side}_") and (thumb or "thumb" not in m.actuator(a).name)
    ]
    expected = 12 if thumb else 8
    if len(drives) != expected:
        which = "hand actuators" if thumb else "finger actuators besides the thumb"
        raise ValueError(f"expected {expected} {side} {which}, found {len(drives)}")
    adr = np.array([m.jnt_qposadr[m.actuator_trnid[a, 0]] for a in drives])
    return d, T, drives, adr


def distal_in_palm(
    m: mujoco.MjModel, side: str, closures: np.ndarray = CLOSURE_GRID, kin: ArmKinematics | None = None
) -> np.ndarray:
    """(len(closures), 3) the centroid of the ``side`` Inspire hand's four distal finger sites (its distal
    finger joints) in the ``{side}_palm`` frame (m), with the four fingers at each closure (0 open … 1
    closed, mapped onto the finger actuators' ranges as the action is) and the thumb open: where a curled
    hand's fingers bear on an edge they hook over."""
    d, T, drives, adr = _hand_drives(m, side, thumb=False, kin=kin)
    lo, hi = m.actuator_ctrlrange[drives, 0], m.actuator_ctrlrange[drives, 1]
    sites = [m.site(f"gripper0_{side}_site_{side[0]}_{n}").id for n in FINGER_DISTAL_SITES]
    out = np.empty((len(closures), 3))
    for i, c in enumerate(np.asarray(closures, dtype=np.float64)):
        d.qpos[adr] = lo + c * (hi - lo)
        mujoco.mj_kinematics(m, d)
        out[i] = T[:3, :3].T @ (d.site_xpos[sites].mean(axis=0) - T[:3, 3])
    return out


def opposition_in_palm(m: mujoco.MjModel, side: str, kin: ArmKinematics | None = None) -> np.ndarray:
    """(3,) the mean of the ``side`` Inspire hand's thumb, index and middle distal sites
    (:data:`OPPOSED_SITES`) with the whole hand closed, in the ``{side}_palm`` frame (m): where the thumb
    pinches a wrapped object against the fingers. It lies 1.4 cm across the palm from its centre, towards
    the thumb (the frame's third axis, fingers × palm normal: + on the right hand, − on the left); a lying
    bag wrapped with its middle under the palm's centre was held by the ring and little fingers' side,
    and slipped out (Bagging's dev layouts 11–30: 5 of 20 held under vision, 11 of 20 with its middle
    here)."""
    d, T, drives, adr = _hand_drives(m, side, thumb=True, kin=kin)
    d.qpos[adr] = m.actuator_ctrlrange[drives, 1]
    mujoco.mj_kinematics(m, d)
    sites = [m.site(f"gripper0_{side}_site_{side[0]}_{n}").id for n in OPPOSED_SITES]
    return T[:3, :3].T @ (d.site_xpos[sites].mean(axis=0) - T[:3, 3])
