"""The OKAMI expert: a reference plan replayed in an Okami env by object-aware retargeting, and the ORION
baseline as the OKAMI paper adapted it.

Per plan step, at its start:

1. localise the step's anchor object (:mod:`okami_expert.localization`): the target for a reach, a
   push, a release or a carry with no new relation (target-only warp); the reference when the step
   brings the target into a relation with it (reference-based warp);
2. retarget the step's human motion (:mod:`okami_expert.retarget`): the human's palm, upper-arm and
   forearm poses, relative to the torso and scaled to the robot's arms → robot joint angles with pink:
   the arm posture along the step;
3. warp the human's palm path (world frame: the robot stands where the person stood; mapped onto the
   robot's palm, :func:`~okami_expert.grasp.robot_palm_offset`) with :mod:`okami_expert.warping` to
   start at the robot's palm and end where the object's motion takes the demo's end pose. (Warping
   the scaled, torso-relative path instead turned a person's forward lean into a different approach
   direction: the hand came at the bottle from beyond it and knocked it over.)
4. replay it at the control rate with the human's timing: per control step, pink IK on the warped
   palm pose (position 1.0, rotation 0.08) with the retargeted angles as the posture, joint steps
   capped at ``max_joint_speed_rad_s`` (default: the env's own cap, ``okami_envs.robot.ARM_MAX_SPEED_RAD_S``); the
   hands follow the human's finger keypoints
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
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation, Slerp

from okami_envs import robot as gr1
from okami_envs.geometry import horizontal_unit
from okami_envs.human import skeleton
from okami_envs.robot import SIDES
from okami_envs.rollout import Status
from okami_expert.arm_ik import ArmIK, ArmTargets
from okami_expert.articulation import Hinge, fit_hinge
from okami_expert.grasp import (
    bearing_point,
    fits_in_hand,
    grasp_along_m,
    grasp_palm_offset,
    hook_palm_offset,
    robot_palm_offset,
)
from okami_expert.hand_retarget import (
    THUMB_BEND_RULES,
    hand_frame,
    in_step_closing,
    inspire_closures,
    level_grip,
    only_opening,
    open_hand_closures,
    opposed_thumb,
)
from okami_expert.kinematics import ArmKinematics, distal_in_palm, opposition_in_palm
from okami_expert.localization import LOCALISATIONS, MIN_POINTS, NotVisible, make_localiser
from okami_expert.methods import METHODS, RetargetingMethod
from okami_expert.plan import ROLE_ARRAYS, Plan, PlanStep, mirror_plan
from okami_expert.registration import crest_centre, least_turn_across, long_axis, vertical_axis
from okami_expert.retarget import human_arm_targets
from okami_expert.scene_segmentation import ObjectSegmenter
from okami_expert.sim_env import SimEnv
from okami_expert.warping import HINGE_FOLLOWS, WARP_BY, path_warp_weights, warp_trajectory, warp_weights

UNREACHABLE_M: float = 0.07
"""A warped end pose the IK misses by more than this is unreachable."""
CLOSE_WHEN_WITHIN_M: float = 0.008
"""The fingers close only while the palm is this close to the step's final pose; at the step's end the
robot waits (up to ``MAX_WAIT_STEPS``) for its palm to arrive and its fingers to close."""
MAX_WAIT_STEPS: int = 40
STALLED_STEPS: int = 5
STALLED_M: float = 0.001
"""A palm waiting at a step's end that came no closer than this (metres) over ``STALLED_STEPS`` control
steps is as close as it gets — held off by what it touches (a soft toy, the table under it) — and its
fingers close there rather than never."""
MAX_CLOSE_PER_STEP: float = 0.04
"""Closure rises at most this much per control step (closed in 1.25 s): fingers that wrap slowly press the
light bottle against the palm; at 0.1 per step the first finger to touch it tipped it over in most layouts."""
RELEASE_OPEN_PER_STEP: float = 0.04
"""Closure falls at most this much per control step while a hand lets go of an object it carried (any
other hand opens at once): fingers snapping open fling a light toy pinched between thumb and index off the
basket (``benchmarks/expert_options.py --option release_open_per_step``)."""
RELEASE_LAG: float = 0.1
"""With ``release_opens_first``, a hand letting go of what it carried holds its palm where it is while any
of its joints is more than this more closed than the demo's at that point of the step (closure, 0–1)."""
MOVE_CLOSED_M: float = 0.05
"""A step whose hand closes and then travels this far (palm path, metres) closes where the demo did."""
MIDDLE_SHARE: float = 0.4
"""A hand closes on an elongated object across its middle when the point it holds things at
(:func:`~okami_expert.grasp.grasp_along_m`), projected on the object's long axis, lies within this share
of the object's length of its centre (:meth:`OkamiExpert._middle_grasp`)."""
ACROSS_SKEW_DEG: float = 15.0
"""A hand closing across the middle of an elongated object it wraps keeps the person's angle to the object's
long axis where that is within this of square (degrees), and else turns only to this of square
(:meth:`OkamiExpert._middle_grasp`): a turn all the way to square on a noisy long axis swings the hand
further than the grip needs (``benchmarks/expert_options.py --option across_skew_deg``)."""
HELD_CLOSURE: float = 0.5
"""A manipulation step whose hand starts this closed (mean finger closure) carries its target."""
IK_TOL_M: float = 0.001
"""Per control step, pink iterates twice, or once when that brings the palm within this of its target
(holding still, following a slow stretch): IK ≤ 1 ms per step on average."""
SETTLE_FRACTION: float = 0.35
"""The warp is complete this share of a step before its end, so a final approach follows the demo's
motion relative to the object (a start offset still fading out would sweep the hand into the bottle)."""


def check_release_open_per_step(value: float) -> float:
    """``release_open_per_step`` (closure per control step) if it is in (0, 1]; ValueError naming it otherwise."""
    if not 0.0 < value <= 1.0:
        raise ValueError(f"release_open_per_step must be in (0, 1], got {value}")
    return float(value)


def check_across_skew_deg(value: float) -> float:
    """``across_skew_deg`` (degrees) if it is in [0, 90); ValueError naming it otherwise."""
    if not 0.0 <= value < 90.0:
        raise ValueError(f"across_skew_deg must be in [0, 90), got {value}")
    return float(value)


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
    waited: int = 0
    ik_err_m: list[float] = field(default_factory=list)
    close_k: int = -1
    """The sample at which the fingers may close: the step's last, or where a hand closes mid-step and
    then moves closed (:func:`closing_sample`)."""
    nearest_m: list[float] = field(default_factory=list)
    """While waiting at the step's end: the palm's distance to the closing pose, step by step."""
    open_per_step: float = 1.0
    """The most the closures fall per control step."""
    wraps: tuple[str, ...] = ()
    """The hands that close on an object they wrap whole (a bag lying on the table, a bottle)."""
    opens_first: tuple[str, ...] = ()
    """The hands letting go whose palms hold still while their fingers lag the demo's opening
    (:data:`RELEASE_LAG`), sharing the ``MAX_WAIT_STEPS`` wait with the step's end."""

    def __post_init__(self) -> None:
        if self.close_k < 0:
            self.close_k = closing_sample(self.palm, self.closures, self.sides)


