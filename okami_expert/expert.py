"""The OKAMI expert: a reference plan replayed in an Okami env by object-aware retargeting, and the ORION
baseline as the OKAMI paper adapted it.

Per plan step, at its start:

1. localise the step's anchor object (:mod:`okami_expert.localization`): the target for a reach, a
   push, a release or a carry with no new relation (target-only warp); the reference when the step
   brings the target into a relation with it (reference-based warp);
2. retarget the step's human motion (:mod:`okami_expert.retarget`): the human's palm, upper-arm and
   forearm poses → robot joint angles with pink; their forward kinematics is the robot palm path;
3. warp that path (:mod:`okami_expert.warping`) to start at the robot's palm and end where the
   object's motion takes the demo's end pose;
4. replay it at the control rate with the human's timing: per control step, pink IK on the warped
   palm pose (position 1.0, rotation 0.08) with the retargeted angles as the posture, joint steps
   capped at ``max_joint_speed_rad_s``; the hands follow the human's finger keypoints
   (:mod:`okami_expert.hand_retarget`).

ORION (``method='orion'``): the palm path is the centroid of the human's finger keypoints, warped the
same way, solved by position-only IK (no body-pose or wrist-orientation targets) with the same hand mapping.

When an object is out of sight or a warped target is out of reach, the expert stops (``done``, with the
reason in ``info``) and holds the arms where they are; it never raises during an episode.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from okami_envs import robot as gr1
from okami_envs.human import skeleton
from okami_expert.hand_retarget import hand_frame, inspire_closures
from okami_expert.kinematics import SIDES, ArmKinematics
from okami_expert.localization import GroundTruthLocaliser, NotVisible, VisionLocaliser
from okami_expert.plan import Plan, PlanStep, mirror_plan
from okami_expert.retarget import ArmIK, ArmTargets, human_arm_targets, robot_palm_offset
from okami_expert.warping import warp_trajectory

METHODS: tuple[str, ...] = ("okami", "orion")
UNREACHABLE_M: float = 0.04
CLOSE_WHEN_WITHIN_M: float = 0.02
"""The hands close further only while the palm is this close to its warped target: a robot lagging
behind the human's path must not close its fingers before its palm is at the object."""
THUMB_LEAD_S: float = 1.0
"""The Inspire thumb turns across the palm ahead of the human's opposition by this much: it must be
in place before the fingers wrap an object, where a human thumb turns while closing."""
"""A warped end pose the IK misses by more than this is unreachable."""


@dataclass
class _StepRun:
    index: int
    sides: tuple[str, ...]
    palm: dict[str, np.ndarray]  # side → (n, 4, 4) warped palm poses at the control rate
    q_posture: np.ndarray  # (n, 14)
    closures: np.ndarray  # (n, 12) [right 6, left 6]
    anchor: str
    warp: str
    k: int = 0
    ik_err_m: list[float] = field(default_factory=list)


def _resample_poses(X: np.ndarray, n: int) -> np.ndarray:
    N = X.shape[0]
    if N == 1:
        return np.repeat(X, n, axis=0)
    s = np.linspace(0, N - 1, n)
    out = np.tile(np.eye(4), (n, 1, 1))
    for k in range(3):
        out[:, k, 3] = np.interp(s, np.arange(N), X[:, k, 3])
    out[:, :3, :3] = Slerp(np.arange(N), Rotation.from_matrix(X[:, :3, :3]))(s).as_matrix()
    return out


def _resample(a: np.ndarray, n: int) -> np.ndarray:
    N = a.shape[0]
    s = np.linspace(0, N - 1, n)
    flat = a.reshape(N, -1)
    return np.stack([np.interp(s, np.arange(N), flat[:, j]) for j in range(flat.shape[1])], axis=1).reshape((n,) + a.shape[1:])


