"""The reference plan l_0 … l_N of one human demo (OKAMI stage 1's output, stage 2's input).

A plan is a directory::

    plan.json     format, version, demo (path, sha256, fps, n_frames, task), objects, keyframes, steps
    arrays.npz    per step i: step{i}_target_cloud_start / _end, step{i}_reference_cloud_start / _end
                  (N, 3) world frame, metres; step{i}_target_static_start / step{i}_reference_static_start,
                  the part of the start cloud that never moves in the demo (an articulated object's
                  body without its drawer; the whole cloud for an object moved as a whole); step{i}_joints_T_world (n,
                  52, 4, 4) and
                  step{i}_hand_keypoints (n, 2, 21, 3), the cleaned human motion over the step's
                  frames; plus hand_speed_m_s (T, 2) and object_speed_m_s (T, n_objects)
    speed.png, keyframes.png   figures written by ``okami-plan``

Each ``steps`` entry of plan.json carries ``start_frame``, ``end_frame`` (inclusive), ``segment_type``
(reach / manipulation / release), ``moving_arm`` (left / right / both), ``target_object``,
``reference_object`` (null when none) and ``relation`` (contact / non-contact / null). A step in which the two
hands do different things at once (one holds a bag open while the other reaches for the chips) also carries
``arm_roles``: per arm its own ``segment_type``, ``target_object``, ``reference_object`` and ``relation``, with
that arm's clouds in arrays.npz as step{i}_<arm>_<cloud> (the cloud names of :data:`ROLE_ARRAYS`).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

PLAN_FORMAT: str = "okami-plan"
PLAN_VERSION: int = 1
SEGMENT_TYPES: tuple[str, ...] = ("reach", "manipulation", "release")
ARMS: tuple[str, ...] = ("left", "right", "both")
STEP_ARRAYS: tuple[str, ...] = (
    "target_cloud_start",
    "target_cloud_end",
    "reference_cloud_start",
    "reference_cloud_end",
    "target_static_start",
    "reference_static_start",
    "joints_T_world",
    "hand_keypoints",
)
ROLE_ARRAYS: tuple[str, ...] = STEP_ARRAYS[:6]
"""The clouds an arm role carries, stored as ``<arm>_<name>`` among its step's arrays."""


class PlanError(ValueError):
    """A plan directory that cannot be read; the message names the file and the field."""


@dataclass
class ArmRole:
    """What one arm does in a step whose two hands act differently: its segment, the object it acts on and
    the object that one ends related to (as a one-arm step's fields)."""

    segment_type: str
    target_object: str
    reference_object: str | None = None
    relation: str | None = None

    def __post_init__(self) -> None:
        if self.segment_type not in SEGMENT_TYPES:
            raise ValueError(f"segment_type must be one of {SEGMENT_TYPES}, got {self.segment_type!r}")


@dataclass
class PlanStep:
    """One step l_i: frames ``start_frame``…``end_frame`` (inclusive) of the demo."""

    start_frame: int
    end_frame: int
    segment_type: str
    moving_arm: str
    target_object: str
    reference_object: str | None = None
    relation: str | None = None
    arrays: dict[str, np.ndarray] = field(default_factory=dict, repr=False)
    arm_roles: dict[str, ArmRole] = field(default_factory=dict)
    """Empty unless the two hands act differently in the step (``moving_arm`` 'both'): then each arm's role."""

    def __post_init__(self) -> None:
        if self.arm_roles and (self.moving_arm != "both" or set(self.arm_roles) != {"left", "right"}):
            raise ValueError(f"arm_roles need moving_arm 'both' and one role per arm, got {sorted(self.arm_roles)}")
        if self.segment_type not in SEGMENT_TYPES:
            raise ValueError(f"segment_type must be one of {SEGMENT_TYPES}, got {self.segment_type!r}")
        if self.moving_arm not in ARMS:
            raise ValueError(f"moving_arm must be one of {ARMS}, got {self.moving_arm!r}")
        if not 0 <= self.start_frame <= self.end_frame:
            raise ValueError(f"bad frame interval {self.start_frame}..{self.end_frame}")

    @property
    def n_frames(self) -> int:
        return self.end_frame - self.start_frame + 1

    def role(self, side: str) -> ArmRole:
        """What arm ``side`` does in this step: its own role where the hands differ, else the step's."""
        return self.arm_roles.get(side) or ArmRole(
            self.segment_type, self.target_object, self.reference_object, self.relation
        )

    def summary(self) -> dict[str, Any]:
        d = asdict(self)
        d.pop("arrays")
        if not self.arm_roles:
            d.pop("arm_roles")
        return d


