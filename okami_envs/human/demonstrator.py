"""The synthetic human demonstrator: executes a task's human demonstration script in its
:class:`~okami_envs.human.demo_scene.DemoScene` and records the demo file's contents.

Timing is human-like: every subgoal is a minimum-jerk segment (position and a slerped orientation),
scaled by the demonstrator's speed, with short pauses at contacts. The person is kinematic; objects
are simulated: the hands push them through invisible palm colliders (mocap bodies), and a grasped
object follows its hand through a weld that is switched on when the grasp closes.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from tqdm import tqdm

from okami_envs import scene as okami_scene
from okami_envs.geometry import arc_between, hand_frame, min_jerk
from okami_envs.human import body_model, skeleton
from okami_envs.human.demo_file import HumanDemo
from okami_envs.human.okami_release import hand_keypoints_from_joints
from okami_envs.human.pose import HumanPoser
from okami_envs.tasks.subgoals import Subgoal, together

REST_WRIST_M = {"left": np.array([-0.44, 0.26, 1.22]), "right": np.array([-0.44, -0.26, 1.22])}
"""Where the idle hands rest: in front of the body, just above the table's front edge."""
REST_HAND = {s: hand_frame([0.6, 0.0, -0.8], [0.0, -sgn, 0.0]) for s, sgn in (("left", 1.0), ("right", -1.0))}
MAX_LEAN_RAD: float = np.deg2rad(35.0)


@dataclass(frozen=True)
class Demonstrator:
    """A synthetic person: body size and speed (a speed of 1.4 moves 40% faster)."""

    name: str
    shape: body_model.BodyShape
    speed: float


PRESETS: dict[int, Demonstrator] = {
    1: Demonstrator("1: 1.72 m, normal speed", body_model.BodyShape(1.72), 1.0),
    2: Demonstrator("2: 1.58 m, 40% faster", body_model.BodyShape(1.58, arm_scale=0.97), 1.4),
    3: Demonstrator(
        "3: 1.90 m, long arms, deliberate", body_model.BodyShape(1.90, arm_scale=1.05, leg_scale=1.03), 0.85
    ),
}


def _slerp_R(R0: np.ndarray, R1: np.ndarray, s: float) -> np.ndarray:
    q0, q1 = np.zeros(4), np.zeros(4)
    mujoco.mju_mat2Quat(q0, R0.ravel())
    mujoco.mju_mat2Quat(q1, R1.ravel())
    if q0 @ q1 < 0:
        q1 = -q1
    ang = np.arccos(np.clip(q0 @ q1, -1.0, 1.0))
    q = q0 if ang < 1e-9 else (np.sin((1 - s) * ang) * q0 + np.sin(s * ang) * q1) / np.sin(ang)
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, q / np.linalg.norm(q))
    return R.reshape(3, 3)