def closing_sample(palm: dict[str, np.ndarray], closures: np.ndarray, sides: tuple[str, ...]) -> int:
    """Where in a step (sample index) its fingers close: the first sample at which a hand is within 0.05 of
    its fullest closure, if it closes by more than 0.3 and its palm then travels more than
    ``MOVE_CLOSED_M`` (a hook that pulls, a hand closed on a handle that slides); else the last sample (a
    grasp closes at the end of its reach)."""
    n = len(closures)
    for s in sides:
        c = closures[:, gr1.HAND_CLOSURE_SLICES[s]][:, :4].mean(axis=1)  # the four fingers
        if c.max() - c[0] <= 0.3:
            continue
        k = int(np.argmax(c >= c.max() - 0.05))
        p = palm[s][k:, :3, 3]
        if float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) > MOVE_CLOSED_M:
            return k
    return n - 1


def pulls(T_world_palm: np.ndarray) -> bool:
    """Whether a (n, 4, 4) palm path (columns: fingers, palm normal, lateral) moves against the way its palm
    faces, summed over its steps: a hand drawing something after it, which it must hold to move (Bagging's
    demos: 12–15 cm of a 16–17 cm lift of the flap); a push moves with it (a lid pressed shut: +15 cm)."""
    P = np.asarray(T_world_palm, dtype=np.float64)
    step_m = np.diff(P[:, :3, 3], axis=0)
    return bool(np.einsum("ij,ij->", step_m, P[:-1, :3, 1]) < 0.0)


def _hand_poses(
    kps: np.ndarray, side: str, offset_m: np.ndarray | None = None, centre: np.ndarray | None = None
) -> np.ndarray:
    """(n, 4, 4) world poses of a human hand from (n, 21, 3) keypoints: the hand frame
    (:func:`~okami_expert.hand_retarget.hand_frame`) at the palm centre (or ``centre`` (n, 3)), moved by
    ``offset_m`` in the hand frame."""
    R, c = hand_frame(kps, side)
    out = np.tile(np.eye(4), (len(kps), 1, 1))
    out[:, :3, :3] = R
    out[:, :3, 3] = (c if centre is None else centre) + (0.0 if offset_m is None else R @ offset_m)
    return out


def _mean_closure(kp: np.ndarray, side: str, open_closures: np.ndarray | None = None) -> float:
    """Mean finger closure (four fingers, 0 open … 1 closed) of (21, 3) keypoints of the ``side`` hand,
    calibrated to the demo's open hand (``open_closures``, (6,))."""
    return float(np.mean(inspire_closures(kp, side, open_closures)[:4]))


def _starts_closed(kps: np.ndarray, side: str, open_closures: np.ndarray | None = None) -> bool:
    """Whether the ``side`` hand of a step's (n, 2, 21, 3) keypoints starts closed (holding something):
    its mean (calibrated) finger closure in the first frame exceeds ``HELD_CLOSURE``."""
    return _mean_closure(kps[0, skeleton.HANDS.index(side)], side, open_closures) > HELD_CLOSURE


def demo_open_closures(plan: Plan) -> dict[str, np.ndarray]:
    """Each hand's open-hand closures (6,) over the whole demo (all steps' keypoints), to calibrate by."""
    kps = np.concatenate([s.arrays["hand_keypoints"] for s in plan.steps]).astype(np.float64)
    return {side: open_hand_closures(kps[:, skeleton.HANDS.index(side)], side) for side in skeleton.HANDS}


REFIT_SHARE: float = 0.85
"""A hinged object registered again at a later step keeps its earlier pose and turn when the new fit
scores under this share of the earlier one: the hand that is about to take the part now hides it (under
vision a laptop's re-fit fell from 0.99 to 0.67 and put the closing pose 23 cm off)."""

OCCLUDED_SHARE: float = 0.7
"""An object (not hinged) localised again at a later step keeps its earlier ``T_Δ``, and the view it was
found from, when it now shows under this share of that view's points: the robot's own hand is between
it and the camera. Under vision the right hand over the chips at Bagging's grasp left 62% of their
points on dev layout 11 and 25% on held-out layout 6008 (replayed to trace its miss), and their re-fits
turned them 21° and 72°."""

STATIC_REGISTER_SHARE: float = 0.5
"""An object is registered by its static part alone when that is at least this share of its cloud (a
cabinet without its drawer); a smaller static part (a laptop's base under its open lid) would slide
over the parts that moved."""


def plan_hinges(plan: Plan, open_closures: dict[str, np.ndarray]) -> dict[str, Hinge]:
    """The hinged parts the plan's hands turn, by object: from the first step in which a hand holds
    (closure above ``HELD_CLOSURE``) a part of a target too wide to wrap
    (:func:`~okami_expert.grasp.fits_in_hand`), over the following steps on the same target that the hand
    starts still holding (the planner may cut a swing in two), the hinge its bearing point's path is an
    arc about (:func:`~okami_expert.articulation.fit_hinge`). ``open_closures``: per side, as
    :func:`demo_open_closures`."""
    out: dict[str, Hinge] = {}
    steps = plan.steps
    for i, step in enumerate(steps):
        name, cloud = step.target_object, step.arrays["target_cloud_start"]
        if name in out or len(cloud) < MIN_POINTS or fits_in_hand(cloud):
            continue
        for s in SIDES if step.moving_arm == "both" else (step.moving_arm,):
            j = skeleton.HANDS.index(s)
            span: list[tuple[int, int]] = []
            pts, held = [], []
            for k in range(i, len(steps)):
                kps = steps[k].arrays["hand_keypoints"][:, j].astype(np.float64)
                h = inspire_closures(kps, s, open_closures[s])[:, :4].mean(axis=1) > HELD_CLOSURE
                if k > i and (steps[k].target_object != name or not h[0]):
                    break
                span.append((k, len(kps)))
                pts.append(bearing_point(kps))
                held.append(h)
            hinge = fit_hinge(np.concatenate(pts), np.concatenate(held), span)
            if hinge is not None:
                out[name] = hinge
                break
    return out


def localisation_cloud(step: PlanStep, role: str) -> np.ndarray:
    """The plan's cloud of a step's ``role`` ('target' or 'reference') object at the step's start that the
    object is localised with: its static part, so that a drawer opened more or less than in the demo
    does not shift its cabinet (the whole start cloud when the static part is too small to register
    alone, :data:`STATIC_REGISTER_SHARE`)."""
    whole = step.arrays[f"{role}_cloud_start"]
    static = step.arrays.get(f"{role}_static_start")
    if static is None or len(static) < max(MIN_POINTS, STATIC_REGISTER_SHARE * len(whole)):
        return whole
    return static