@dataclass
class Plan:
    steps: list[PlanStep]
    demo: dict[str, Any]  # path, sha256, fps, n_frames, task
    objects: dict[str, dict[str, Any]]  # name → {"id", "relevant", "why"}
    info: dict[str, Any] = field(default_factory=dict)  # config, timings, identifier
    arrays: dict[str, np.ndarray] = field(default_factory=dict, repr=False)

    @property
    def keyframes(self) -> list[int]:
        """The first frame of every step."""
        return [s.start_frame for s in self.steps]

    @property
    def task_relevant_objects(self) -> list[str]:
        return [n for n, o in self.objects.items() if o.get("relevant")]

    def to_json(self) -> dict[str, Any]:
        return {
            "format": PLAN_FORMAT,
            "version": PLAN_VERSION,
            "demo": self.demo,
            "objects": self.objects,
            "keyframes": self.keyframes,
            "steps": [s.summary() for s in self.steps],
            "info": self.info,
        }


def save_plan(plan: Plan, out_dir: str | Path) -> Path:
    """Write ``plan`` to ``out_dir`` (plan.json + arrays.npz); written to temporary names, then renamed."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    arrays = dict(plan.arrays)
    for i, s in enumerate(plan.steps):
        arrays.update({f"step{i}_{k}": v for k, v in s.arrays.items()})
    tmp = out / "arrays.partial.npz"
    np.savez_compressed(tmp, **arrays)  # type: ignore[arg-type]  # numpy 2.2 stubs type **kwds as allow_pickle
    tmp.replace(out / "arrays.npz")
    tmp = out / "plan.json.partial"
    tmp.write_text(json.dumps(plan.to_json(), indent=2))
    tmp.replace(out / "plan.json")
    return out


def load_plan(plan_dir: str | Path) -> Plan:
    """Read a plan directory written by :func:`save_plan`. Raises :class:`PlanError` naming what is wrong."""
    d = Path(plan_dir)
    pj = d / "plan.json"
    if not pj.is_file():
        raise PlanError(f"{d}: no plan.json (is this a plan directory written by okami-plan?)")
    try:
        doc = json.loads(pj.read_text())
    except json.JSONDecodeError as e:
        raise PlanError(f"{pj}: not valid JSON ({e})") from e
    if not isinstance(doc, dict):
        raise PlanError(
            f"{pj}: expected a JSON object with format, version, demo, objects, steps; got a {type(doc).__name__}"
        )
    if doc.get("format") != PLAN_FORMAT:
        raise PlanError(f"{pj}: format {doc.get('format')!r}; expected {PLAN_FORMAT!r}")
    if doc.get("version") != PLAN_VERSION:
        raise PlanError(
            f"{pj}: plan version {doc.get('version')!r}; this okami reads version {PLAN_VERSION} (re-run okami-plan)"
        )
    demo = _check_demo(doc.get("demo"), pj)
    objects = doc.get("objects")
    if not isinstance(objects, dict):
        raise PlanError(
            f"{pj}: 'objects' must be an object {{name: {{id, relevant, why}}}}, got {type(objects).__name__}"
        )
    raw_steps = doc.get("steps")
    if not isinstance(raw_steps, list) or not raw_steps:
        raise PlanError(f"{pj}: 'steps' must be a non-empty list, got {raw_steps!r:.60}")
    npz = d / "arrays.npz"
    if not npz.is_file():
        raise PlanError(f"{d}: no arrays.npz beside plan.json")
    try:
        with np.load(npz) as z:
            arrays = {k: z[k] for k in z.files}
    except (OSError, ValueError) as e:
        raise PlanError(f"{npz}: not a readable npz archive ({e})") from e
    steps = []
    for i, s in enumerate(raw_steps):
        try:
            step = PlanStep(
                **{k: s[k] for k in ("start_frame", "end_frame", "segment_type", "moving_arm", "target_object")},
                reference_object=s.get("reference_object"),
                relation=s.get("relation"),
                arm_roles={side: ArmRole(**r) for side, r in (s.get("arm_roles") or {}).items()},
            )
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise PlanError(f"{pj}: steps[{i}] is malformed: {e!r}") from e
        names = list(STEP_ARRAYS) + [f"{side}_{k}" for side in step.arm_roles for k in ROLE_ARRAYS]
        step.arrays = {k: arrays.pop(f"step{i}_{k}") for k in names if f"step{i}_{k}" in arrays}
        _check_step_arrays(step, i, npz)
        steps.append(step)
    return Plan(steps=steps, demo=demo, objects=objects, info=doc.get("info", {}), arrays=arrays)


DEMO_FIELDS: dict[str, tuple[int, ...] | None] = {
    "fps": None,
    "n_frames": None,
    "K": (3, 3),
    "T_world_camera": (4, 4),
    "image_size_px": (2,),
}
"""The fields of a plan's ``demo`` record the expert reads, with their array shapes (None: a positive number)."""


