"""Posing the kinematic person: analytic two-link arm IK with a natural elbow, wrist orientation and
named hand shapes. Writes the ball joints' ``qpos`` of the model built by
:func:`okami_envs.human.body_model.add_human`.

Hand frame (world rotation ``R_world_hand``, columns): ``fingers`` (wrist → middle knuckle),
``normal`` (out of the palm), ``lateral`` = fingers × normal. In the T-pose the left hand has fingers
+y and the palm facing down (normal -z); the right hand fingers -y, palm down.
"""

from __future__ import annotations

import mujoco
import numpy as np

from okami_envs.geometry import hand_frame, mat_to_quat, rotation_about
from okami_envs.human import skeleton

FINGERS = ("index", "middle", "ring", "pinky")
HAND_SHAPES: dict[str, dict[str, tuple[float, float, float]]] = {
    # per finger: flexion of joints 1, 2, 3 in radians (thumb: opposition, flexion 2, flexion 3)
    "open": {f: (0.0, 0.0, 0.0) for f in FINGERS} | {"thumb": (0.0, 0.0, 0.0)},
    "flat": {f: (0.05, 0.05, 0.05) for f in FINGERS} | {"thumb": (0.3, 0.1, 0.1)},
    "power": {f: (1.2, 1.3, 0.9) for f in FINGERS} | {"thumb": (1.0, 0.6, 0.6)},
    "pinch": {
        "index": (0.8, 0.7, 0.5),
        "middle": (0.5, 0.4, 0.3),
        "ring": (0.4, 0.3, 0.2),
        "pinky": (0.4, 0.3, 0.2),
        "thumb": (1.0, 0.5, 0.4),
    },
    "fist": {f: (1.5, 1.6, 1.2) for f in FINGERS} | {"thumb": (1.2, 0.9, 0.8)},
    "hook": {f: (0.4, 1.3, 0.9) for f in FINGERS} | {"thumb": (0.3, 0.1, 0.1)},
}
"""Named hand shapes: open (pre-grasp), flat (pushing), power (wrap a bottle), pinch, fist, hook (fingers
curled over an edge to pull it, thumb out of the way)."""


