"""pink IK on the GR1's arm model: palm pose targets (position and orientation costs), limb orientation
targets (upper arm, forearm), a posture regulariser and the joint limits. It serves body retargeting
(:mod:`okami_expert.retarget`) and the expert's per-control-step IK on warped palm targets."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pink
import pinocchio as pin
from pink.barriers import BodySphericalBarrier
from pink.limits import ConfigurationLimit
from pink.tasks import FrameTask, PostureTask

from okami_envs import robot as gr1
from okami_envs.robot import SIDES
from okami_expert.kinematics import ArmKinematics

HAND_POSITION_COST, HAND_ORIENTATION_COST = 1.0, 0.08
SHOULDER_ORIENTATION_COST, ELBOW_ORIENTATION_COST = 0.04, 0.04
POSTURE_COST: float = 1e-3
IK_DT: float = 0.05
"""The integration step of one pink iteration (s): the IK's own scale, not the control period."""
TORSO_CLEARANCE_M: float = 0.03
"""The forearm's centre is kept this far beyond the torso's collision box's bounding sphere (m), about
the forearm box's half width: a hand carrying something across the body to a target near the chest
otherwise drives its forearm into the torso, which stops the arm and knocks the object out of the hand
(Bagging's dev layouts 12 and 18). Keeping the palm out too (its box's half thickness) made no more of
them succeed."""


STRAIGHT_SIN: float = 0.5
"""Below this sine of the elbow's bend (30°) the arm plane is only partly trusted: a straightening arm's
plane is ill-defined and, read raw, swings at up to ~340°/s on reconstructed tracks."""


def limb_frames(
    shoulder: np.ndarray, elbow: np.ndarray, wrist: np.ndarray, prev_normal: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(3, 3) upper-arm and forearm frames (x along the bone, z the arm-plane normal) and the normal used.
    With ``prev_normal`` (the last frame's), the plane follows the arm's in proportion to how bent the arm
    is (fully from 30° of bend, not at all when straight), so the swivel target turns smoothly as an elbow
    straightens instead of jumping."""
    u = elbow - shoulder
    f = wrist - elbow
    u /= np.linalg.norm(u)
    f /= np.linalg.norm(f)
    n = np.cross(u, f)
    bend = float(np.linalg.norm(n))
    if prev_normal is not None:
        w = min(1.0, bend / STRAIGHT_SIN)
        n = w * (n / max(bend, 1e-12)) + (1.0 - w) * prev_normal
        if np.linalg.norm(n) < 1e-6:  # the plane flipped in one frame: keep the last one
            n = prev_normal
    elif bend < 1e-9:  # straight, and no plane before: any plane through the bone
        n = np.cross(u, [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0])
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

    def __init__(self, kin: ArmKinematics, solver: str = "quadprog", torso_barrier: bool = True) -> None:
        """``torso_barrier``: keep each forearm out of the torso (:data:`TORSO_CLEARANCE_M`)."""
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
                kin.frame_ids[f"{side}_{name}"] = model.addFrame(
                    pin.Frame(f"{side}_{name}", fr.parentJoint, fr.placement * offset, pin.FrameType.OP_FRAME)
                )
        kin.data = model.createData()
        self._ik_data = model.createData()
        self._tasks: dict[str, FrameTask] = {}  # built once: a task per frame, its target set per call
        self._posture = PostureTask(cost=POSTURE_COST)
        self.limits = [ConfigurationLimit(model)]
        self.barriers: dict[str, BodySphericalBarrier] = {
            side: BodySphericalBarrier(
                (f"{side}_forearm_centre", "torso"),
                d_min=kin.torso_radius_m + TORSO_CLEARANCE_M,
                gain=1.0 / IK_DT,  # the margin may close within one iteration: it binds only at the torso
                safe_displacement_gain=0.0,  # and no pull away from the torso while clear of it
            )
            for side in SIDES
            if torso_barrier
        }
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

    def solve(
        self,
        q0: np.ndarray,
        targets: ArmTargets,
        sides: tuple[str, ...],
        q_posture: np.ndarray | None = None,
        hand_costs: tuple[float, float] = (HAND_POSITION_COST, HAND_ORIENTATION_COST),
        iters: int = 4,
        dt: float = IK_DT,
        tol_m: float = 0.0,
    ) -> np.ndarray:
        """Joint angles (14,) near ``q0`` meeting ``targets`` for the arms in ``sides`` (the others keep ``q0``):
        ``iters`` pink iterations, fewer once every palm is within ``tol_m`` (m) of its target."""
        q0 = np.clip(
            np.asarray(q0, dtype=np.float64), self.kin.lower, self.kin.upper
        )  # measured angles can sit a hair past a limit
        cfg = pink.Configuration(
            self.kin.model, self._ik_data, q0.copy(), copy_data=False
        )  # IK's own data: no copy per call
        tasks = []
        for side in sides:
            t = self._task(f"{side}_palm")
            t.set_position_cost(hand_costs[0])
            t.set_orientation_cost(hand_costs[1])
            t.set_target(pin.SE3(targets.T_world_palm[side][:3, :3], targets.T_world_palm[side][:3, 3]))
            tasks.append(t)
            for name, cost, R in (
                ("upper_arm", SHOULDER_ORIENTATION_COST, targets.R_upper_arm.get(side)),
                ("forearm", ELBOW_ORIENTATION_COST, targets.R_forearm.get(side)),
            ):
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
            v = pink.solve_ik(
                cfg,
                tasks,
                dt,
                solver=self.solver,
                limits=self.limits,
                barriers=[self.barriers[s] for s in sides if s in self.barriers],
                safety_break=False,
            )
            v[frozen] = 0.0
            if it == iters - 1:
                q = pin.integrate(self.kin.model, cfg.q, v * dt)  # the last: no kinematics needed
                break
            cfg.integrate_inplace(v, dt)  # integrates and runs kinematics for the next iteration
            q = cfg.q.copy()
            if tol_m > 0 and all(
                np.linalg.norm(
                    cfg.get_transform_frame_to_world(f"{s}_palm").translation - targets.T_world_palm[s][:3, 3]
                )
                < tol_m
                for s in sides
            ):
                break
        q[frozen] = q_keep
        return np.clip(q, self.kin.lower, self.kin.upper)
