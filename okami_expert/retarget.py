"""Body retargeting (OKAMI stage 2): the human's arm poses → GR1 arm joint angles, solved with pink.

The human's shoulder, elbow and hand poses, expressed relative to the human torso (its lean since
the first frame is undone: the robot's torso cannot lean) and scaled about the shoulder by the
robot/human arm-length ratio, become targets in the robot's torso frame:

* the hand: the palm frame (:func:`okami_expert.hand_retarget.hand_frame`), position cost 1.0 and
  orientation cost 0.08 (the paper's wrist weights);
* the upper arm and the forearm: orientation targets with cost 0.04 each (the paper's shoulder and
  elbow weights). Both limb frames are built the same way on human and robot — x along the bone,
  z along the arm-plane normal (the elbow's hinge axis) — so they compare directly; the robot's are
  pinocchio frames on the shoulder and elbow links, calibrated at the ready posture;
* a posture regulariser (cost 1e-3) and the joint limits.

:class:`ArmIK` also serves the expert's per-control-step IK on warped palm targets.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pink
import pinocchio as pin
from pink.limits import ConfigurationLimit
from pink.tasks import FrameTask, PostureTask

from okami_envs import robot as gr1
from okami_envs.human import skeleton
from okami_expert.hand_retarget import hand_frame, inspire_closures
from okami_expert.kinematics import SIDES, ArmKinematics
from okami_expert.localization import vertical_axis

HAND_POSITION_COST, HAND_ORIENTATION_COST = 1.0, 0.08
SHOULDER_ORIENTATION_COST, ELBOW_ORIENTATION_COST = 0.04, 0.04
POSTURE_COST: float = 1e-3

HUMAN_TO_ROBOT_PALM_M = np.array([-0.019, 0.002, 0.0])
"""Where the robot's palm centre goes for a closed (wrapping) hand, in the human's hand frame (fingers,
normal, lateral) from the human's palm centre. The person holds a bottle ≈ 2 cm along the fingers from
the palm centre and ≈ r + 1.3 cm out of it; the Inspire hand holds it firmly only close to its palm
(tuned by placing the bottle on a grid around the palm frame, closing the hand and lifting: it holds
the bottle at ≈ 0.5 cm along the fingers and r + 0.8 cm out, and tips it over from further out). The
offset scales with the human's finger closure (:func:`robot_palm_offset`): for an open or flat hand
(a push) the palms themselves coincide."""


def robot_palm_offset(kp: np.ndarray, side: str) -> np.ndarray:
    """(3,) the hand-frame offset from the human's palm centre to the robot's, for (21, 3) keypoints of
    a closed hand, or for the (n, 21, 3) keypoints of a whole step: one offset for the step, from the
    closest the hand gets to closed at either end (a reach that ends in a grasp approaches already
    offset, a release leaves so; a push with a flat hand has none), so the palm does not slide along
    the object while the fingers close."""
    kp = np.asarray(kp)
    if kp.ndim == 2:
        return HUMAN_TO_ROBOT_PALM_M * float(np.mean(inspire_closures(kp, side)[:4]))
    ends = inspire_closures(kp[[0, -1]], side)[:, :4].mean(axis=1)
    return HUMAN_TO_ROBOT_PALM_M * float(ends.max())


INSPIRE_GRASP_ALONG_M: float = 0.012
"""Where the Inspire hand holds a wrapped object firmly: its centre (a bottle's axis) this far along the
fingers from the robot's palm centre (m): between where the palm offset ``HUMAN_TO_ROBOT_PALM_M``
put the bottle for demonstrators 1 and 2, whose grasps both hold; demonstrator 3's big hand put it
1–2 cm nearer the wrist, where the fingertips met it first and tipped it."""


def object_centre_along(cloud_m: np.ndarray, origin_m: np.ndarray, axis: np.ndarray) -> float:
    """The centre of an object along a direction (m from ``origin_m`` along unit ``axis``), from its
    partial cloud (N, 3): for a surface of revolution about a vertical axis, that axis (a camera sees
    one side of a bottle, whose points lie a radius off its centre); else the middle of the cloud's
    extent along ``axis`` (5th–95th percentile; a convex object's extremes across the view are on
    its silhouette, which the camera sees)."""
    axis_xy = vertical_axis(cloud_m)
    if axis_xy is not None:
        centre = np.array([axis_xy[0], axis_xy[1], origin_m[2]])  # the axis's point nearest the origin
        return float(axis @ (centre - origin_m))
    s = (np.asarray(cloud_m) - origin_m) @ axis
    lo, hi = np.percentile(s, [5, 95])
    return float(0.5 * (lo + hi))


def grasp_palm_offset(kp: np.ndarray, side: str, object_cloud_m: np.ndarray) -> np.ndarray:
    """(3,) the hand-frame offset from the human's palm centre to the robot's for a hand that closes on
    an object: along the fingers, so that the object's centre (from its demo cloud, world frame, m)
    lands ``INSPIRE_GRASP_ALONG_M`` along the robot's fingers, wherever the person held it (a big hand
    holds a bottle near its heel, a small one near the finger bases); out of the palm and sideways,
    ``HUMAN_TO_ROBOT_PALM_M``; all scaled by the hand's closure, as in :func:`robot_palm_offset`.
    ``kp``: (21, 3) keypoints of the ``side`` hand at the grasp."""
    R, c = hand_frame(np.asarray(kp, dtype=np.float64), side)
    off = HUMAN_TO_ROBOT_PALM_M.copy()
    off[0] = object_centre_along(np.asarray(object_cloud_m, dtype=np.float64), c, R[:, 0]) - INSPIRE_GRASP_ALONG_M
    return off * float(np.mean(inspire_closures(kp, side)[:4]))


def limb_frames(shoulder: np.ndarray, elbow: np.ndarray, wrist: np.ndarray, prev_normal: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(3, 3) upper-arm and forearm frames (x along the bone, z the arm-plane normal) and the normal used.
    A straight arm has no plane: ``prev_normal`` is kept then."""
    u = elbow - shoulder
    f = wrist - elbow
    u /= np.linalg.norm(u)
    f /= np.linalg.norm(f)
    n = np.cross(u, f)
    if np.linalg.norm(n) < 0.05 and prev_normal is not None:
        n = prev_normal
    n = n / np.linalg.norm(n)

    def frame(x):
        z = n - x * (n @ x)
        z /= np.linalg.norm(z)
        return np.stack([x, np.cross(z, x), z], axis=1)

    return frame(u), frame(f), n


