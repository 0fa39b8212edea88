"""The GR1 humanoid (arms only, torso and head welded) with two Inspire hands.

Everything about the robot that the rest of the suite needs lives here: joint and action names, the
ready posture, the arm servo gains and the closure → actuator mapping of the hands.

Frames: robosuite's world frame (x forward from the robot towards the table, y to the robot's left,
z up, metres). The robot base sits at ``BASE_POS_M`` in that frame.

Action (26,), float32, in this order (``ACTION_NAMES``):

* 0–6   right arm joint targets, radians, absolute
* 7–13  left arm joint targets, radians, absolute
* 14–19 right hand closure in [0, 1] (0 open, 1 closed) for [pinky, ring, middle, index, thumb_bend, thumb_rot]
* 20–25 left hand closure, same order
"""

from __future__ import annotations

import numpy as np

SIDES: tuple[str, ...] = ("right", "left")
"""The robot's two sides in action order (right arm and hand first); the human motion track keeps its
own order, :data:`okami_envs.human.skeleton.HANDS` (left first, as MANO's)."""

ARM_JOINT_SUFFIXES: tuple[str, ...] = (
    "shoulder_pitch",
    "shoulder_roll",
    "shoulder_yaw",
    "elbow_pitch",
    "wrist_yaw",
    "wrist_roll",
    "wrist_pitch",
)
RIGHT_ARM_JOINTS: tuple[str, ...] = tuple(f"robot0_r_{s}" for s in ARM_JOINT_SUFFIXES)
LEFT_ARM_JOINTS: tuple[str, ...] = tuple(f"robot0_l_{s}" for s in ARM_JOINT_SUFFIXES)
ARM_JOINTS: tuple[str, ...] = RIGHT_ARM_JOINTS + LEFT_ARM_JOINTS

HAND_DOFS: tuple[str, ...] = ("pinky", "ring", "middle", "index", "thumb_bend", "thumb_rot")
"""The Inspire hand's six action DoFs, in action order."""

# Which hand DoF drives each of the 12 hand actuators, in the actuator order of robosuite's Inspire
# XML: pinky_distal, pinky_proximal, ring_distal, ring_proximal, middle_distal, middle_proximal,
# index_distal, index_proximal, thumb_distal, thumb_middle, thumb_proximal_2, thumb_proximal_1.
HAND_ACTUATOR_DOF: np.ndarray = np.array([0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4, 5])

ACTION_NAMES: tuple[str, ...] = (
    tuple(f"right_arm/{s}" for s in ARM_JOINT_SUFFIXES)
    + tuple(f"left_arm/{s}" for s in ARM_JOINT_SUFFIXES)
    + tuple(f"right_hand/{d}" for d in HAND_DOFS)
    + tuple(f"left_hand/{d}" for d in HAND_DOFS)
)
ACTION_DIM: int = len(ACTION_NAMES)
ARM_SLICE = slice(0, 14)
RIGHT_HAND_SLICE = slice(14, 20)
LEFT_HAND_SLICE = slice(20, 26)
HAND_CLOSURE_SLICES: dict[str, slice] = {"right": slice(0, 6), "left": slice(6, 12)}
"""Each hand's six closures within the 12 hand entries of an action (``action[14:26]``: right, then left)."""

READY_ARM_QPOS_RAD: np.ndarray = np.array(
    # right: shoulder pitch/roll/yaw, elbow, wrist yaw/roll/pitch
    [0.0, -0.29, 0.14, -1.98, 0.0, 0.0, 0.0]
    # left mirrors the right (roll and yaw change sign)
    + [0.0, 0.29, -0.14, -1.98, 0.0, 0.0, 0.0]
)
"""Ready posture at reset: upper arms hanging slightly out, elbows bent 113°, forearms raised
forward; the wrists sit at (x, y, z) ≈ (-0.30, ∓0.24, 1.20) m, 20 cm above the table top and behind
the workspace, hands open. Both hands are in the head camera's view and clear of every object."""

READY_ACTION: np.ndarray = np.concatenate([READY_ARM_QPOS_RAD, np.zeros(12)]).astype(np.float32)

ARM_SERVO_OMEGA_RAD_S: float = float(np.sqrt(1000.0))
"""Natural frequency of the arm joint servos. The gains are set per control step from the joint-space
inertia (kp = ω² M_ii, kv = 2 ω M_ii), i.e. critically damped, matching robosuite's JOINT_POSITION
controller with kp=1000, damping_ratio=1, but run inside MuJoCo's integrator instead of Python."""

ARM_MAX_SPEED_RAD_S: np.ndarray = np.tile([1.0, 1.0, 1.0, 1.0, np.pi, np.pi, np.pi], 2)
"""Fastest each arm joint target may move (rad/s, in ``ARM_JOINTS`` order): the env moves every commanded
target at most this far per second of control from where it was last commanded. robosuite's GR1 model
carries no velocity limits; these are ours: 1 rad/s for the shoulder and elbow, which carry the arm's
mass, π rad/s for the light wrist — the proximal joints of arms are the slow ones. A command can no
longer whip an arm at 30–40 rad/s and slam a drawer shut in one 50 ms step."""

HAND_MAX_CLOSURE_PER_S: float = 2.0
"""Fastest a hand closure command may change (per second of control): a full open-to-closed stroke
takes 0.5 s (our choice, in the range of small servo-driven hands; the model carries no speed)."""

HAND_GAIN_SCALE: float = 10.0
"""Multiplier on the Inspire hand actuators' stock kp (stock gains close the hand in 1–2 s; ×10 closes
it within 0.3 s of sim time)."""

BASE_POS_M: np.ndarray = np.array([-0.52, 0.0, 0.95])
"""Robot base (pelvis) position in the world frame: 12 cm behind the table's front edge (x = -0.4 m),
3 cm closer than robosuite's default placement, which leaves the chest just clear of the table."""


def side_of(p_world_m: np.ndarray) -> str:
    """The hand ('right' or 'left') on the side of the robot a world point (m) lies: y < 0 is the robot's right."""
    return "right" if p_world_m[1] < 0 else "left"