class OkamiExpert:
    """Scripted expert from a plan. ``env``: an Okami env (wrapped or not); ``vision``: localise objects
    with the head camera (else ground truth); ``speed``: >1 replays faster than the human."""

    def __init__(self, plan: Plan, env, vision: bool = True, method: str = "okami", speed: float = 1.0, max_joint_speed_rad_s: float = 3.0) -> None:
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        if not plan.steps:
            raise ValueError("the plan has no steps")
        self.plan, self.method, self.vision, self.speed = plan, method, vision, speed
        self.plans = [plan, mirror_plan(plan)]  # the demo, and its mirror image for layouts on the other side
        self.env = env.unwrapped
        self.kin = ArmKinematics.from_mujoco(self.env.model)
        self.ik = ArmIK(self.kin)
        self.control_hz = float(self.env.control_freq_hz)
        self.max_step_rad = max_joint_speed_rad_s / self.control_hz
        spine = skeleton.SMPLH_JOINTS.index("spine3")
        self.torso_R0 = plan.steps[0].arrays["joints_T_world"][0, spine, :3, :3].astype(np.float64)
        self.ik_time_s = 0.0
        self.ik_calls = 0
        self.reset()

    # --- episode ---------------------------------------------------------------------------------
    def reset(self, obs: Any = None) -> None:
        self.plan = self.plans[0]
        self.chosen = False
        self.step_i = 0
        self.run: _StepRun | None = None
        self.done = False
        self.reason: str | None = None
        self.q_cmd: np.ndarray | None = None
        self.hand_cmd = np.zeros(12)
        self.localiser = self._localiser(self.plan)
        self.log: list[dict[str, Any]] = []

    def _localiser(self, plan: Plan):
        if self.vision:
            return VisionLocaliser(self.env)
        return GroundTruthLocaliser(self.env, plan.demo["K"], plan.demo["T_world_camera"], plan.demo["image_size_px"])

    @property
    def info(self) -> dict[str, Any]:
        return {"expert_step": self.step_i, "expert_done": self.done, "expert_reason": self.reason, "expert_mirrored": bool(self.plan.info.get("mirrored")),
                "expert_log": self.log}

    def _choose(self) -> _StepRun:
        """Step 0 with the demo's arm, or, when that cannot reach, with the mirror-image plan's arm."""
        errors = []
        for plan in self.plans:
            self.plan, self.localiser = plan, self._localiser(plan)
            try:
                return self._begin(0)
            except _Unreachable as e:
                errors.append(str(e))
        self.plan, self.localiser = self.plans[0], self._localiser(self.plans[0])
        raise _Unreachable(" / mirrored: ".join(errors))

    def _measured_q(self) -> np.ndarray:
        return self.kin.q_from_qpos(self.env.data.qpos)

    def _hold(self) -> np.ndarray:
        q = self.q_cmd if self.q_cmd is not None else self._measured_q()
        return np.concatenate([q, self.hand_cmd]).astype(np.float32)

    def _stop(self, reason: str) -> np.ndarray:
        self.done = True
        self.reason = reason
        return self._hold()

    def act(self, obs: Any = None) -> np.ndarray:
        """The (26,) action for this control step (arms: absolute joint targets in rad; hands: closures)."""
        if self.done:
            return self._hold()
        if self.q_cmd is None:
            self.q_cmd = self._measured_q()
        try:
            while self.run is None or self.run.k >= len(self.run.q_posture):
                if self.run is not None:
                    self.log.append({"step": self.run.index, "anchor": self.run.anchor, "warp": self.run.warp,
                                     "ik_err_m": float(np.max(self.run.ik_err_m)) if self.run.ik_err_m else 0.0})
                    self.step_i += 1
                if self.step_i >= len(self.plan.steps):
                    return self._stop("plan complete")
                self.run = self._begin(self.step_i) if self.chosen else self._choose()
                self.chosen = True
        except NotVisible as e:
            return self._stop(f"step {self.step_i}: not visible: {e}")
        except _Unreachable as e:
            return self._stop(f"step {self.step_i}: unreachable: {e}")
        r = self.run
        targets = ArmTargets({s: r.palm[s][r.k] for s in r.sides}, {}, {})
        t0 = time.perf_counter()
        costs = (1.0, 0.0) if self.method == "orion" else (1.0, 0.08)
        q = self.ik.solve(self.q_cmd, targets, r.sides, q_posture=r.q_posture[r.k], hand_costs=costs, iters=2)
        self.ik_time_s += time.perf_counter() - t0
        self.ik_calls += 1
        self.q_cmd = self.q_cmd + np.clip(q - self.q_cmd, -self.max_step_rad, self.max_step_rad)
        self.kin.forward(self._measured_q())
        err = max(float(np.linalg.norm(self.kin.pose(f"{s}_palm")[:3, 3] - r.palm[s][r.k][:3, 3])) for s in r.sides)
        r.ik_err_m.append(err)
        want = r.closures[r.k]
        self.hand_cmd = want if err < CLOSE_WHEN_WITHIN_M else np.minimum(want, self.hand_cmd)
        r.k += 1
        return np.concatenate([self.q_cmd, self.hand_cmd]).astype(np.float32)

    # --- one step --------------------------------------------------------------------------------
    def _anchor(self, step: PlanStep) -> tuple[str, str, np.ndarray]:
        """The object the step's warp follows, which warp, and the plan's cloud of it at the step's start."""
        if step.segment_type == "manipulation" and step.reference_object:
            return step.reference_object, "reference", step.arrays["reference_cloud_start"]
        return step.target_object, "target", step.arrays["target_cloud_start"]

    def _begin(self, i: int) -> _StepRun:
        step = self.plan.steps[i]
        sides = SIDES if step.moving_arm == "both" else (step.moving_arm,)
        J, KP = step.arrays["joints_T_world"].astype(np.float64), step.arrays["hand_keypoints"].astype(np.float64)
        n = J.shape[0]
        anchor, warp, cloud = self._anchor(step)
        T_delta = self.localiser.delta(anchor, cloud.astype(np.float64), key=i)
        q_now = self.q_cmd.copy()
        # demo palm path in the robot's frame (OKAMI: retargeted body motion; ORION: finger centroid)
        q_ret = np.zeros((n, 14))
        palm: dict[str, np.ndarray] = {s: np.zeros((n, 4, 4)) for s in sides}
        human_end: dict[str, np.ndarray] = {}
        for s in sides:  # the human's palm at the step's end, in the robot palm's convention (world frame)
            kp_end = KP[-1, skeleton.HANDS.index(s)]
            R_h, c_h = hand_frame(kp_end, s)
            H = np.eye(4)
            H[:3, :3], H[:3, 3] = R_h, c_h + R_h @ robot_palm_offset(kp_end, s)
            human_end[s] = H
        if self.method == "okami":
            targets = human_arm_targets(J, KP, self.ik, self.torso_R0)
            q = q_now
            for k in range(n):
                q = self.ik.solve(q, targets[k], sides, q_posture=self.ik.q_ready, iters=12 if k == 0 else 3)
                q_ret[k] = q
                self.kin.forward(q)
                for s in sides:
                    palm[s][k] = self.kin.pose(f"{s}_palm")
        else:
            q_ret[:] = q_now
            for s in sides:
                kp = KP[:, skeleton.HANDS.index(s)]
                R_h, _ = hand_frame(kp, s)
                centroid = kp[:, 1:].mean(axis=1)  # the fingers' keypoints
                palm[s][:, :3, :3] = R_h
                palm[s][:, :3, 3] = centroid + np.einsum("nij,nj->ni", R_h, np.stack([robot_palm_offset(k, s) for k in kp]))
        self.kin.forward(q_now)
        m = max(1, int(round(n / self.plan.demo["fps"] * self.control_hz / self.speed)))
        warped = {}
        for s in sides:
            S = self.kin.pose(f"{s}_palm")
            if self.method == "orion":  # position only: keep the robot's palm orientation
                palm[s][:, :3, :3] = S[:3, :3]
                end = T_delta @ palm[s][-1]
            else:
                end = T_delta @ human_end[s]
            warped[s] = _resample_poses(warp_trajectory(palm[s], S, T_delta, T_world_end=end), m)
        # reachability of the step's end
        q_end = self.ik.solve(q_ret[-1], ArmTargets({s: warped[s][-1] for s in sides}, {}, {}), sides, q_posture=q_ret[-1], iters=20,
                              hand_costs=(1.0, 0.0) if self.method == "orion" else (1.0, 0.08))
        self.kin.forward(q_end)
        miss = max(float(np.linalg.norm(self.kin.pose(f"{s}_palm")[:3, 3] - warped[s][-1][:3, 3])) for s in sides)
        if miss > UNREACHABLE_M:
            raise _Unreachable(f"the {'/'.join(sides)} palm misses the warped end pose by {miss:.3f} m")
        closures = np.concatenate([inspire_closures(KP[:, skeleton.HANDS.index("right")], "right"),
                                   inspire_closures(KP[:, skeleton.HANDS.index("left")], "left")], axis=1)
        lead = max(1, int(round(THUMB_LEAD_S * self.plan.demo["fps"])))
        for col in (5, 11):  # thumb rotation leads
            c = closures[:, col].copy()
            closures[:, col] = [c[k : k + lead].max() for k in range(n)]
        return _StepRun(i, sides, warped, _resample(q_ret, m), _resample(closures, m), anchor, warp)


class _Unreachable(RuntimeError):
    pass


def ready_action() -> np.ndarray:
    return np.asarray(gr1.READY_ACTION, dtype=np.float32)