def hinged_parts(step: PlanStep, role: str) -> tuple[np.ndarray, np.ndarray]:
    """The plan's cloud of a step's ``role`` object at the step's start split into the points that never
    moved in the demo and the rest (a laptop's base and its lid), world frame, m."""
    whole = step.arrays[f"{role}_cloud_start"].astype(np.float64)
    static = step.arrays.get(f"{role}_static_start")
    if static is None or len(static) == 0:
        return np.zeros((0, 3)), whole
    still = cKDTree(static.astype(np.float64)).query(whole, k=1)[0] < 1e-6
    return whole[still], whole[~still]


def _resample_poses(X: np.ndarray, at: np.ndarray) -> np.ndarray:
    """(len(at), 4, 4) poses of the (N, 4, 4) path ``X`` at fractional frame indices ``at`` (positions
    interpolated, rotations slerped)."""
    N = X.shape[0]
    if N == 1:
        return np.repeat(X, len(at), axis=0)
    out = np.tile(np.eye(4), (len(at), 1, 1))
    for k in range(3):
        out[:, k, 3] = np.interp(at, np.arange(N), X[:, k, 3])
    out[:, :3, :3] = Slerp(np.arange(N), Rotation.from_matrix(X[:, :3, :3]))(at).as_matrix()
    return out


def _resample(a: np.ndarray, at: np.ndarray) -> np.ndarray:
    """``a`` (N, …) linearly interpolated at fractional frame indices ``at``."""
    N = a.shape[0]
    flat = a.reshape(N, -1)
    return np.stack([np.interp(at, np.arange(N), flat[:, j]) for j in range(flat.shape[1])], axis=1).reshape(
        (len(at),) + a.shape[1:]
    )


def control_samples(
    n_frames: int,
    fps: float,
    control_hz: float,
    q_path: np.ndarray | None = None,
    max_speed_rad_s: np.ndarray | None = None,
    speed: float = 1.0,
) -> np.ndarray:
    """The fractional demo-frame index of each control step of a step's replay: the human's timing
    (``speed`` > 1 faster), slowed where the joint path ``q_path`` (n_frames, 14) would outrun the
    robot's joint speed limits ``max_speed_rad_s`` (14,) — each frame interval takes at least as long as
    its largest joint move needs."""
    dt_human_s = 1.0 / (fps * speed)
    extra_s = 0.0
    t_s = np.arange(n_frames) * dt_human_s
    if q_path is not None and max_speed_rad_s is not None and n_frames > 1:
        need_s = (np.abs(np.diff(q_path, axis=0)) / max_speed_rad_s).max(axis=1)
        dt_s = np.maximum(dt_human_s, need_s)
        extra_s = float(np.sum(dt_s - dt_human_s))
        t_s = np.concatenate([[0.0], np.cumsum(dt_s)])
    m = max(1, int(round((n_frames * dt_human_s + extra_s) * control_hz)))
    return np.interp(np.linspace(0.0, t_s[-1], m), t_s, np.arange(n_frames, dtype=np.float64))