def _check_demo(demo: Any, pj: Path) -> dict[str, Any]:
    if not isinstance(demo, dict):
        raise PlanError(f"{pj}: 'demo' must be an object with {sorted(DEMO_FIELDS)}, got {type(demo).__name__}")
    for k, shape in DEMO_FIELDS.items():
        if k not in demo:
            raise PlanError(f"{pj}: demo.{k} is missing (re-run okami-plan)")
        try:
            v = np.asarray(demo[k], dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise PlanError(f"{pj}: demo.{k} is not numeric ({e})") from e
        if (
            (shape is None and (v.shape != () or not v > 0))
            or (shape is not None and v.shape != shape)
            or not np.all(np.isfinite(v))
        ):
            raise PlanError(
                f"{pj}: demo.{k} = {demo[k]!r:.60}; expected "
                f"{'a positive number' if shape is None else f'a finite array of shape {shape}'}"
            )
    return demo


def _check_step_arrays(step: PlanStep, i: int, npz: Path) -> None:
    """Every array the expert reads: present, finite, of its shape (motion: one entry per frame of the step)."""
    n = step.n_frames
    need = {
        "joints_T_world": (n, 52, 4, 4),
        "hand_keypoints": (n, 2, 21, 3),
        "target_cloud_start": (-1, 3),
        "target_cloud_end": (-1, 3),
    }
    if step.reference_object:
        need["reference_cloud_start"] = (-1, 3)
    for side, role in step.arm_roles.items():
        need[f"{side}_target_cloud_start"] = need[f"{side}_target_cloud_end"] = (-1, 3)
        if role.reference_object:
            need[f"{side}_reference_cloud_start"] = (-1, 3)
    for k in ("target_static_start", "reference_static_start", "reference_cloud_end"):
        for key in [k] + [f"{side}_{k}" for side in step.arm_roles]:
            if key in step.arrays:
                need.setdefault(key, (-1, 3))
    for k, shape in need.items():
        if k not in step.arrays:
            raise PlanError(
                f"{npz}: step{i}_{k} is missing; expected shape {tuple('N' if x < 0 else x for x in shape)}"
            )
        a = step.arrays[k]
        if a.ndim != len(shape) or any(x >= 0 and x != y for x, y in zip(shape, a.shape, strict=True)):
            raise PlanError(
                f"{npz}: step{i}_{k} has shape {a.shape}; expected {tuple('N' if x < 0 else x for x in shape)}"
            )
        if not np.issubdtype(a.dtype, np.floating) or not np.all(np.isfinite(a)):
            raise PlanError(f"{npz}: step{i}_{k} must be finite floats (dtype {a.dtype})")


MIRROR = np.diag([1.0, -1.0, 1.0])
"""Reflection of the world about its xz plane (y → -y): the robot stands on y = 0, facing +x."""


def mirror_plan(plan: Plan) -> Plan:
    """The plan of the mirror-image demo: left and right swapped, every position reflected (y → -y),
    every rotation conjugated (R → M R M, still a rotation). The expert uses it when the demo's arm
    cannot reach a test layout on the other side (a drawer to the left, demonstrated with the right hand)."""
    from okami_envs.human import skeleton

    J = skeleton.SMPLH_JOINTS
    swap = [J.index(n.replace("left", "@").replace("right", "left").replace("@", "right")) for n in J]
    arm_swap = {"left": "right", "right": "left", "both": "both"}
    steps = []
    for s in plan.steps:
        m = PlanStep(
            s.start_frame,
            s.end_frame,
            s.segment_type,
            arm_swap[s.moving_arm],
            s.target_object,
            s.reference_object,
            s.relation,
            arm_roles={arm_swap[side]: r for side, r in s.arm_roles.items()},
        )
        for k, v in s.arrays.items():
            side = k.split("_", 1)[0]
            if side in ("left", "right"):  # an arm's clouds go with its role to the other arm
                k = f"{arm_swap[side]}_{k.split('_', 1)[1]}"
            v = np.asarray(v, dtype=np.float64)
            if k == "joints_T_world":
                v = v[:, swap].copy()
                v[..., :3, 3] = v[..., :3, 3] @ MIRROR
                v[..., :3, :3] = MIRROR @ v[..., :3, :3] @ MIRROR
            elif k == "hand_keypoints":
                v = v[:, ::-1] @ MIRROR
            else:  # clouds
                v = v @ MIRROR
            m.arrays[k] = v.astype(np.float32)
        steps.append(m)
    demo = dict(plan.demo)
    if "T_world_camera" in demo:
        T = np.asarray(demo["T_world_camera"], dtype=np.float64)
        Tm = np.eye(4)
        Tm[:3, 3] = MIRROR @ T[:3, 3]
        Tm[:3, :3] = MIRROR @ T[:3, :3] @ np.diag([-1.0, 1.0, 1.0])  # a mirrored camera, re-handed (x flips)
        demo["T_world_camera"] = Tm.tolist()
    info = dict(plan.info, mirrored=not plan.info.get("mirrored", False))
    return Plan(steps=steps, demo=demo, objects=plan.objects, info=info, arrays=plan.arrays)


def plan_hash(plan: Plan) -> str:
    """SHA-256 of what a plan tells the expert (its steps, objects, demo fields and arrays), not of where
    the demo lay or how long planning took: equal for the same plan saved, loaded or made again."""
    import hashlib

    h = hashlib.sha256()
    doc = plan.to_json()
    doc["demo"] = {k: v for k, v in doc["demo"].items() if k != "path"}
    doc.pop("info", None)
    h.update(json.dumps(doc, sort_keys=True, default=_json_default).encode())
    arrays = dict(plan.arrays)
    for i, s in enumerate(plan.steps):
        arrays.update({f"step{i}_{k}": v for k, v in s.arrays.items()})
    for k in sorted(arrays):
        a = np.ascontiguousarray(arrays[k])
        h.update(f"{k}:{a.dtype.str}:{a.shape}".encode())
        h.update(a.tobytes())
    return h.hexdigest()


def _json_default(x: Any) -> Any:
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    return str(x)