class HumanPoser:
    """Sets arm and hand joints of the person in ``model``/``data`` (names ``{prefix}{joint}``)."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, prefix: str = "human_") -> None:
        self.model, self.data, self.prefix = model, data, prefix
        self._bid = {j: model.body(prefix + j).id for j in skeleton.SMPLH_JOINTS}
        self._qadr = {
            j: int(model.jnt_qposadr[model.body_jntadr[self._bid[j]]]) for j in skeleton.SMPLH_JOINTS if j != "pelvis"
        }
        off = lambda j: model.body_pos[self._bid[j]].copy()  # noqa: E731
        self.upper_arm_m = {s: float(np.linalg.norm(off(f"{s}_elbow"))) for s in ("left", "right")}
        self.forearm_m = {s: float(np.linalg.norm(off(f"{s}_wrist"))) for s in ("left", "right")}
        mujoco.mj_kinematics(model, data)

    # ---------------------------------------------------------------------------------------------
    def _world_R(self, joint: str) -> np.ndarray:
        return self.data.xmat[self._bid[joint]].reshape(3, 3).copy()

    def _set_world_R(self, joint: str, R_world: np.ndarray) -> None:
        """Set ``joint``'s ball so that its body has world rotation ``R_world`` (parents must be current)."""
        parent = self.model.body_parentid[self._bid[joint]]
        R_rest = np.zeros(9)
        mujoco.mju_quat2Mat(R_rest, self.model.body_quat[self._bid[joint]])
        R_parent = self.data.xmat[parent].reshape(3, 3) @ R_rest.reshape(3, 3)
        a = self._qadr[joint]
        self.data.qpos[a : a + 4] = mat_to_quat(R_parent.T @ R_world)
        mujoco.mj_kinematics(self.model, self.data)

    def set_lean(self, pitch_rad: float) -> None:
        """Bend forward at the lower spine by ``pitch_rad`` (0 = upright), shifting the shoulders
        forward; arms must be set again afterwards."""
        sign = 1.0  # +pitch bends towards the person's +x (forward)
        a = self._qadr["spine1"]
        self.data.qpos[a : a + 4] = mat_to_quat(rotation_about(np.array([0.0, 1.0, 0.0]), sign * pitch_rad))
        mujoco.mj_kinematics(self.model, self.data)

    def joint_pos(self, joint: str) -> np.ndarray:
        return self.data.xpos[self._bid[joint]].copy()

    # ---------------------------------------------------------------------------------------------
    def set_arm(self, side: str, wrist_pos_m: np.ndarray, R_world_hand: np.ndarray, elbow_out: float = 0.35) -> float:
        """Put the ``side`` wrist at ``wrist_pos_m`` with hand orientation ``R_world_hand``.

        The elbow goes to the lowest point of its circle, tilted outwards by ``elbow_out`` (0 = straight
        down, 1 = straight out to the side), as people hold their elbows below their wrists.
        Returns the wrist position error in metres (0 unless the target is out of reach).
        """
        sign = 1.0 if side == "left" else -1.0
        S = self.joint_pos(f"{side}_shoulder")
        L1, L2 = self.upper_arm_m[side], self.forearm_m[side]
        d_vec = np.asarray(wrist_pos_m, dtype=np.float64) - S
        d = float(np.clip(np.linalg.norm(d_vec), abs(L1 - L2) + 1e-4, L1 + L2 - 1e-4))
        u = d_vec / np.linalg.norm(d_vec)
        a = (L1**2 - L2**2 + d**2) / (2 * d)
        r = np.sqrt(max(L1**2 - a**2, 0.0))
        pelvis_R = self._world_R("pelvis")
        pref = (1 - elbow_out) * np.array([0.0, 0.0, -1.0]) + elbow_out * sign * pelvis_R[:, 1]
        v = pref - (pref @ u) * u
        if np.linalg.norm(v) < 1e-6:
            v = np.cross(u, pelvis_R[:, 0])
        v /= np.linalg.norm(v)
        E = S + a * u + r * v
        W = S + d * u
        # upper arm: its rest axis (±y) along S→E, its rest z (elbow flexion axis) normal to the arm plane
        up_dir = (E - S) / L1
        fore_dir = (W - E) / L2
        n = np.cross(up_dir, fore_dir)
        if np.linalg.norm(n) < 1e-6:  # straight arm: any normal
            n = np.cross(up_dir, pelvis_R[:, 2])
        n /= np.linalg.norm(n)
        y_axis = sign * up_dir
        z_axis = -sign * n
        R_upper = np.stack([np.cross(y_axis, z_axis), y_axis, z_axis], axis=1)
        self._set_world_R(f"{side}_shoulder", R_upper)
        angle = float(np.arccos(np.clip(up_dir @ fore_dir, -1, 1)))
        self._set_world_R(f"{side}_elbow", rotation_about(n, angle) @ R_upper)
        self._set_world_R(f"{side}_wrist", self._hand_body_R(side, R_world_hand))
        return float(np.linalg.norm(self.joint_pos(f"{side}_wrist") - wrist_pos_m))

    @staticmethod
    def _rest_hand_frame(side: str) -> np.ndarray:
        """The hand frame in the wrist body's own axes: T-pose fingers ±y, normal -z, lateral = fingers × normal."""
        return hand_frame(np.array([0.0, 1.0 if side == "left" else -1.0, 0.0]), np.array([0.0, 0.0, -1.0]))

    def _hand_body_R(self, side: str, R_world_hand: np.ndarray) -> np.ndarray:
        """World rotation of the wrist body for a hand frame."""
        return R_world_hand @ self._rest_hand_frame(side).T

    def hand_frame(self, side: str) -> np.ndarray:
        """Current ``R_world_hand`` (columns fingers, normal, lateral)."""
        return self._world_R(f"{side}_wrist") @ self._rest_hand_frame(side)

    def set_hand_shape(
        self, side: str, shape: str | dict[str, tuple[float, float, float]], amount: float = 1.0
    ) -> None:
        """Curl the fingers of ``side`` into a named shape (see ``HAND_SHAPES``), ``amount`` ∈ [0, 1] of the way."""
        if isinstance(shape, str):
            if shape not in HAND_SHAPES:
                raise ValueError(f"unknown hand shape {shape!r}; valid: {sorted(HAND_SHAPES)}")
            shape = HAND_SHAPES[shape]
        sign = 1.0 if side == "left" else -1.0
        for finger, angles in shape.items():
            for k, ang in enumerate(angles, start=1):
                a = self._qadr[f"{side}_{finger}{k}"]
                th = amount * ang
                if finger == "thumb" and k == 1:  # opposition: swing the thumb under the palm towards the fingers
                    q = mat_to_quat(
                        rotation_about(np.array([0.0, 0.0, -sign]), 0.6 * th)
                        @ rotation_about(np.array([sign, 0.0, 0.0]), -0.6 * th)
                    )
                else:  # flexion towards the palm (-z in the hand's rest frame)
                    q = mat_to_quat(
                        rotation_about(np.array([sign, 0.0, 0.0]), -th * sign * sign)
                        if finger != "thumb"
                        else rotation_about(np.array([0.0, 0.0, -sign]), th)
                    )
                self.data.qpos[a : a + 4] = q
        mujoco.mj_kinematics(self.model, self.data)