class OkamiExpert:
    """Scripted expert from a plan, an :class:`okami_envs.rollout.Policy`. ``env``: an Okami env (wrapped or
    not), whose privileged state it reads (:class:`~okami_expert.sim_env.SimEnv`); ``localisation``: how
    objects are found, one of :data:`~okami_expert.localization.LOCALISATIONS` (``vision``: the head
    camera's RGB-D and the robot's model only; ``oracle-masks``: plus the renderer's segmentation;
    ``ground-truth``: the simulator's object state), ``segmenter``: the object segmenter of ``vision``
    (default: clusters matched by appearance); ``speed``: >1 replays faster than the human; ``mirror``:
    serve a layout the demo's arm cannot with the mirror-image plan (False: the paper's protocol);
    ``thumb_bend``: the thumb's bend while a hand wraps an object, one of
    :data:`~okami_expert.hand_retarget.THUMB_BEND_RULES`; ``release_open_per_step``: how fast (closure per
    control step) a hand opens to let go of what it carried; ``release_only_opens``: that hand's joints
    never close again on the way (the demo's thumb bend rises as the person's hand opens);
    ``release_opens_first``: that hand's palm waits for its fingers to open (within ``RELEASE_LAG`` of the
    demo's) before it moves on along the demo's path (the person's fingers open faster than the gentle
    rate: a palm lifting while they still close takes the object along); ``warp_by``: one of
    :data:`WARP_BY`, what the warp from the hand's start to the object's end advances with;
    ``across_skew_deg``: how far off square across an elongated object's long axis a hand wrapping its
    middle may close, degrees (:data:`ACROSS_SKEW_DEG`; 0: square across it); ``level_grip``: a hand wrapping
    an object whole closes every finger in its grip as far as the most closed one
    (:func:`~okami_expert.hand_retarget.level_grip`); ``hinge_follows``: one of :data:`HINGE_FOLLOWS`, what a
    hand holding a hinged part and drawing it after it (:func:`pulls`) follows while it swings it;
    ``close_in_step``: a hand closing on an object it wraps whole moves every joint the same share of its
    way to the grip each control step (:func:`~okami_expert.hand_retarget.in_step_closing`), not each joint
    at the gentle rate until it is there (``benchmarks/expert_options.py`` compares settings of each)."""

    def __init__(
        self,
        plan: Plan,
        env,
        localisation: str = "vision",
        method: str | RetargetingMethod = "okami",
        speed: float = 1.0,
        max_joint_speed_rad_s: float | np.ndarray | None = None,
        segmenter: ObjectSegmenter | None = None,
        mirror: bool = True,
        thumb_bend: str = "held",
        release_open_per_step: float = RELEASE_OPEN_PER_STEP,
        release_only_opens: bool = True,
        release_opens_first: bool = False,
        warp_by: str = "time",
        across_skew_deg: float = ACROSS_SKEW_DEG,
        level_grip: bool = True,
        hinge_follows: str = "part",
        close_in_step: bool = True,
    ) -> None:
        if localisation not in LOCALISATIONS:
            raise ValueError(f"localisation must be one of {LOCALISATIONS}, got {localisation!r}")
        if isinstance(method, str):
            if method not in METHODS:
                raise ValueError(f"method must be one of {sorted(METHODS)}, got {method!r}")
            method = METHODS[method]
        if not plan.steps:
            raise ValueError("the plan has no steps")
        if thumb_bend not in THUMB_BEND_RULES:
            raise ValueError(f"thumb_bend must be one of {THUMB_BEND_RULES}, got {thumb_bend!r}")
        self.plan, self.localisation, self.speed = plan, localisation, speed
        self.thumb_bend = thumb_bend
        self.release_open_per_step = check_release_open_per_step(release_open_per_step)
        self.release_only_opens = release_only_opens
        self.release_opens_first = release_opens_first
        if warp_by not in WARP_BY:
            raise ValueError(f"warp_by must be one of {WARP_BY}, got {warp_by!r}")
        self.warp_by = warp_by
        self.across_skew_deg = check_across_skew_deg(across_skew_deg)
        self.level_grip = level_grip
        if hinge_follows not in HINGE_FOLLOWS:
            raise ValueError(f"hinge_follows must be one of {HINGE_FOLLOWS}, got {hinge_follows!r}")
        self.hinge_follows = hinge_follows
        self.close_in_step = close_in_step
        self.segmenter = segmenter
        self.strategy: RetargetingMethod = method
        self.method: str = method.name
        # the demo, and (this project's addition, not the paper's) its mirror image for layouts on the other side
        self.plans = [plan, mirror_plan(plan)] if mirror else [plan]
        self._open_closures = [demo_open_closures(p) for p in self.plans]
        self._hinges = [plan_hinges(p, o) for p, o in zip(self.plans, self._open_closures, strict=True)]
        self.env: SimEnv = env.unwrapped
        self.kin = ArmKinematics.from_mujoco(self.env.model)
        self.distal_in_palm = {s: distal_in_palm(self.env.model, s, kin=self.kin) for s in SIDES}
        self.opposition_in_palm = {s: opposition_in_palm(self.env.model, s, kin=self.kin) for s in SIDES}
        self.ik = ArmIK(self.kin)
        self.control_hz = float(self.env.control_freq_hz)
        speed_rad_s = gr1.ARM_MAX_SPEED_RAD_S if max_joint_speed_rad_s is None else max_joint_speed_rad_s
        self.max_step_rad = np.broadcast_to(np.asarray(speed_rad_s, dtype=np.float64), (14,)) / self.control_hz
        spine = skeleton.SMPLH_JOINTS.index("spine3")
        self.torso_R0 = plan.steps[0].arrays["joints_T_world"][0, spine, :3, :3].astype(np.float64)
        self.ik_time_s = 0.0
        self.ik_calls = 0
        self.begin_time_s = 0.0
        """Seconds spent starting plan steps (localisation, body retargeting, warp, reach check), all episodes."""
        self.begin_calls = 0
        self.reset()

    # --- episode ---------------------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> None:
        """Start an episode (after ``env.reset``): the demo's plan, nothing localised yet. ``seed`` is unused
        (the expert is deterministic); it is there for :class:`okami_envs.rollout.Policy`."""
        self.plan = self.plans[0]
        self.chosen = False
        self.step_i = 0
        self.run: _StepRun | None = None
        self.status = Status.ACTING
        self.reason: str | None = None
        self.q_cmd: np.ndarray | None = None
        self.hand_cmd = np.zeros(12)
        self.localiser = self._localiser(self.plan)
        self.grasp_G: dict[str, np.ndarray] = {}
        self._deltas: dict[str, np.ndarray] = {}
        self._views: dict[str, np.ndarray] = {}
        """The cloud (world, m) each object's ``T_Δ`` in ``_deltas`` was found from, when not hinged."""
        self._turns: dict[str, tuple[float, float, float]] = {}
        """A hinged object's part's turn from the demo's (rad), the fit it was found with and the share of
        the demo's turn done at the step it was found in, as last localised."""
        self.log: list[dict[str, Any]] = []

    def _localiser(self, plan: Plan):
        return make_localiser(self.localisation, self.env, plan, self.segmenter)

    @property
    def hinges(self) -> dict[str, Hinge]:
        """The current plan's hinged parts by object (:func:`plan_hinges`)."""
        return self._hinges[0 if self.plan is self.plans[0] else 1]

    @property
    def open_closures(self) -> dict[str, np.ndarray]:
        """The current plan's open-hand closures per side (the demo's, or its mirror image's)."""
        return self._open_closures[0 if self.plan is self.plans[0] else 1]

    @property
    def done(self) -> bool:
        return self.status is not Status.ACTING

    @property
    def info(self) -> dict[str, Any]:
        return {
            "expert_step": self.step_i,
            "expert_done": self.done,
            "expert_reason": self.reason,
            "expert_mirrored": bool(self.plan.info.get("mirrored")),
            "expert_log": self.log,
        }

    def _choose(self) -> _StepRun:
        """The demo's arm, or the mirror-image plan's when the demo's cannot reach step 0 or the end of a
        later step anchored on an object that stands still until then (a push's end, beyond the reach:
        a cabinet on the left, demonstrated with the right hand). When neither reaches everything, the
        plan that gets further starts, and the episode ends at the step it cannot reach."""
        Localised = tuple[dict[str, np.ndarray], dict[str, tuple[float, float, float]]]
        tries: list[tuple[int, str, Plan, _StepRun | None, Localised]] = []
        for plan in self.plans:
            self.plan, self.localiser = plan, self._localiser(plan)
            self._deltas.clear()
            self._turns.clear()
            try:
                run = self._begin(0)
            except _Unreachable as e:
                tries.append((-1, str(e), plan, None, ({}, {})))
                continue
            found = (dict(self._deltas), dict(self._turns))
            blocked = self._first_unreachable_later_step()
            if blocked is None:
                return run
            tries.append((blocked[0], blocked[1], plan, run, found))
        _, _, plan, best, (deltas, turns) = max(tries, key=lambda t: t[0])
        if best is None:
            self.plan, self.localiser = self.plans[0], self._localiser(self.plans[0])
            raise _Unreachable(" / mirrored: ".join(t[1] for t in tries))
        self.plan, self.localiser, self._deltas, self._turns = plan, self._localiser(plan), deltas, turns
        return best

    def _first_unreachable_later_step(self) -> tuple[int, str] | None:
        """(index, reason) of the first step after 0 whose end, warped with its anchor object as localised
        now, the arm cannot reach — only steps the hand does not carry anything through (reaches, pushes,
        open-handed releases); None when all of those are reachable. (ORION keeps the palm's orientation,
        known only when a step starts: its reach is checked then.)"""
        if not self.strategy.checks_later_reach:
            return None
        for i in range(1, len(self.plan.steps)):
            whole = self.plan.steps[i]
            for step in [role_step(whole, s) for s in SIDES] if whole.arm_roles else [whole]:
                sides = SIDES if step.moving_arm == "both" else (step.moving_arm,)
                KP = step.arrays["hand_keypoints"].astype(np.float64)
                if _starts_closed(KP, sides[0], self.open_closures[sides[0]]):
                    return None  # from here on the hand holds something: its ends follow the grasp, not known yet
                name, role, cloud = self._anchor(step)
                try:
                    parts = hinged_parts(step, role) if name in self.hinges else None
                    T_delta = self._delta(name, cloud, reuse=True, parts=parts, at_step=i)
                except NotVisible:
                    return None
                demo_ends = {
                    s: self._demo_palm(KP[:, skeleton.HANDS.index(s)], s, step.arrays["target_cloud_start"])
                    for s in sides
                }
                ends = {s: self._on_object(i, name, demo_ends[s], T_delta)[-1] for s in sides}
                miss = self._end_miss(ends, sides, (self.ik.q_ready, self.q_cmd))
                if miss > UNREACHABLE_M:
                    return i, f"step {i}: the {'/'.join(sides)} palm would miss its warped end pose by {miss:.3f} m"
        return None

    def _demo_palm(self, kps: np.ndarray, side: str, target_cloud_m: np.ndarray | None = None) -> np.ndarray:
        """(n, 4, 4) the demo hand's palm path over a step in the robot palm's convention (ORION: at the
        fingers' centroid). ``target_cloud_m``: the demo cloud of the step's target at its start (OKAMI).
        A hand that closes on a part of an object too wide to wrap (it hooks an edge) puts the robot's
        distal finger joints on the human's for the whole step
        (:func:`~okami_expert.grasp.hook_palm_offset`); an open hand that closes on an object it wraps at
        the end puts the palm where the Inspire holds that object
        (:func:`~okami_expert.grasp.grasp_palm_offset`)."""
        o = self.open_closures[side]
        if self.strategy.palm_at_finger_centroid:
            return _hand_poses(kps, side, robot_palm_offset(kps, side, o), centre=kps[:, 1:].mean(axis=1))
        if target_cloud_m is not None and len(target_cloud_m) >= MIN_POINTS:
            closure = inspire_closures(kps, side, o)[:, :4].mean(axis=1)
            k = int(np.argmax(closure))
            if closure[k] > HELD_CLOSURE and not fits_in_hand(target_cloud_m):
                return _hand_poses(kps, side, hook_palm_offset(kps[k], side, self.distal_in_palm[side], o))
            if closure[0] <= HELD_CLOSURE < closure[-1]:
                return _hand_poses(kps, side, grasp_palm_offset(kps[-1], side, target_cloud_m, o))
        return _hand_poses(kps, side, robot_palm_offset(kps, side, o))

    def _end_miss(self, ends: dict[str, np.ndarray], sides: tuple[str, ...], q_starts) -> float:
        """The least, over IK started from each of ``q_starts``, of the worst palm position miss (m)."""
        miss = np.inf
        for q0 in q_starts:
            q_end = self.ik.solve(
                q0, ArmTargets(ends, {}, {}), sides, q_posture=q0, iters=40, hand_costs=self.strategy.palm_costs
            )
            self.kin.forward(q_end)
            miss = min(
                miss, max(float(np.linalg.norm(self.kin.pose(f"{s}_palm")[:3, 3] - ends[s][:3, 3])) for s in sides)
            )
        return miss

    def _measured_q(self) -> np.ndarray:
        return self.kin.q_from_qpos(self.env.data.qpos)

    def _hold(self) -> np.ndarray:
        q = self.q_cmd if self.q_cmd is not None else self._measured_q()
        return np.concatenate([q, self.hand_cmd]).astype(np.float32)

    def _stop(self, reason: str, status: Status = Status.FAILED) -> np.ndarray:
        self.status = status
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
                    self.log.append(
                        {
                            "step": self.run.index,
                            "anchor": self.run.anchor,
                            "warp": self.run.warp,
                            "ik_err_m": float(np.max(self.run.ik_err_m)) if self.run.ik_err_m else 0.0,
                        }
                    )
                    self.step_i += 1
                if self.step_i >= len(self.plan.steps):
                    return self._stop("plan complete", Status.DONE)
                t0 = time.perf_counter()
                try:
                    self.run = self._begin(self.step_i) if self.chosen else self._choose()
                finally:
                    self.begin_time_s += time.perf_counter() - t0
                    self.begin_calls += 1
                self.chosen = True
        except NotVisible as e:
            return self._stop(f"step {self.step_i}: not visible: {e}")
        except _Unreachable as e:
            return self._stop(f"step {self.step_i}: unreachable: {e}")
        r = self.run
        targets = ArmTargets({s: r.palm[s][r.k] for s in r.sides}, {}, {})
        t0 = time.perf_counter()
        q = self.ik.solve(
            self.q_cmd,
            targets,
            r.sides,
            q_posture=r.q_posture[r.k],
            hand_costs=self.strategy.palm_costs,
            iters=2,
            tol_m=IK_TOL_M,
        )
        self.ik_time_s += time.perf_counter() - t0
        self.ik_calls += 1
        self.q_cmd = self.q_cmd + np.clip(q - self.q_cmd, -self.max_step_rad, self.max_step_rad)
        self.kin.forward(self._measured_q())
        err = max(float(np.linalg.norm(self.kin.pose(f"{s}_palm")[:3, 3] - r.palm[s][r.k][:3, 3])) for s in r.sides)
        r.ik_err_m.append(err)
        # fingers close only once the palm is where the demo's closed (the step's final pose, or mid-step
        # for a hand that then moves closed: the human closes on the way in; the Inspire's long fingers
        # would knock the object over); at the end, wait for the closure
        palm_now = {s: self.kin.pose(f"{s}_palm")[:3, 3] for s in r.sides}
        to_end = max(float(np.linalg.norm(palm_now[s] - r.palm[s][-1][:3, 3])) for s in r.sides)
        to_close = max(float(np.linalg.norm(palm_now[s] - r.palm[s][r.close_k][:3, 3])) for s in r.sides)
        want = r.closures[r.k].copy()
        last = r.k == len(r.q_posture) - 1
        if last:
            want = np.maximum(want, r.closures[-1])
        if last:
            r.nearest_m.append(to_close)
        stalled = len(r.nearest_m) > STALLED_STEPS and r.nearest_m[-STALLED_STEPS - 1] - to_close < STALLED_M
        if r.k <= r.close_k and to_close > CLOSE_WHEN_WITHIN_M and not stalled:
            want = np.minimum(want, np.maximum(self.hand_cmd, r.closures[0]))
        step_cmd = np.clip(want - self.hand_cmd, -r.open_per_step, MAX_CLOSE_PER_STEP)  # wrap gently
        if self.close_in_step:  # a hand closing on what it wraps: all its joints arrive on the grip together
            for s in r.wraps:
                j = gr1.HAND_CLOSURE_SLICES[s]
                step_cmd[j] = in_step_closing(step_cmd[j], self.hand_cmd[j], want[j], MAX_CLOSE_PER_STEP)
        self.hand_cmd = self.hand_cmd + step_cmd
        behind = bool(np.any(np.abs(r.closures[-1] - self.hand_cmd) > 0.02))
        opening = not last and any(
            bool(np.any(self.hand_cmd[j] - r.closures[r.k][j] > RELEASE_LAG))
            for j in (gr1.HAND_CLOSURE_SLICES[s] for s in r.opens_first)
        )
        if r.waited < MAX_WAIT_STEPS and (
            opening or (last and (behind or (to_end > CLOSE_WHEN_WITHIN_M and not stalled)))
        ):
            r.waited += 1
        else:
            r.k += 1
        return np.concatenate([self.q_cmd, self.hand_cmd]).astype(np.float32)

    # --- one step --------------------------------------------------------------------------------
    def _on_object(self, i: int, name: str, X: np.ndarray, T_delta: np.ndarray) -> np.ndarray:
        """(n, 4, 4) step ``i``'s demo palm path ``X`` moved with its anchor object ``name`` as localised
        (``T_Δ``). For an object with a hinged part the path is first turned about the demo's hinge by
        the part's turn from the demo (found when the demo had done a share ``p0`` of its own turn), times
        the share of the demo's turn still to come: the hand meets the part where it is and leaves it
        where the demo did (a lid closed onto its base)."""
        if name not in self.hinges or name not in self._turns:
            return T_delta @ X
        h = self.hinges[name]
        return np.stack(
            [T_delta @ h.rotation(a) @ x for a, x in zip(self._found_turn(i, name, len(X)), X, strict=True)]
        )

    def _found_turn(self, i: int, name: str, n: int) -> np.ndarray:
        """(n,) rad: the turn of object ``name``'s hinged part from the demo's (``_turns``, found when the demo
        had done a share ``p0`` of its own turn; 0 when none was found) still in it at each of plan step
        ``i``'s ``n`` frames: all of it until then, none once the demo's turn is done."""
        turn, _, p0 = self._turns.get(name, (0.0, 1.0, 0.0))
        return turn * np.clip((1.0 - self.hinges[name].step_progress(i, n)) / max(1.0 - p0, 1e-6), 0.0, 1.0)

    def _with_part(self, i: int, name: str, n: int, T_delta: np.ndarray) -> np.ndarray:
        """(n, 4, 4) the motion (world) of object ``name``'s hinged part over plan step ``i``'s ``n`` frames,
        from where it is at the step's start: the turn about the hinge (localised, ``T_Δ``) by which the
        demo's part turned since then, with the part's turn from the demo (``_turns``) taken out as
        :meth:`_on_object` takes it out, so that the part ends where the demo's did."""
        h = self.hinges[name]
        angle = h.sweep_rad * h.step_progress(i, n) + self._found_turn(i, name, n)
        T_inv = np.linalg.inv(T_delta)
        return np.stack([T_delta @ h.rotation(a - angle[0]) @ T_inv for a in angle])

    def _delta(
        self,
        name: str,
        cloud: np.ndarray,
        reuse: bool = False,
        parts: tuple[np.ndarray, np.ndarray] | None = None,
        at_step: int = 0,
    ) -> np.ndarray:
        """``T_Δ`` of ``name``, localised now — or, with ``reuse``, the last one found for it, in every
        localisation mode (ground truth localises better; it does not follow the object into the hand).
        An object with a hinged part (:attr:`hinges`) is registered from ``parts`` (its static and
        moving points at plan step ``at_step``'s start, :func:`hinged_parts`) over the part's turn too,
        kept in ``_turns``; registered again later, a fit under ``REFIT_SHARE`` of its last one, or none
        at all (the hand hides it), keeps the last one. Any other object the head camera cannot see now,
        or sees with under ``OCCLUDED_SHARE`` of its last view's points (a hand over it), keeps the last
        ``T_Δ`` found for it this episode and that view (``_views``, which :meth:`_middle_grasp` reads)."""
        if reuse and name in self._deltas:
            return self._deltas[name]
        if name in self.hinges and parts is not None:
            seen_before = name in self._turns and name in self._deltas
            try:
                T, turn = self.localiser.delta_hinged(name, parts[0], parts[1], self.hinges[name])
            except NotVisible:
                if seen_before:
                    return self._deltas[name]
                raise
            fit = float(self.localiser.last_fitness.get(name, 1.0))
            if seen_before and fit < REFIT_SHARE * self._turns[name][1]:
                return self._deltas[name]  # a worse view (the hand now hides the part) keeps the last fit
            self._turns[name] = (turn, fit, float(self.hinges[name].step_progress(at_step, 1)[0]))
        else:
            try:
                T = self.localiser.delta(name, np.asarray(cloud, dtype=np.float64))
            except NotVisible:
                if name in self._deltas:
                    return self._deltas[name]  # hidden now (a hand over it): where it was last seen
                raise
            now, seen = getattr(self.localiser, "last_cloud", {}).get(name), self._views.get(name)
            if now is not None and seen is not None and name in self._deltas and len(now) < OCCLUDED_SHARE * len(seen):
                return self._deltas[name]  # half hidden now (the robot's hand over it): its fuller view's
            if now is not None:
                self._views[name] = np.asarray(now, dtype=np.float64)
        self._deltas[name] = T
        return T

    def _middle_grasp(
        self,
        step: PlanStep,
        anchor: str,
        cloud: np.ndarray,
        palm: dict[str, np.ndarray],
        sides: tuple[str, ...],
        KP: np.ndarray,
        T_delta: np.ndarray | None,
        half_turn: bool = False,
    ) -> np.ndarray | None:
        """``T_Δ`` for a reach whose hand closes across the middle of an elongated object it wraps (a toy
        lying on its belly, a bar): the hand turned the least (with ``half_turn``, the other way round,
        which the caller tries where the least is out of the arm's reach) that puts its fingers across the
        object's long axis as seen now, within ``across_skew_deg`` of square
        (:func:`~okami_expert.registration.least_turn_across`: the Inspire's stiff fingers hold such an
        object only across it or near it, and a small partial cloud's registration may flip it
        end for end, which changes nothing for that grasp), then slid so that the middle of the object's
        footprint as seen now, across it at its crest (:func:`~okami_expert.registration.crest_centre`),
        lies where the hand holds things: along the fingers, :func:`~okami_expert.grasp.grasp_along_m`;
        across the palm, where the closed thumb meets the index and middle fingers
        (:func:`~okami_expert.kinematics.opposition_in_palm`). Any other step's ``T_Δ`` as it is."""
        now = self._views.get(anchor)
        if step.segment_type != "reach" or T_delta is None or anchor in self.hinges or now is None:
            return T_delta
        s = sides[0]
        if _mean_closure(KP[-1, skeleton.HANDS.index(s)], s, self.open_closures[s]) <= HELD_CLOSURE:
            return T_delta
        demo = np.asarray(cloud, dtype=np.float64)
        # a bottle's side seen from one camera is an elongated arc, but it has no long axis to turn by
        wrapped_bar = len(demo) > 0 and fits_in_hand(demo) and vertical_axis(demo) is None
        axis = long_axis(demo) if wrapped_bar else None
        if axis is None:
            return T_delta
        yaw, length = axis
        P = palm[s][-1]
        f_demo = horizontal_unit(P[:3, 0])[:2]
        held_at = P[:2, 3] + grasp_along_m(P[:3, 1]) * f_demo  # where along the fingers the hand holds things
        along = float((held_at - demo[:, :2].mean(axis=0)) @ np.array([np.cos(yaw), np.sin(yaw)]))
        if abs(along) > MIDDLE_SHARE * length:
            return T_delta
        fingers = P[:3, 0]
        turned = least_turn_across(
            demo,
            now,
            float(np.arctan2(fingers[1], fingers[0])),
            half_turn=half_turn,
            skew_rad=float(np.deg2rad(self.across_skew_deg)),
        )
        axis_now = long_axis(now)
        if turned is None or axis_now is None:
            return T_delta
        T = turned[0]
        # where the hand holds it, from the robot's own view of it now: the demo camera saw one flank, so
        # the demo cloud's middle (and the person's palm over it) lean towards that camera; across the
        # object, its crest (the head camera sees one flank too, and the fingers' reach over it is what
        # holds it)
        E = T @ P
        f = horizontal_unit(E[:3, 0])[:2]
        T[:2, 3] += crest_centre(now, axis_now[0])[:2] - grasp_along_m(E[:3, 1]) * f - E[:2, 3]
        # and across the palm, where the thumb meets the index and middle fingers (off the palm's centre)
        T[:2, 3] -= self.opposition_in_palm[s][2] * horizontal_unit(E[:3, 2])[:2]
        return T

    def _warp(
        self,
        i: int,
        step: PlanStep,
        anchor: str,
        palm: dict[str, np.ndarray],
        sides: tuple[str, ...],
        KP: np.ndarray,
        T_delta: np.ndarray | None,
        carried: bool,
        settle: float,
        q_now: np.ndarray,
        holds_part: bool = False,
    ) -> dict[str, np.ndarray]:
        """Side → (n, 4, 4) step ``i``'s demo palm path (``palm``, in the world) warped from where each palm
        is at ``q_now`` to its end moved with the anchor (``T_Δ``; None: in-hand, the demo's motion relative
        to where the hand is), about the hinge for a hinged anchor; a carried object's path follows the
        hand's grasp ``G``, fixed the first time (it sets :attr:`grasp_G`). ``holds_part``: the hand holds
        the anchor's hinged part and draws it after it (:func:`pulls`), and with ``hinge_follows="part"`` its
        palm goes round the hinge with the part from where it is (:meth:`_with_part`)."""
        hinged = T_delta is not None and anchor in self.hinges
        self.kin.forward(q_now)
        warped = {}
        for s in sides:
            S = self.kin.pose(f"{s}_palm")
            if carried:
                # the grasp G = the robot's palm in the human palm's frame, fixed when the object was taken:
                # X(t) = H(t) · G moves the held object along the demo object's path, in the robot's actual grasp
                H = _hand_poses(KP[:, skeleton.HANDS.index(s)], s)
                if s not in self.grasp_G:
                    T_tgt = self._delta(step.target_object, step.arrays["target_cloud_start"], reuse=True)
                    self.grasp_G[s] = np.linalg.inv(H[0]) @ np.linalg.inv(T_tgt) @ S
                palm[s] = H @ self.grasp_G[s]
            if self.strategy.keeps_robot_palm_orientation:
                palm[s][:, :3, :3] = S[:3, :3]
            if hinged and holds_part and self.hinge_follows == "part":  # the grip the hand has on the part now
                assert T_delta is not None
                # the grip point rides the part round the hinge; the palm turns as the person's did (a bar
                # turns in the fist: turned with the part, the wrist outran its joints and the step ran 2–5×
                # its demo time)
                warped[s] = self._with_part(i, anchor, len(palm[s]), T_delta) @ S
                R_demo = palm[s][:, :3, :3]
                warped[s][:, :3, :3] = R_demo @ R_demo[0].T @ S[:3, :3]
                continue
            alpha = (
                path_warp_weights(palm[s][:, :3, 3], settle_fraction=settle)
                if self.warp_by == "path"
                else warp_weights(len(palm[s]), settle_fraction=settle)
            )
            if hinged:  # the whole path moves with the object and its part (it is swung about the hinge)
                assert T_delta is not None
                on = self._on_object(i, anchor, palm[s], T_delta)
                warped[s] = warp_trajectory(on, S, np.eye(4), alpha=alpha, T_world_end=on[-1])
                continue
            if T_delta is None:  # in-hand: the demo's motion from here on, relative to where the hand is
                end = S @ np.linalg.inv(palm[s][0]) @ palm[s][-1]
            else:  # the demo's end pose, moved with the anchor object
                end = T_delta @ palm[s][-1]
            warped[s] = warp_trajectory(palm[s], S, np.eye(4), alpha=alpha, T_world_end=end)
        return warped

    def _anchor(self, step: PlanStep) -> tuple[str, str, np.ndarray]:
        """The object the step's warp follows, which warp, and the plan's cloud of it to localise with."""
        if step.segment_type == "manipulation" and step.reference_object:
            return step.reference_object, "reference", localisation_cloud(step, "reference")
        return step.target_object, "target", localisation_cloud(step, "target")

    def _begin(self, i: int, step: PlanStep | None = None) -> _StepRun:
        """Plan step ``i`` (or ``step``, a view of it) prepared for the control loop: each moving arm's
        warped palm path, its posture and the hands' closures at the control rate. A step whose two hands
        act differently runs each arm's role as its own step and plays the two at once."""
        step = self.plan.steps[i] if step is None else step
        if step.arm_roles:
            return _together([self._begin(i, role_step(step, s)) for s in SIDES])
        sides = SIDES if step.moving_arm == "both" else (step.moving_arm,)
        J, KP = step.arrays["joints_T_world"].astype(np.float64), step.arrays["hand_keypoints"].astype(np.float64)
        n = J.shape[0]
        anchor, warp, cloud = self._anchor(step)
        closed_at_start = _starts_closed(KP, sides[0], self.open_closures[sides[0]])
        held = step.segment_type == "manipulation" and closed_at_start
        # a hand that lets go of what it carried: of what it took with a grasp (OKAMI), or of what it held
        # through a step warped with another object (ORION, which tracks nothing in the hand), not a part
        # it swung about a hinge
        letting_go = (
            step.segment_type == "release"
            and closed_at_start
            and (bool(self.grasp_G) or (not self.strategy.carries_in_hand and step.target_object not in self.hinges))
        )
        # a hinged part is not carried: the hand goes with the part, about its hinge
        carried = held and self.strategy.carries_in_hand and step.target_object not in self.hinges
        if carried and not step.reference_object:
            anchor, warp, T_delta = step.target_object, "in-hand", None  # relative to where the hand holds it now
        elif letting_go:
            anchor, warp, T_delta = step.target_object, "in-hand", None  # the object is where the hand let it go
        else:
            parts = hinged_parts(step, warp) if anchor in self.hinges else None
            T_delta = self._delta(anchor, cloud, parts=parts, at_step=i)
        assert self.q_cmd is not None, "a step begins from the first act(), which sets q_cmd"
        q_now = self.q_cmd.copy()
        # the demo palm path in the world (the robot stands where the person stood), in the robot palm's convention
        q_ret = np.tile(q_now, (n, 1))
        palm = {s: self._demo_palm(KP[:, skeleton.HANDS.index(s)], s, step.arrays["target_cloud_start"]) for s in sides}
        # a hand drawing its own target's hinged part after it holds it (a flap lifted by its handle); one
        # pushing a part (a lid pressed shut) need not, and follows the demo's path
        holds_part = (
            held and warp == "target" and step.target_object in self.hinges and all(pulls(palm[s]) for s in sides)
        )
        if self.strategy.retargets_body:
            targets = human_arm_targets(J, KP, self.ik, self.torso_R0, self.open_closures)
            q = q_now
            for k in range(n):  # body retargeting: the posture the robot's arm takes along the step
                q = self.ik.solve(q, targets[k], sides, q_posture=self.ik.q_ready, iters=12 if k == 0 else 3)
                q_ret[k] = q
        closures = np.concatenate(
            [inspire_closures(KP[:, skeleton.HANDS.index(s)], s, self.open_closures[s]) for s in ("right", "left")],
            axis=1,
        )
        target_cloud = step.arrays["target_cloud_start"]
        wraps = bool(len(target_cloud) and fits_in_hand(target_cloud))
        if wraps:  # a hand that wraps it whole opposes its thumb
            if self.level_grip:  # one grip: its fingers close as far as the most closed one
                closures = level_grip(closures.reshape(-1, 2, 6)).reshape(closures.shape)
            closures = np.concatenate(
                [opposed_thumb(closures[:, gr1.HAND_CLOSURE_SLICES[s]], self.thumb_bend) for s in SIDES], axis=1
            )
        if carried:  # a held object stays held: the fingers never open past the grip they took it with
            for s in sides:
                j = gr1.HAND_CLOSURE_SLICES[s]
                closures[:, j] = np.maximum(closures[:, j], self.hand_cmd[j])
        if letting_go and self.release_only_opens:  # no joint of a hand letting go tightens again
            for s in sides:
                j = gr1.HAND_CLOSURE_SLICES[s]
                closures[:, j] = only_opening(closures[:, j], self.hand_cmd[j])
        # a hand that closes mid-step (a hook) is where the demo's was relative to the object from then on
        k_close = closing_sample(palm, closures, sides)
        settle = SETTLE_FRACTION if k_close >= n - 1 else max(SETTLE_FRACTION, 1.0 - k_close / (n - 1))
        T_least = T_try = self._middle_grasp(step, anchor, cloud, palm, sides, KP, T_delta)
        misses: list[float] = []
        while True:
            warped = self._warp(i, step, anchor, palm, sides, KP, T_try, carried, settle, q_now, holds_part)
            # reachability of the step's end, from the retargeted posture, from where the arm is and from
            # the ready posture (the start the plan's choice checked it from: a step it found reachable is
            # not refused for an IK local minimum from the other two)
            misses.append(self._end_miss({s: warped[s][-1] for s in sides}, sides, (q_ret[-1], q_now, self.ik.q_ready)))
            if misses[-1] <= UNREACHABLE_M:
                break
            if T_least is T_delta or len(misses) == 2:
                other = f" (turned the other way across it: {misses[1]:.3f} m)" if len(misses) == 2 else ""
                raise _Unreachable(f"the {'/'.join(sides)} palm misses the warped end pose by {misses[0]:.3f} m{other}")
            # across a wrapped bar, the other turn across it: the least one's end is out of the arm's reach
            T_try = self._middle_grasp(step, anchor, cloud, palm, sides, KP, T_delta, half_turn=True)
        if T_try is not None and T_try is not T_delta:  # the turn this step takes it with
            self._deltas[anchor] = T_try
        # the human's timing, slowed where the arm following the warped path would outrun its joint speed
        # limits (the warp can ask more of the arm than the human's own motion did)
        q_path = np.empty((n, len(q_now)))
        q = q_now
        for k in range(n):
            targets_k = ArmTargets({s: warped[s][k] for s in sides}, {}, {})
            q = self.ik.solve(q, targets_k, sides, q_posture=q_ret[k], hand_costs=self.strategy.palm_costs, iters=2)
            q_path[k] = q
        at = control_samples(
            n, self.plan.demo["fps"], self.control_hz, q_path, self.max_step_rad * self.control_hz, self.speed
        )
        warped = {s: _resample_poses(warped[s], at) for s in sides}
        if letting_go:
            for s in sides:
                self.grasp_G.pop(s, None)
        return _StepRun(
            i,
            sides,
            warped,
            _resample(q_ret, at),
            _resample(closures, at),
            anchor,
            warp,
            open_per_step=self.release_open_per_step if letting_go else 1.0,
            opens_first=sides if letting_go and self.release_opens_first else (),
            wraps=sides if wraps else (),
        )