class Recorder:
    """Runs one demonstration and collects frames, the motion track and the ground truth."""

    def __init__(self, scene, demonstrator: Demonstrator, show_progress: bool = True) -> None:
        self.scene = scene
        self.dem = demonstrator
        self.poser = HumanPoser(scene.human_model, scene.human_data)
        self.show_progress = show_progress
        self.wrist = {s: REST_WRIST_M[s].copy() for s in ("left", "right")}
        self.R = {s: REST_HAND[s].copy() for s in ("left", "right")}
        self.shape = {s: ("open", 0.0) for s in ("left", "right")}
        self.lean = 0.0
        self.frames: list[dict[str, np.ndarray]] = []
        self.joints: list[np.ndarray] = []
        tracked_names = list(scene.task.object_names) + [d.name for d in scene.distractors]
        self._tracked = np.concatenate([okami_scene.bodies_of(scene.model, n) for n in tracked_names])
        self.object_pos: list[np.ndarray] = []
        self.welds: dict[tuple[str, str], int] = {}
        self._finger_at: dict[str, np.ndarray] = {}

    # --- posing -----------------------------------------------------------------------------------
    def _pose(self) -> float:
        """Apply lean, arms and hands; returns the worst wrist position error."""
        self.poser.set_lean(self.lean)
        err = 0.0
        for s in ("left", "right"):
            err = max(err, self.poser.set_arm(s, self.wrist[s], self.R[s]))
            shape, amount = self.shape[s]
            self.poser.set_hand_shape(s, "open")
            if amount > 0:
                self.poser.set_hand_shape(s, shape, amount)
        return err

    def _lean_for(self, side: str, wrist: np.ndarray, R: np.ndarray) -> float:
        """Smallest forward lean (5° steps) that brings ``wrist`` within reach."""
        for lean in np.arange(0.0, MAX_LEAN_RAD + 1e-9, np.deg2rad(5.0)):
            self.poser.set_lean(lean)
            if self.poser.set_arm(side, wrist, R) < 1e-4:
                return float(lean)
        raise RuntimeError(
            f"{self.dem.name}: {side} wrist target {np.round(wrist, 3)} out of reach even leaning "
            f"{np.rad2deg(MAX_LEAN_RAD):.0f}°"
        )

    # --- physics ----------------------------------------------------------------------------------
    def _collider_pose(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        R = self.poser.hand_frame(side)
        q = np.zeros(4)
        mujoco.mju_mat2Quat(q, R.ravel())
        return self.poser.joint_pos(f"{side}_wrist"), q

    def _finger_pose(self, side: str) -> tuple[np.ndarray, np.ndarray]:
        """The finger bar's pose: centred between the index and pinky distal joints, its axis along them."""
        a, b = self.poser.joint_pos(f"{side}_index3"), self.poser.joint_pos(f"{side}_pinky3")
        z = (a - b) / max(float(np.linalg.norm(a - b)), 1e-9)
        x = np.cross(z, [0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.cross(z, [1.0, 0.0, 0.0])
        x /= np.linalg.norm(x)
        q = np.zeros(4)
        mujoco.mju_mat2Quat(q, np.column_stack([x, np.cross(z, x), z]).ravel())
        return 0.5 * (a + b), q

    def _finger_contacts(self, side: str) -> None:
        """The finger bar collides while the hand is (at least 70% of the way) in the hook shape."""
        m = self.scene.model
        b = self.scene.finger_body[side]
        shape, amount = self.shape[side]
        on = int(shape == "hook" and amount >= 0.7)
        m.geom_contype[m.body_geomadr[b]] = m.geom_conaffinity[m.body_geomadr[b]] = on
        m.body_contype[b] = m.body_conaffinity[b] = on

    def _advance(self, dt: float, start_pose: dict) -> None:
        """Step the task physics by ``dt``, moving the palm (and finger) colliders linearly from ``start_pose``."""
        m, d = self.scene.model, self.scene.data
        end_pose = {s: self._collider_pose(s) for s in ("left", "right")}
        end_f = {s: self._finger_pose(s) for s in ("left", "right")}
        start_f = {s: self._finger_at.get(s, end_f[s][0]) for s in ("left", "right")}
        for s in ("left", "right"):
            self._finger_contacts(s)
        n = max(1, int(round(dt / m.opt.timestep)))
        for k in range(1, n + 1):
            a = k / n
            for s in ("left", "right"):
                mid = m.body_mocapid[self.scene.collider_body[s]]
                d.mocap_pos[mid] = (1 - a) * start_pose[s][0] + a * end_pose[s][0]
                d.mocap_quat[mid] = end_pose[s][1]
                fid = m.body_mocapid[self.scene.finger_body[s]]
                d.mocap_pos[fid] = (1 - a) * start_f[s] + a * end_f[s][0]
                d.mocap_quat[fid] = end_f[s][1]
            mujoco.mj_step(m, d)
        self._finger_at = {s: end_f[s][0] for s in ("left", "right")}

    def _attach(self, side: str, obj: str) -> None:
        m, d = self.scene.model, self.scene.data
        eq = self.scene.weld_id[(side, obj)]
        hand = self.scene.collider_body[side]
        body = m.body(obj).id
        # relative pose of the object in the hand collider's frame, frozen at the grasp
        R_h = d.xmat[hand].reshape(3, 3)
        rel_pos = R_h.T @ (d.xpos[body] - d.xpos[hand])
        q_h_inv, rel_q = np.zeros(4), np.zeros(4)
        mujoco.mju_negQuat(q_h_inv, d.xquat[hand])
        mujoco.mju_mulQuat(rel_q, q_h_inv, d.xquat[body])
        m.eq_data[eq, 0:3] = 0.0  # anchor at the object's origin (MjSpec's weld default is not zero)
        m.eq_data[eq, 3:6] = rel_pos
        m.eq_data[eq, 6:10] = rel_q
        m.eq_data[eq, 10] = 1.0  # torque scale
        d.eq_active[eq] = 1
        self._collider_contacts(side, False)  # the weld holds the object; the palm box would fight it

    def _detach(self, side: str, obj: str) -> None:
        self.scene.data.eq_active[self.scene.weld_id[(side, obj)]] = 0
        self._collider_contacts(side, True)

    def _collider_contacts(self, side: str, on: bool) -> None:
        m = self.scene.model
        b = self.scene.collider_body[side]
        g = m.body_geomadr[b]
        m.geom_contype[g] = m.geom_conaffinity[g] = 1 if on else 0
        m.body_contype[b] = m.body_conaffinity[b] = 1 if on else 0

    # --- recording --------------------------------------------------------------------------------
    def _record_frame(self) -> None:
        self.frames.append(self.scene.render(depth=True, segmentation=True))
        self.joints.append(self.scene.human_joint_poses())
        self.object_pos.append(self.scene.data.xpos[self._tracked].copy())

    def _move(self, g: Subgoal, prog: float, w0: np.ndarray, R0: np.ndarray, shape0: tuple[str, float]) -> None:
        """Put ``g``'s hand ``prog`` (0–1, already eased) of the way from (``w0``, ``R0``, ``shape0``) to the
        subgoal: the wrist on a line or on the subgoal's arc, the orientation slerped, the hand shape
        closing (or, for a new shape, opening the old one first)."""
        self.R[g.side] = _slerp_R(R0, g.R_world_hand, prog)
        if g.pivot_m is not None and g.axis is not None:
            off = np.zeros(3) if g.arc_point_in_hand_m is None else g.arc_point_in_hand_m
            p = arc_between(w0 + R0 @ off, g.wrist_pos_m + g.R_world_hand @ off, g.pivot_m, g.axis, prog)
            self.wrist[g.side] = p - self.R[g.side] @ off
        else:
            self.wrist[g.side] = (1 - prog) * w0 + prog * g.wrist_pos_m
        if g.hand_shape == shape0[0]:
            self.shape[g.side] = (g.hand_shape, shape0[1] + prog * (1.0 - shape0[1]))
        else:  # open the old shape, then close into the new one
            self.shape[g.side] = (
                (shape0[0], shape0[1] * (1 - min(1.0, 2 * prog))) if prog < 0.5 else (g.hand_shape, 2 * prog - 1)
            )

    def run(self, script: list[Subgoal], settle_s: float = 0.3) -> tuple[HumanDemo, dict]:
        fps = self.scene.fps
        dt = 1.0 / fps
        self._pose()
        for s in ("left", "right"):
            mid = self.scene.model.body_mocapid[self.scene.collider_body[s]]
            self.scene.data.mocap_pos[mid], self.scene.data.mocap_quat[mid] = self._collider_pose(s)
        steps: list[dict] = []
        total = int(
            sum(max(g.duration_s / self.dem.speed + g.pause_s for g in grp) * fps for grp in together(script))
            + 2 * settle_s * fps
        )
        bar = tqdm(
            total=total,
            desc=f"demonstrator {self.dem.name}",
            unit="frame",
            disable=not self.show_progress or None,
            leave=False,
        )
        for _ in range(int(settle_s * fps)):
            start = {s: self._collider_pose(s) for s in ("left", "right")}
            self._advance(dt, start)
            self._record_frame()
            bar.update()
        for group in together(script):
            first = len(self.frames)
            w0 = {g.side: self.wrist[g.side].copy() for g in group}
            R0 = {g.side: self.R[g.side].copy() for g in group}
            shape0 = {g.side: self.shape[g.side] for g in group}
            lean0 = self.lean
            lean1 = max(max(self._lean_for(g.side, g.wrist_pos_m, g.R_world_hand) for g in group), 0.0)
            self._pose()  # restore after the lean search
            n_of = {g.side: max(1, int(round(g.duration_s / self.dem.speed * fps))) for g in group}
            n = max(n_of.values())
            for k in range(1, n + 1):
                start = {sd: self._collider_pose(sd) for sd in ("left", "right")}
                for g in group:
                    self._move(g, float(min_jerk(min(1.0, k / n_of[g.side]))), w0[g.side], R0[g.side], shape0[g.side])
                prog = float(min_jerk(k / n))
                self.lean = (1 - prog) * lean0 + prog * lean1
                self._pose()
                self._advance(dt, start)
                self._record_frame()
                bar.update()
            for g in group:
                if g.attach:
                    self._attach(g.side, g.attach)
                if g.detach:
                    self._detach(g.side, g.detach)
            for _ in range(int(round(max(g.pause_s for g in group) * fps))):
                start = {sd: self._collider_pose(sd) for sd in ("left", "right")}
                self._advance(dt, start)
                self._record_frame()
                bar.update()
            for g in group:
                steps.append(
                    {
                        "kind": g.kind,
                        "segment": g.segment,
                        "side": g.side,
                        "target": g.target,
                        "reference": g.reference,
                        "start_frame": first,
                        "end_frame": len(self.frames) - 1,
                    }
                )
        for _ in range(int(settle_s * fps)):
            start = {s: self._collider_pose(s) for s in ("left", "right")}
            self._advance(dt, start)
            self._record_frame()
            bar.update()
        bar.close()
        traj = np.stack(self.object_pos)  # (T, n_bodies, 3)
        gt: dict = {"steps": steps}
        gt.update(
            {
                f"traj_{self.scene.model.body(b).name}": traj[:, k].astype(np.float32)
                for k, b in enumerate(self._tracked)
            }
        )
        return self._demo(), gt

    def _demo(self) -> HumanDemo:
        cam = self.scene.camera_params()
        joints = np.stack(self.joints)
        return HumanDemo(
            rgb=np.stack([f["rgb"] for f in self.frames]),
            depth_m=np.stack([f["depth"] for f in self.frames]),
            fx=cam.fx,
            fy=cam.fy,
            cx=cam.cx,
            cy=cam.cy,
            T_world_camera=cam.T_world_camera,
            fps=float(self.scene.fps),
            joints_T_world=joints,
            hand_keypoints=hand_keypoints_from_joints(joints),
            instance_ids=np.stack([f["segmentation"] for f in self.frames]),
            id_to_name=dict(enumerate(self.scene.instance_names)),
            meta={"source": "synthetic", "task": self.scene.task.name, "demonstrator": self.dem.name},
        )


__all__ = ["PRESETS", "Demonstrator", "Recorder", "skeleton"]
