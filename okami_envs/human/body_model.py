"""A procedural SMPL-H-like human: a kinematic tree of the 52 SMPL-H joints with capsule and ellipsoid
flesh, built as MJCF through ``MjSpec`` and scaled by height and limb proportions.

Frames: the person's root frame has +x forward (the way they face), +y to their left, +z up; the rest
pose is SMPL-H's T-pose (arms straight out along ±y, palms down, fingers straight). Every joint is a
body named ``{prefix}{joint}``; all but the pelvis hang off their parent on a ball joint, the pelvis
on a free joint, so a pose is just ``qpos`` and the joint poses are the bodies' world poses.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from okami_envs.human import skeleton

REFERENCE_HEIGHT_M: float = 1.75
SKIN_RGBA: tuple[float, float, float, float] = (0.86, 0.69, 0.58, 1.0)
SHIRT_RGBA: tuple[float, float, float, float] = (0.25, 0.38, 0.6, 1.0)
TROUSERS_RGBA: tuple[float, float, float, float] = (0.2, 0.2, 0.24, 1.0)

# Parent of each SMPL-H joint and its offset from the parent in the rest pose, metres, for a 1.75 m
# person (root frame axes). Fingers: the hand's frame has the fingers along the arm (±y), palm down.
_BODY: dict[str, tuple[str | None, tuple[float, float, float]]] = {
    "pelvis": (None, (0.0, 0.0, 0.0)),
    "left_hip": ("pelvis", (0.0, 0.09, -0.08)),
    "right_hip": ("pelvis", (0.0, -0.09, -0.08)),
    "spine1": ("pelvis", (-0.01, 0.0, 0.11)),
    "left_knee": ("left_hip", (0.01, 0.0, -0.40)),
    "right_knee": ("right_hip", (0.01, 0.0, -0.40)),
    "spine2": ("spine1", (0.0, 0.0, 0.13)),
    "left_ankle": ("left_knee", (-0.02, 0.0, -0.41)),
    "right_ankle": ("right_knee", (-0.02, 0.0, -0.41)),
    "spine3": ("spine2", (0.0, 0.0, 0.06)),
    "left_foot": ("left_ankle", (0.12, 0.0, -0.05)),
    "right_foot": ("right_ankle", (0.12, 0.0, -0.05)),
    "neck": ("spine3", (0.0, 0.0, 0.22)),
    "left_collar": ("spine3", (0.0, 0.07, 0.13)),
    "right_collar": ("spine3", (0.0, -0.07, 0.13)),
    "head": ("neck", (0.02, 0.0, 0.10)),
    "left_shoulder": ("left_collar", (0.0, 0.11, 0.0)),
    "right_shoulder": ("right_collar", (0.0, -0.11, 0.0)),
    "left_elbow": ("left_shoulder", (0.0, 0.27, 0.0)),
    "right_elbow": ("right_shoulder", (0.0, -0.27, 0.0)),
    "left_wrist": ("left_elbow", (0.0, 0.25, 0.0)),
    "right_wrist": ("right_elbow", (0.0, -0.25, 0.0)),
}
# Hand joints in the left hand's frame (x forward, y along the fingers, z up); mirrored in y for the right.
_FINGER_BASE: dict[str, tuple[float, float, float]] = {
    "index": (0.025, 0.090, 0.0),
    "middle": (0.005, 0.095, 0.0),
    "ring": (-0.015, 0.090, 0.0),
    "pinky": (-0.032, 0.080, 0.0),
    "thumb": (0.030, 0.030, -0.015),
}
_PHALANX_M: dict[str, tuple[float, float]] = {  # base→middle, middle→distal joint lengths
    "index": (0.040, 0.024),
    "middle": (0.044, 0.027),
    "ring": (0.040, 0.026),
    "pinky": (0.031, 0.020),
    "thumb": (0.035, 0.030),
}
_THUMB_DIR = np.array([0.6, 0.8, 0.0])  # the thumb points forward-out in the rest pose
HEAD_TOP_ABOVE_HEAD_M: float = 0.18
"""Crown of the head above the SMPL-H head joint, at the reference height (scales with height)."""
_LEG_CHAIN_M: float = 0.86  # knee + ankle + foot drops (the part leg_scale scales), reference size
_HIP_DROP_M: float = 0.08
_SOLE_M: float = 0.01


@dataclass(frozen=True)
class BodyShape:
    """Body size. ``height_m`` scales everything; ``arm_scale`` and ``leg_scale`` further scale the
    limbs (the torso absorbs the difference so that the standing height stays ``height_m``)."""

    height_m: float = 1.75
    arm_scale: float = 1.0
    leg_scale: float = 1.0
    shoulder_scale: float = 1.0

    def __post_init__(self) -> None:
        if not 1.5 <= self.height_m <= 1.95:
            raise ValueError(f"height_m={self.height_m} outside the supported 1.50–1.95 m")
        for k in ("arm_scale", "leg_scale", "shoulder_scale"):
            if not 0.85 <= getattr(self, k) <= 1.15:
                raise ValueError(f"{k}={getattr(self, k)} outside 0.85–1.15")


def rest_offsets(shape: BodyShape) -> dict[str, tuple[str | None, np.ndarray]]:
    """Parent and rest offset (metres) of every one of the 52 joints for ``shape``."""
    s = shape.height_m / REFERENCE_HEIGHT_M
    legs = ("hip", "knee", "ankle", "foot")
    arms = ("elbow", "wrist")
    out: dict[str, tuple[str | None, np.ndarray]] = {}
    leg_extra = _LEG_CHAIN_M * (shape.leg_scale - 1.0)  # leg length change (m at reference size) taken from the spine
    for name, (parent, off) in _BODY.items():
        o = np.array(off) * s
        if any(name.endswith(k) for k in legs[1:]):
            o *= shape.leg_scale
        if any(name.endswith(k) for k in arms):
            o *= shape.arm_scale
        if name.endswith("shoulder"):
            o *= shape.shoulder_scale
        if name == "spine2":
            o[2] -= leg_extra * s  # keep the standing height
        out[name] = (parent, o)
    for side, sign in (("left", 1.0), ("right", -1.0)):
        for finger, base in _FINGER_BASE.items():
            direction = _THUMB_DIR if finger == "thumb" else np.array([0.0, 1.0, 0.0])
            l1, l2 = _PHALANX_M[finger]
            mirror = np.array([1.0, sign, 1.0])
            k = s * shape.arm_scale
            out[f"{side}_{finger}1"] = (f"{side}_wrist", np.array(base) * mirror * k)
            out[f"{side}_{finger}2"] = (f"{side}_{finger}1", direction * l1 * mirror * k)
            out[f"{side}_{finger}3"] = (f"{side}_{finger}2", direction * l2 * mirror * k)
    return {j: out[j] for j in skeleton.SMPLH_JOINTS}


def pelvis_height_m(shape: BodyShape) -> float:
    """Standing pelvis height above the floor."""
    return (_HIP_DROP_M + _LEG_CHAIN_M * shape.leg_scale + _SOLE_M) * shape.height_m / REFERENCE_HEIGHT_M


def add_human(
    spec: mujoco.MjSpec, shape: BodyShape, prefix: str = "human_", pos_m=(0.0, 0.0, 0.0), yaw_rad: float = 0.0
) -> mujoco.MjsBody:
    """Add the person to ``spec`` standing with their feet at ``pos_m`` (world), facing ``yaw_rad``.

    The flesh is visual only (``contype = conaffinity = 0``): the demonstrator drives the person
    kinematically and moves objects through its own contact bodies.
    """
    offsets = rest_offsets(shape)
    s = shape.height_m / REFERENCE_HEIGHT_M
    root_pos = np.asarray(pos_m, dtype=np.float64) + np.array([0.0, 0.0, pelvis_height_m(shape)])
    bodies: dict[str, mujoco.MjsBody] = {}
    for name in skeleton.SMPLH_JOINTS:
        parent, off = offsets[name]
        if parent is None:
            b = spec.worldbody.add_body(
                name=prefix + name, pos=root_pos, quat=[np.cos(yaw_rad / 2), 0, 0, np.sin(yaw_rad / 2)]
            )
            b.add_freejoint(name=prefix + name + "_free")
        else:
            b = bodies[parent].add_body(name=prefix + name, pos=off)
            b.add_joint(name=prefix + name + "_ball", type=mujoco.mjtJoint.mjJNT_BALL, damping=1.0)
        b.explicitinertial = True  # driven kinematically: nominal inertia, leaves (feet) need one too
        b.mass, b.inertia = 0.1, [1e-4, 1e-4, 1e-4]
        bodies[name] = b
    _flesh(bodies, offsets, s * shape.arm_scale, s, prefix)
    return bodies["pelvis"]


def _capsule(body: mujoco.MjsBody, name: str, a: np.ndarray, b: np.ndarray, radius: float, rgba) -> None:
    body.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        fromto=np.concatenate([a, b]),
        size=[radius, 0, 0],
        rgba=list(rgba),
        contype=0,
        conaffinity=0,
        group=1,
    )


def _flesh(bodies, offsets, s_hand: float, s: float, prefix: str) -> None:
    """Capsules from each joint to its child (limb segments), ellipsoids for torso and head."""
    children: dict[str, list[str]] = {}
    for name, (parent, _) in offsets.items():
        if parent:
            children.setdefault(parent, []).append(name)
    radius = {"hip": 0.075, "knee": 0.055, "ankle": 0.04, "shoulder": 0.05, "elbow": 0.04, "collar": 0.05}
    for name, kids in children.items():
        for kid in kids:
            off = offsets[kid][1]
            if name in ("pelvis", "spine1", "spine2", "spine3") or name.endswith("wrist"):
                continue
            is_finger = any(f in name for f in ("index", "middle", "ring", "pinky", "thumb"))
            r = 0.0085 * s_hand if is_finger else radius.get(name.split("_")[-1], 0.04) * s
            rgba = (
                SKIN_RGBA
                if is_finger or name.endswith(("elbow",))
                else TROUSERS_RGBA
                if name.endswith(("hip", "knee", "ankle"))
                else SHIRT_RGBA
            )
            _capsule(bodies[name], f"{prefix}{name}_to_{kid}", np.zeros(3), off, r, rgba)
        if any(f in name for f in ("index3", "middle3", "ring3", "pinky3", "thumb3")):
            tip = offsets[name][1] * 0.8
            _capsule(bodies[name], f"{prefix}{name}_tip", np.zeros(3), tip, 0.008 * s_hand, SKIN_RGBA)
    E = mujoco.mjtGeom.mjGEOM_ELLIPSOID
    for name, size, pos, rgba in (
        ("pelvis", (0.09, 0.16, 0.09), (0.0, 0.0, 0.0), TROUSERS_RGBA),
        ("spine1", (0.095, 0.145, 0.11), (0.0, 0.0, 0.04), SHIRT_RGBA),
        ("spine2", (0.1, 0.15, 0.14), (0.0, 0.0, 0.05), SHIRT_RGBA),
        ("spine3", (0.1, 0.17, 0.12), (0.0, 0.0, 0.12), SHIRT_RGBA),
        ("neck", (0.05, 0.05, 0.06), (0.0, 0.0, 0.03), SKIN_RGBA),
        ("head", (0.095, 0.08, 0.115), (0.0, 0.0, 0.065), SKIN_RGBA),
    ):
        bodies[name].add_geom(
            name=f"{prefix}{name}_flesh",
            type=E,
            size=np.array(size) * s,
            pos=np.array(pos) * s,
            rgba=list(rgba),
            contype=0,
            conaffinity=0,
            group=1,
        )
    for side, sign in (("left", 1.0), ("right", -1.0)):
        bodies[f"{side}_wrist"].add_geom(
            name=f"{prefix}{side}_palm",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=np.array([0.042, 0.045, 0.013]) * s_hand,
            pos=np.array([0.0, sign * 0.045, 0.0]) * s_hand,
            rgba=list(SKIN_RGBA),
            contype=0,
            conaffinity=0,
            group=1,
        )