ARM_SLICES: dict[str, slice] = {"right": slice(0, 7), "left": slice(7, 14)}
"""Each arm's joints in the expert's 14-joint arm vector (and the action's first 14)."""


def role_step(step: PlanStep, side: str) -> PlanStep:
    """Plan step ``step`` as arm ``side`` does it where the two hands act differently (its role, its role's
    clouds, the step's frames and human motion); ``step`` itself where they do not."""
    if not step.arm_roles:
        return step
    r = step.arm_roles[side]
    view = PlanStep(
        step.start_frame, step.end_frame, r.segment_type, side, r.target_object, r.reference_object, r.relation
    )
    view.arrays = {k: step.arrays[f"{side}_{k}"] for k in ROLE_ARRAYS if f"{side}_{k}" in step.arrays}
    view.arrays.update({k: step.arrays[k] for k in ("joints_T_world", "hand_keypoints")})
    return view


def _together(runs: list[_StepRun]) -> _StepRun:
    """One-arm runs of the same plan step played at once: each arm's palm path, posture and hand closures
    from its own run, the shorter run stretched to the longer's length; the anchor and warp of the first
    (for the log); the gentler release rate."""
    n = max(len(r.q_posture) for r in runs)
    palm, q, closures = {}, np.zeros((n, 14)), np.zeros((n, 12))
    for r in runs:
        at = np.linspace(0.0, len(r.q_posture) - 1, n)
        (side,) = r.sides
        palm[side] = _resample_poses(r.palm[side], at)
        q[:, ARM_SLICES[side]] = _resample(r.q_posture, at)[:, ARM_SLICES[side]]
        h = gr1.HAND_CLOSURE_SLICES[side]
        closures[:, h] = _resample(r.closures, at)[:, h]
    return _StepRun(
        runs[0].index,
        tuple(SIDES),
        palm,
        q,
        closures,
        "+".join(r.anchor for r in runs),
        "+".join(r.warp for r in runs),
        open_per_step=min(r.open_per_step for r in runs),
        opens_first=tuple(s for r in runs for s in r.opens_first),
        wraps=tuple(s for r in runs for s in r.wraps),
    )


class _Unreachable(RuntimeError):
    pass