@dataclass
class ArmTargets:
    """Per-side targets for one frame: ``T_world_palm`` (4, 4); limb orientations (3, 3) or None."""

    T_world_palm: dict[str, np.ndarray]
    R_upper_arm: dict[str, np.ndarray | None]
    R_forearm: dict[str, np.ndarray | None]


class ArmIK:
    """pink IK on :class:`ArmKinematics`, with the limb frames calibrated at the ready posture."""

    def __init__(self, kin: ArmKinematics, solver: str = "quadprog") -> None:
        self.kin = kin
        self.solver = solver
        model = kin.model
        q_ready = np.asarray(gr1.READY_ARM_QPOS_RAD, dtype=np.float64).copy()
        self.q_ready = q_ready
        kin.forward(q_ready)
        for side in SIDES:
            sh, el, wr = (kin.pose(f"{side}_{f}")[:3, 3] for f in ("shoulder", "elbow", "wrist"))
            U, F, _ = limb_frames(sh, el, wr)
            for name, link, R in (("upper_arm", "shoulder", U), ("forearm", "elbow", F)):
                fid = kin.frame_ids[f"{side}_{link}"]
                L = kin.data.oMf[fid]
                offset = pin.SE3(L.rotation.T @ R, np.zeros(3))
                fr = model.frames[fid]
                kin.frame_ids[f"{side}_{name}"] = model.addFrame(pin.Frame(f"{side}_{name}", fr.parentJoint, fr.placement * offset, pin.FrameType.OP_FRAME))
        kin.data = model.createData()
        self._ik_data = model.createData()
        self._tasks: dict[str, FrameTask] = {}  # built once: a task per frame, its target set per call
        self._posture = PostureTask(cost=POSTURE_COST)
        self.limits = [ConfigurationLimit(model)]
        self.arm_length_m = {}
        kin.forward(np.zeros(model.nq))
        for side in SIDES:
            sh, el, pa = (kin.pose(f"{side}_{f}")[:3, 3] for f in ("shoulder", "elbow", "palm"))
            self.arm_length_m[side] = float(np.linalg.norm(el - sh) + np.linalg.norm(pa - el))
        self.shoulder_m = {}
        kin.forward(q_ready)
        for side in SIDES:
            self.shoulder_m[side] = kin.pose(f"{side}_shoulder")[:3, 3].copy()

    def _task(self, frame: str, orientation_cost: float = 1.0) -> FrameTask:
        """The (reused) pink task on ``frame``; limb tasks are orientation-only with a fixed cost."""
        if frame not in self._tasks:
            self._tasks[frame] = FrameTask(frame, position_cost=0.0, orientation_cost=orientation_cost)
        return self._tasks[frame]

    def solve(self, q0: np.ndarray, targets: ArmTargets, sides: tuple[str, ...], q_posture: np.ndarray | None = None,
              hand_costs: tuple[float, float] = (HAND_POSITION_COST, HAND_ORIENTATION_COST), iters: int = 4, dt: float = 0.05,
              tol_m: float = 0.0) -> np.ndarray:
        """Joint angles (14,) near ``q0`` meeting ``targets`` for the arms in ``sides`` (the others keep ``q0``):
        ``iters`` pink iterations, fewer once every palm is within ``tol_m`` (m) of its target."""
        q0 = np.clip(np.asarray(q0, dtype=np.float64), self.kin.lower, self.kin.upper)  # measured angles can sit a hair past a limit
        cfg = pink.Configuration(self.kin.model, self._ik_data, q0.copy(), copy_data=False)  # IK's own data: no copy per call
        tasks = []
        for side in sides:
            t = self._task(f"{side}_palm")
            t.set_position_cost(hand_costs[0])
            t.set_orientation_cost(hand_costs[1])
            t.set_target(pin.SE3(targets.T_world_palm[side][:3, :3], targets.T_world_palm[side][:3, 3]))
            tasks.append(t)
            for name, cost, R in (("upper_arm", SHOULDER_ORIENTATION_COST, targets.R_upper_arm.get(side)), ("forearm", ELBOW_ORIENTATION_COST, targets.R_forearm.get(side))):
                if R is not None and cost > 0:
                    lt = self._task(f"{side}_{name}", cost)
                    lt.set_target(pin.SE3(R, np.zeros(3)))
                    tasks.append(lt)
        self._posture.set_target(np.asarray(q0 if q_posture is None else q_posture, dtype=np.float64))
        tasks.append(self._posture)
        frozen = [i for i, n in enumerate(gr1.ARM_JOINTS) if not any(n.startswith(f"robot0_{s[0]}_") for s in sides)]
        q_keep = cfg.q[frozen].copy()
        q = cfg.q.copy()
        for it in range(iters):
            v = pink.solve_ik(cfg, tasks, dt, solver=self.solver, limits=self.limits, safety_break=False)
            v[frozen] = 0.0
            if it == iters - 1:
                q = pin.integrate(self.kin.model, cfg.q, v * dt)  # the last: no kinematics needed
                break
            cfg.integrate_inplace(v, dt)  # integrates and runs kinematics for the next iteration
            q = cfg.q.copy()
            if tol_m > 0 and all(np.linalg.norm(cfg.get_transform_frame_to_world(f"{s}_palm").translation - targets.T_world_palm[s][:3, 3]) < tol_m
                                 for s in sides):
                break
        q[frozen] = q_keep
        return np.clip(q, self.kin.lower, self.kin.upper)


def human_arm_targets(joints_T_world: np.ndarray, hand_keypoints: np.ndarray, ik: ArmIK, torso_R0: np.ndarray) -> list[ArmTargets]:
    """Robot-frame targets for every frame of a (n, 52, 4, 4) joint / (n, 2, 21, 3) keypoint slice.

    ``torso_R0``: the human torso's orientation in the demo's first frame (its lean since then is undone)."""
    J = skeleton.SMPLH_JOINTS
    out = []
    normals: dict[str, np.ndarray | None] = {s: None for s in SIDES}
    spine = J.index("spine3")
    offsets = {side: robot_palm_offset(hand_keypoints[:, skeleton.HANDS.index(side)], side) for side in SIDES}
    for t in range(joints_T_world.shape[0]):
        dR = joints_T_world[t, spine, :3, :3] @ torso_R0.T  # lean since the first frame
        palms, uppers, fores = {}, {}, {}
        for side in SIDES:
            sh = joints_T_world[t, J.index(f"{side}_shoulder"), :3, 3]
            el = joints_T_world[t, J.index(f"{side}_elbow"), :3, 3]
            kp = hand_keypoints[t, skeleton.HANDS.index(side)]
            R_h, c_h = hand_frame(kp, side)
            c_robot_hand = c_h + R_h @ offsets[side]
            human_len = np.linalg.norm(el - sh) + np.linalg.norm(c_h - el)
            s = ik.arm_length_m[side] / human_len
            rel = lambda p: ik.shoulder_m[side] + s * (dR.T @ (p - sh))  # noqa: E731
            T = np.eye(4)
            T[:3, :3] = dR.T @ R_h
            T[:3, 3] = rel(c_robot_hand)
            palms[side] = T
            U, F, normals[side] = limb_frames(sh, el, kp[0], normals[side])
            uppers[side], fores[side] = dR.T @ U, dR.T @ F
        out.append(ArmTargets(palms, uppers, fores))
    return out
