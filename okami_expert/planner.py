"""Reference-plan generation (OKAMI stage 1): one demo file in, a :class:`~okami_expert.plan.Plan` out.

The pipeline, each stage behind a small interface with an offline default:

1. candidates: the segmented instances of frame 0, less scene labels (background, table, person);
   masks come from the demo (:class:`MasksMissing` says how to supply them when it has none);
2. keypoints on each candidate tracked by :class:`~okami_expert.tracking.LucasKanadeTracker`;
3. speeds — hands from the cleaned motion track, objects from the tracked keypoints — go to PELT
   (:mod:`okami_expert.temporal`), whose changepoints are snapped to movement onsets and valleys;
4. each piece between keyframes is labelled: *manipulation* when an object moved in it (its visible
   points left their place by more than ``moved_m``: occlusion-proof, since a partly hidden object's
   visible points are still where they were), *free* when only a hand moved, *idle* otherwise;
   idle pieces join the step before, free pieces become the reach to the next manipulation or the
   release of the last one, and manipulation pieces of one target are grouped by the relation the
   target ends in (a piece ending unrelated leads into the next piece; pieces ending on the same
   reference merge). A demo in which each hand manipulates something is labelled once per hand and cut
   into one timeline of both hands' steps; a step where both move while doing different things keeps
   each arm's role (:class:`~okami_expert.plan.ArmRole`);
5. the :class:`~okami_expert.identify.ObjectIdentifier` names each step's target and reference
   (offline: fastest keypoints; closest related object by geometry) and the task-relevant objects;
6. point clouds of target and reference at each step's start and end, and the cleaned human motion
   sliced per step, go into the plan's arrays.
"""

from __future__ import annotations

import hashlib
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np
from scipy.spatial import cKDTree

from okami_envs.camera import backproject
from okami_envs.human import skeleton
from okami_envs.human.demo_file import MASKS, HumanDemo, read_demo
from okami_expert import human_motion, temporal
from okami_expert.appearance import Appearance, describe
from okami_expert.identify import Evidence, MotionObjectIdentifier, ObjectIdentifier
from okami_expert.object_clouds import DemoClouds
from okami_expert.plan import ArmRole, Plan, PlanStep
from okami_expert.relations import relation
from okami_expert.scene_segmentation import NoTable, TablePlane, fit_table_plane, trim_mask
from okami_expert.tracking import LucasKanadeTracker, PointTracker, keypoint_speeds_m_s

HAND_LEVER_M: float = 0.1
"""Hand speed = keypoint-centroid speed + this lever arm × wrist angular speed: a pour (the forearm
turning in place) is a movement too, and the stroke boundaries of a turn show as valleys."""
JITTER_M: float = 0.002
"""Median frame-to-frame jitter of the hand track above which hand speeds are smoothed harder."""
REST_OVER_NOISE: float = 1.5
"""The rest threshold is at least this many times the hand speed's noise floor (its 10th percentile)."""
SCENE_LABELS: tuple[str, ...] = ("background", "table", "person", "human", "robot", "floor", "wall")
"""Instance names that are never task objects."""
PERSON_LABELS: tuple[str, ...] = ("person", "human")
STATIC_MIN_SHARE: float = 0.1
"""A step's object keeps its static part in the plan (``*_static_start``) when at least this share of
its points never moved: a cabinet's drawer is 17% of it, a laptop's base 18% of the laptop with its lid
open; a carried bottle keeps ≤ 5% (points hidden until it left)."""


class MasksMissing(ValueError):
    """The demo carries no instance masks and no segmenter was given."""


class PlanningFailed(ValueError):
    """The demo shows nothing to imitate (no step, no task-relevant object); the message names the file."""


@dataclass
class PlannerConfig:
    """Thresholds of the offline planner (SI units)."""

    min_segment_s: float = 0.2  # PELT's minimum segment length
    pelt_penalty: float = 0.1  # on speeds normalised to ~[0, 1]: over-segment, snapping keeps stroke boundaries only
    snap_window_s: float = 0.4
    rest_m_s: float = temporal.REST_M_S  # a hand below this is at rest
    hand_moving_m_s: float = 0.06  # mean hand speed of a piece in which the hand moves
    moved_m: float = 0.015  # a visible point this far from the object's earlier cloud has moved
    min_moving_part: float = 0.08  # an object whose moved share never reaches this never moved
    moved_of_part: float = 0.35  # a piece moves an object when this share of its moving part moved in it
    min_object_px: int = 20  # smaller instances in frame 0 are ignored
    hand_contact_m: float = (
        0.06  # a hand keypoint this close to an object's cloud touches it (keypoints are joint centres)
    )
    in_hand_share: float = 0.3  # … in this share of a piece's frames for the hand to be moving it
    lookback_path_m: float = (
        0.12  # a manipulation starts with the hand stroke that ends in contact, if shorter than this
    )
    voxel_m: float = 0.004
    relation_min_points: int = 15  # a target seen by fewer points at a piece's end is read a little earlier …
    relation_lookback_s: float = 0.35  # … at most this much earlier (within the piece), where it is seen


@dataclass
class _Piece:
    start: int
    end: int  # inclusive
    kind: str  # manip / free / idle
    target: str | None = None
    end_relation: str | None = None  # the object the target relates to at the piece's end


@dataclass
class _RawStep:
    """A step as labelling finds it, before the identifier names its objects: frames ``start``…``end``
    (inclusive), segment (reach / manipulation / release; 'free' while grouping), target, reference and
    the objects that moved in it."""

    start: int
    end: int
    segment: str
    target: str | None
    reference: str | None
    movers: list[str]
    arm: str | None = None  # set where the two-hand timeline decided it (else: from the hands' speeds)
    roles: dict[str, _RawStep] | None = None  # each hand's own step, where the two act differently


TWO_HAND_MIN_TRAVEL_M: float = 0.03
"""How far a hand must get in a piece of a two-hand demo to count as moving in it (its keypoints' centroid,
piece start to end)."""


@dataclass
class _Motion:
    """The demo's cleaned motion track and what the planner derives from it (SI units)."""

    joints: np.ndarray  # (T, 52, 4, 4) SMPL-H joints, world frame
    keypoints: np.ndarray  # (T, 2, 21, 3) MANO keypoints [left, right]
    hand_pos: np.ndarray  # (T, 2, 3) keypoint centroids, m
    hand_speed: np.ndarray  # (T, 2) m/s, wrist turning included
    rest_m_s: float  # a hand slower than this is at rest
    jitter_m: float  # median frame-to-frame jitter of the hand track
    n_outliers: int  # motion samples rejected as outliers


class Planner:
    """Builds a plan from a demo. ``identifier`` and ``tracker`` default to the offline ones."""

    def __init__(
        self,
        config: PlannerConfig | None = None,
        identifier: ObjectIdentifier | None = None,
        tracker: PointTracker | None = None,
    ) -> None:
        self.cfg = config or PlannerConfig()
        self.identifier = identifier or MotionObjectIdentifier()
        self.tracker = tracker or LucasKanadeTracker()

    # --- entry points -----------------------------------------------------------------------------
    def plan_file(self, path: str | Path, demo: HumanDemo | None = None) -> Plan:
        """Plan the demo file ``path`` (``demo``: the file already read by the caller, so it is not read twice)."""
        timing = {}
        if demo is None:
            t0 = time.perf_counter()
            demo = read_demo(path)
            timing["read"] = round(time.perf_counter() - t0, 3)
        plan = self.plan(demo, source=str(path))
        plan.demo["sha256"] = _sha256(path)
        plan.info["timing_s"] = {**timing, **plan.info["timing_s"]}
        return plan

    def plan(self, demo: HumanDemo, source: str = "<memory>") -> Plan:
        cfg = self.cfg
        timing: dict[str, float] = {}
        clock = time.perf_counter()

        def lap(name: str) -> None:
            nonlocal clock
            now = time.perf_counter()
            timing[name] = round(now - clock, 3)
            clock = now

        if demo.instance_ids is None:
            raise MasksMissing(
                f"{source}: no {MASKS}/instance_ids. The offline planner needs per-frame instance masks: record "
                "synthetic demos with "
                "okami-record-demo (they carry renderer masks), or segment a real video (Grounded-SAM on frame 0, "
                "Cutie through the video) "
                "and store the masks with okami_envs.human.demo_file.write_demo(HumanDemo(instance_ids=…, "
                "id_to_name=…))."
            )
        T, fps = demo.n_frames, demo.fps
        candidates, person = self._candidates(demo, source)
        motion = self._human_motion(demo)
        lap("human_motion")

        tracks = self.tracker.track(demo.rgb, demo.instance_ids, candidates, depth_m=demo.depth_m, movers=person)
        obj_names = tracks.names
        obj_speed = temporal.smooth_signal(
            keypoint_speeds_m_s(tracks, demo.depth_m, demo.instance_ids, candidates, demo.K, fps), fps
        )
        lap("tracking")

        cps, cuts, valleys = self._keyframes(motion, obj_speed, fps, T)
        lap("changepoints")

        plane = demo_table_plane(demo, person, object_ids=tuple(candidates.values()))
        clouds = DemoClouds(demo, candidates, cfg.voxel_m, cfg.moved_m, plane)
        pieces = self._label(
            cuts, T, motion.hand_speed, obj_speed, obj_names, clouds, motion.rest_m_s, motion.keypoints
        )
        steps_raw = self._group(pieces, clouds, list(candidates))
        steps_raw = self._start_with_stroke(steps_raw, motion.hand_speed, motion.hand_pos, valleys, motion.rest_m_s)
        per_hand = self._per_hand_steps(cuts, valleys, motion, obj_speed, obj_names, clouds, list(candidates), T)
        if all(any(st.segment == "manipulation" for st in steps) for steps in per_hand.values()):
            steps_raw = self._two_hand_timeline(per_hand, cuts, motion, fps)  # each hand manipulates something
        lap("labelling")

        evidence = Evidence(
            demo=demo,
            object_names=obj_names,
            object_speed_m_s=obj_speed,
            hand_speed_m_s=motion.hand_speed,
            candidates=list(candidates),
            cloud=clouds.get,
            relation=lambda a, b, t: relation(clouds.get(a, t), clouds.get(b, t)),
        )
        cloud_frames: list[dict[str, int]] = []
        steps = [self._plan_step(s, evidence, clouds, motion, cloud_frames) for s in steps_raw]
        moved = {n for s in steps_raw for r in [s, *(s.roles or {}).values()] for n in r.movers}
        refs = {s.reference_object for s in steps if s.reference_object}
        relevant = self.identifier.task_relevant(evidence, sorted(moved), sorted(refs))
        if not steps or not relevant:
            raise PlanningFailed(
                f"{source}: {'no step' if not steps else 'no task-relevant object'} found: no object moved under a "
                "hand "
                f"in {T} frames (candidates {sorted(candidates)}); is this a demonstration of a task?"
            )
        looks = demo_appearances(demo, candidates, plane)
        objects = {
            n: {
                "id": i,
                "relevant": n in relevant,
                "why": "moved" if n in moved else "reference of a moved object" if n in refs else "static, unrelated",
                **({"appearance": looks[n].to_json()} if n in looks else {}),
            }
            for n, i in candidates.items()
        }
        lap("steps")
        return Plan(
            steps=steps,
            demo={
                "path": source,
                "fps": fps,
                "n_frames": T,
                "task": demo.meta.get("task"),
                "source": demo.meta.get("source"),
                "K": demo.K.tolist(),
                "T_world_camera": demo.T_world_camera.tolist(),
                "image_size_px": [int(demo.rgb.shape[2]), int(demo.rgb.shape[1])],
            },
            objects=objects,
            info={
                "config": asdict(cfg),
                "identifier": type(self.identifier).__name__,
                "tracker": type(self.tracker).__name__,
                "pelt_changepoints": cps,
                "snapped_cuts": cuts,
                "rest_m_s": round(motion.rest_m_s, 4),
                "hand_jitter_m": round(motion.jitter_m, 4),
                "motion_outliers_rejected": motion.n_outliers,
                "start_cloud_frames": cloud_frames,
                "timing_s": timing,
            },
            arrays={
                "hand_speed_m_s": motion.hand_speed.astype(np.float32),
                "object_speed_m_s": obj_speed.astype(np.float32),
                "object_names": np.array(obj_names),
            },
        )

    # --- stages ---------------------------------------------------------------------------------------
    def _candidates(self, demo: HumanDemo, source: str) -> tuple[dict[str, int], tuple[int, ...]]:
        """The candidate objects ({name: instance id}: the segmented instances of frame 0 big enough, less
        scene labels) and the person's instance ids."""
        assert demo.instance_ids is not None
        names = demo.id_to_name or {}
        ids0, counts0 = np.unique(demo.instance_ids[0], return_counts=True)
        candidates = {
            names.get(int(i), f"object_{int(i)}"): int(i)
            for i, c in zip(ids0, counts0, strict=True)
            if c >= self.cfg.min_object_px and names.get(int(i), "") not in SCENE_LABELS
        }
        if not candidates:
            raise ValueError(f"{source}: no object instances in frame 0 besides {SCENE_LABELS} (id_to_name {names})")
        return candidates, tuple(i for i, n in names.items() if n in PERSON_LABELS)

    def _human_motion(self, demo: HumanDemo) -> _Motion:
        """The cleaned motion track and the hands' speeds (keypoint centroid + lever × wrist turning)."""
        fps = demo.fps
        joints, n_bad_j = human_motion.clean_joints(demo.joints_T_world, fps)
        kps, n_bad_k = human_motion.clean_keypoints(demo.hand_keypoints, fps)
        hand_pos = kps.mean(axis=2)  # (T, 2, 3) centroid of the 21 keypoints [left, right]
        jitter_m = float(np.median(np.linalg.norm(demo.hand_keypoints.mean(axis=2) - hand_pos, axis=-1)))
        if jitter_m > JITTER_M:  # a reconstructed (noisy) track: smooth harder before differentiating
            hand_pos = human_motion.smooth_positions(hand_pos, fps, window_s=0.3, order=2)
        wrist_R = joints[:, [skeleton.SMPLH_JOINTS.index(f"{side}_wrist") for side in skeleton.HANDS], :3, :3]
        hand_speed = temporal.smooth_signal(
            human_motion.speed_m_s(hand_pos, fps) + HAND_LEVER_M * human_motion.angular_speed_rad_s(wrist_R, fps), fps
        )
        # a noisy track never reads 0 at rest
        rest = max(self.cfg.rest_m_s, REST_OVER_NOISE * float(np.percentile(hand_speed.max(axis=1), 10)))
        return _Motion(joints, kps, hand_pos, hand_speed, rest, jitter_m, n_bad_j + n_bad_k)

    def _keyframes(
        self, motion: _Motion, obj_speed: np.ndarray, fps: float, T: int
    ) -> tuple[list[int], list[int], list[int]]:
        """PELT changepoints on the hand and object speeds, the cuts they snap to (movement onsets and
        speed valleys of the leading hand), and the valleys."""
        cfg = self.cfg
        lead = motion.hand_speed.max(axis=1)
        min_size = max(2, int(round(cfg.min_segment_s * fps)))
        signal = temporal.normalise(np.concatenate([motion.hand_speed, 0.5 * obj_speed], axis=1), floor=0.1)
        cps = temporal.pelt_changepoints(signal, min_size=min_size, penalty=cfg.pelt_penalty)
        onsets = temporal.movement_onsets(lead, motion.rest_m_s)
        valleys = temporal.speed_valleys(lead, motion.rest_m_s)
        cuts = [c for c in temporal.snap(cps, onsets, valleys, int(round(cfg.snap_window_s * fps))) if 0 < c < T]
        return cps, cuts, valleys

    def _plan_step(
        self, s: _RawStep, evidence: Evidence, clouds: DemoClouds, motion: _Motion, cloud_frames: list[dict[str, int]]
    ) -> PlanStep:
        """A labelled piece of the demo as a plan step: its arm, target and reference (the identifier's
        say for manipulations), relation, clouds and the human motion over it; appends to ``cloud_frames``
        the frames its start clouds come from. A two-hand step's roles get theirs too, each arm's clouds
        under its name."""
        arm = s.arm or _moving_arm(motion.hand_speed[s.start : s.end + 1], self.cfg.hand_moving_m_s)
        target, ref, rel, arrays, frames = self._role(s, s.start, s.end, evidence, clouds)
        step = PlanStep(s.start, s.end, s.segment, arm, target, ref, rel)
        step.arrays = {
            **arrays,
            "joints_T_world": motion.joints[s.start : s.end + 1].astype(np.float32),
            "hand_keypoints": motion.keypoints[s.start : s.end + 1].astype(np.float32),
        }
        for side, r in (s.roles or {}).items():
            r_target, r_ref, r_rel, r_arrays, r_frames = self._role(r, s.start, s.end, evidence, clouds)
            step.arm_roles[side] = ArmRole(r.segment, r_target, r_ref, r_rel)
            step.arrays.update({f"{side}_{k}": v for k, v in r_arrays.items()})
            frames.update({f"{side}_{k}": v for k, v in r_frames.items()})
        cloud_frames.append(frames)
        return step

    def _role(
        self, r: _RawStep, start: int, end: int, evidence: Evidence, clouds: DemoClouds
    ) -> tuple[str, str | None, str | None, dict[str, np.ndarray], dict[str, int]]:
        """Target, reference (the identifier names them for a manipulation over ``r``'s own frames), relation
        at ``end``, and the target's and reference's clouds at ``start`` and ``end`` (with the frames the
        start clouds come from) of what a hand does in frames ``start``…``end``."""
        target, ref = r.target, r.reference
        assert target is not None, "grouping gives every step a target"
        if r.segment == "manipulation":
            target = self.identifier.target(evidence, r.start, r.end, r.movers) or target
            ref = self.identifier.reference(evidence, r.start, r.end, target, ref)
        rel = None
        if ref is not None:
            contact = relation(clouds.get(target, end), clouds.get(ref, end)).contact
            rel = "contact" if contact else "non-contact"
        none = np.zeros((0, 3))
        # the start clouds from the fullest view of each object in its place then (a hand or arm in front of
        # it at the cut, or its mask cut short there, leaves the robot too little to register)
        t_target = clouds.fullest_view(target, start)
        t_ref = clouds.fullest_view(ref, start) if ref else start
        arrays = {
            "target_cloud_start": clouds.get(target, t_target).astype(np.float32),
            "target_cloud_end": clouds.get(target, end).astype(np.float32),
            "reference_cloud_start": (clouds.get(ref, t_ref) if ref else none).astype(np.float32),
            "reference_cloud_end": (clouds.get(ref, end) if ref else none).astype(np.float32),
            "target_static_start": clouds.static_part(target, t_target, min_share=STATIC_MIN_SHARE).astype(np.float32),
            "reference_static_start": (
                clouds.static_part(ref, t_ref, min_share=STATIC_MIN_SHARE) if ref else none
            ).astype(np.float32),
        }
        return target, ref, rel, arrays, {"target": t_target, **({"reference": t_ref} if ref else {})}

    # --- two hands --------------------------------------------------------------------------------
    def _per_hand_steps(
        self, cuts, valleys, motion: _Motion, obj_speed: np.ndarray, obj_names, clouds, candidates: list[str], T
    ) -> dict[str, list[_RawStep]]:
        """Each hand's own steps: the demo's keyframes labelled and grouped from that hand's motion alone, an
        object that moved counted as that hand's only when it is nearer to it than the other hand."""
        out = {}
        for h, side in enumerate(skeleton.HANDS):
            sub = _Motion(
                motion.joints,
                motion.keypoints[:, h : h + 1],
                motion.hand_pos[:, h : h + 1],
                motion.hand_speed[:, h : h + 1],
                motion.rest_m_s,
                motion.jitter_m,
                0,
            )
            other = motion.keypoints[:, 1 - h : 2 - h]
            pieces = self._label(
                cuts, T, sub.hand_speed, obj_speed, obj_names, clouds, motion.rest_m_s, sub.keypoints, other
            )
            steps = self._group(pieces, clouds, candidates)
            out[side] = self._start_with_stroke(steps, sub.hand_speed, sub.hand_pos, valleys, motion.rest_m_s)
        return out

    def _two_hand_timeline(
        self, per_hand: dict[str, list[_RawStep]], cuts: list[int], motion: _Motion, fps: float
    ) -> list[_RawStep]:
        """One timeline from the two hands' steps: cut wherever either hand's step changes or a keyframe
        (``cuts``) falls (a hand that opens a bag and then holds it still); in each piece the
        hands that move (faster than a free piece's threshold, and ``TWO_HAND_MIN_TRAVEL_M`` from where they
        were: a noisy track's jitter is not a motion) are its arms, and where both move while doing
        different things each keeps its own role. Pieces where neither moves, or shorter than PELT's minimum,
        join the piece before (the first, the piece after)."""
        cfg = self.cfg
        moving_m_s = max(cfg.hand_moving_m_s, 2 * motion.rest_m_s)
        T = motion.hand_speed.shape[0]
        bounds = sorted({st.start for steps in per_hand.values() for st in steps} | set(cuts) | {0}) + [T]
        pieces: list[tuple[int, int, dict[str, _RawStep], tuple[str, ...]]] = []
        for a, b in zip(bounds[:-1], bounds[1:], strict=True):
            roles = {side: next(st for st in per_hand[side] if st.start <= a <= st.end) for side in skeleton.HANDS}
            speed = motion.hand_speed[a:b].mean(axis=0)
            moved = np.linalg.norm(motion.hand_pos[b - 1] - motion.hand_pos[a], axis=-1)
            active = tuple(
                side
                for h, side in enumerate(skeleton.HANDS)
                if speed[h] > moving_m_s and moved[h] > TWO_HAND_MIN_TRAVEL_M
            )
            same = pieces and pieces[-1][2] == roles and pieces[-1][3] == active
            if pieces and (same or not active or b - a < max(2, int(round(cfg.min_segment_s * fps)))):
                pa, _, proles, pactive = pieces[-1]
                pieces[-1] = (pa, b - 1, proles, pactive or active)
            else:
                pieces.append((a, b - 1, roles, active))
        first_short = pieces[0][1] - pieces[0][0] + 1 < max(2, int(round(cfg.min_segment_s * fps)))
        if len(pieces) > 1 and (first_short or not pieces[0][3]):  # the first piece: still, or too short
            _, e1, roles1, active1 = pieces[1]
            pieces[:2] = [(0, e1, roles1, active1)]
        rank = {"manipulation": 0, "release": 1, "reach": 2}
        out = []
        for a, e, roles, active in pieces:
            arms = active or tuple(skeleton.HANDS)
            lead = min(arms, key=lambda side: (rank[roles[side].segment], skeleton.HANDS.index(side)))
            r = roles[lead]
            both = len(arms) == 2
            differ = both and len({(x.segment, x.target, x.reference) for x in roles.values()}) == 2
            out.append(
                _RawStep(
                    a,
                    e,
                    r.segment,
                    r.target,
                    r.reference,
                    r.movers,
                    arm="both" if both else lead,
                    roles=dict(roles) if differ else None,
                )
            )
        return out

    # --- labelling --------------------------------------------------------------------------------
    def _label(self, cuts, T, hand_speed, obj_speed, obj_names, clouds, rest, kps, other_kps=None) -> list[_Piece]:
        """Label the pieces between ``cuts``; with ``other_kps`` (the other hand's keypoints) an object that
        moved counts only where it is nearer to these hands' keypoints than to the other's."""
        cfg = self.cfg
        bounds = [0] + list(cuts) + [T]
        pieces = []
        for a, b in zip(bounds[:-1], bounds[1:], strict=True):
            e = b - 1
            movers = []
            for k, n in enumerate(obj_names):
                part = clouds.moving_part(n)
                if part < cfg.min_moving_part:
                    continue
                share = clouds.moved_share(n, a, e, cfg.moved_m)
                moved = share >= cfg.moved_of_part * part or (
                    np.isnan(share) and obj_speed[a:b, k].mean() > cfg.hand_moving_m_s
                )
                if moved and self._in_hand(n, a, e, clouds, kps):
                    if other_kps is None or self._nearer(n, a, e, clouds, kps, other_kps):
                        movers.append(n)
            if movers:
                cols = [obj_names.index(n) for n in movers]
                target = movers[int(np.argmax(obj_speed[a:b, cols].mean(axis=0)))]
                pieces.append(_Piece(a, e, "manip", target))
            elif hand_speed[a:b].mean(axis=0).max() > max(cfg.hand_moving_m_s, 2 * rest):
                pieces.append(_Piece(a, e, "free"))
            else:
                pieces.append(_Piece(a, e, "idle"))
        # idle pieces join the piece before (the first joins the one after)
        merged: list[_Piece] = []
        for p in pieces:
            if merged and (p.kind == "idle" or (p.kind == merged[-1].kind == "free")):
                merged[-1].end = p.end
            elif merged and merged[-1].kind == "idle":
                p.start = merged[-1].start
                merged[-1] = p
            else:
                merged.append(p)
        for p in merged:
            if p.kind == "manip":
                p.end_relation = self._end_relation(p.target, p.start, p.end, clouds, obj_names)
        return merged

    def _in_hand(self, name: str, a: int, e: int, clouds, kps: np.ndarray, n_samples: int = 6) -> bool:
        """Was ``name`` at a hand for a fair share of frames a…e? Objects move because hands move them; a
        ball knocked off and rolling away, or one carried by another object, is not manipulated."""
        frames = np.unique(np.linspace(a, e, n_samples).round().astype(int))
        near = 0
        for t in frames:
            pts = clouds.get(name, int(t), clean=False)
            if len(pts) and cKDTree(pts).query(kps[t].reshape(-1, 3), k=1)[0].min() < self.cfg.hand_contact_m:
                near += 1
        return near >= max(1, int(np.ceil(self.cfg.in_hand_share * len(frames))))

    def _nearer(self, name: str, a: int, e: int, clouds, kps: np.ndarray, other_kps: np.ndarray, n: int = 6) -> bool:
        """Is ``name`` nearer to the ``kps`` hand than to the ``other_kps`` one over frames a…e (mean of each
        hand's closest keypoint distance, over frames that see it)?"""
        mine, theirs = [], []
        for t in np.unique(np.linspace(a, e, n).round().astype(int)):
            pts = clouds.get(name, int(t), clean=False)
            if len(pts):
                tree = cKDTree(pts)
                mine.append(tree.query(kps[t].reshape(-1, 3), k=1)[0].min())
                theirs.append(tree.query(other_kps[t].reshape(-1, 3), k=1)[0].min())
        return bool(mine) and float(np.mean(mine)) <= float(np.mean(theirs))

    def _end_relation(self, target, start, end, clouds, obj_names) -> str | None:
        """The object the target is related to (contact, over or inside) at ``end`` and was not at ``start``:
        the closest such. An object that has not moved since frame 0 (less than ``moved_of_part`` of its
        points, as for movers) is seen there too: the fuller of that view and the frame's own stands for it
        (an arm reaching over a basket hides half of it). A target the hand hides at ``end`` (a big hand over
        a bag it is setting down; masks flicker frame to frame) is read at the last frame before it, within
        ``relation_lookback_s`` and the piece, that sees it by ``relation_min_points``."""
        end = self._seen_at_or_before(clouds, target, start, end)
        best, best_gap = None, np.inf
        for n in obj_names:
            if n == target:
                continue

            def ref_at(t: int, n: str = n) -> np.ndarray:
                now = clouds.get(n, t)
                if not clouds.moved_share(n, 0, t, self.cfg.moved_m) < self.cfg.moved_of_part:  # NaN: unseen
                    return now
                first = clouds.get(n, 0)
                return first if len(first) > len(now) else now

            r_end = relation(clouds.get(target, end), ref_at(end))
            if r_end.related and r_end.gap_m < best_gap:
                r_start = relation(clouds.get(target, start), ref_at(start))
                if not (r_start.contact and r_end.contact):  # a support it stood on all along is no reference
                    best, best_gap = n, r_end.gap_m
        return best

    def _seen_at_or_before(self, clouds, name: str, start: int, end: int) -> int:
        """``end``, or the latest frame in ``start``…``end`` within ``relation_lookback_s`` of it where ``name``
        has ``relation_min_points`` points; ``end`` when there is none."""
        lookback = int(round(self.cfg.relation_lookback_s * clouds.demo.fps))
        for t in range(end, max(start, end - lookback) - 1, -1):
            if len(clouds.get(name, t)) >= self.cfg.relation_min_points:
                return t
        return end

    def _group(self, pieces: list[_Piece], clouds, candidates) -> list[_RawStep]:
        """Pieces → steps: manipulation pieces grouped by target and end relation; free pieces as reach/release."""
        steps: list[_RawStep] = []
        pending: list[_Piece] = []

        def flush_manip(ref):
            steps.append(
                _RawStep(
                    pending[0].start,
                    pending[-1].end,
                    "manipulation",
                    pending[0].target,
                    ref,
                    sorted({p.target for p in pending if p.target is not None}),
                )
            )
            pending.clear()

        for p in pieces:
            if p.kind == "manip":
                if pending and pending[-1].target != p.target:
                    flush_manip(pending[-1].end_relation)
                pending.append(p)
                if p.end_relation is not None:
                    last = steps[-1] if steps else None
                    if (
                        last
                        and last.segment == "manipulation"
                        and last.target == p.target
                        and last.reference == p.end_relation
                        and last.end + 1 == pending[0].start
                        and all(q.end_relation in (None, p.end_relation) for q in pending)
                    ):
                        last.end = p.end
                        pending.clear()
                    else:
                        flush_manip(p.end_relation)
            else:
                if pending:
                    flush_manip(None)
                steps.append(_RawStep(p.start, p.end, "free", None, None, []))
        if pending:
            flush_manip(None)
        # free pieces: reach towards the next manipulated object, or release of the last one
        out: list[_RawStep] = []
        for i, s in enumerate(steps):
            if s.segment != "free":
                out.append(s)
                continue
            nxt = next((t for t in steps[i + 1 :] if t.segment == "manipulation"), None)
            prev = next((t for t in reversed(steps[:i]) if t.segment == "manipulation"), None)
            if prev is not None and (nxt is None or (out and out[-1] is prev)):
                s.segment, s.target = "release", prev.target
            elif nxt is not None:
                s.segment, s.target = "reach", nxt.target
            else:  # a demo in which nothing moved: one reach towards the closest candidate is all we can say
                s.segment, s.target = "reach", candidates[0]
            if out and out[-1].segment == s.segment and out[-1].target == s.target:
                out[-1].end = s.end
            else:
                out.append(s)
        return out

    def _start_with_stroke(self, steps, hand_speed, hand_pos, valleys, rest) -> list[_RawStep]:
        """A manipulation after a reach starts with the hand stroke that makes contact (a push begins
        before the drawer moves): move its start back to that stroke's onset, if the stroke is short."""
        cfg = self.cfg
        vset = set(valleys)
        lead = hand_speed.max(axis=1)
        for prev, s in zip(steps[:-1], steps[1:], strict=True):
            if s.segment != "manipulation" or prev.segment != "reach":
                continue
            t = s.start  # back through the stroke, and down its smooth start
            while (
                t - 1 > prev.start
                and (t - 1) not in vset
                and (lead[t - 1] > rest or 0.1 * rest < lead[t - 1] < lead[t])
            ):
                t -= 1
            side = int(np.argmax(hand_speed[t : s.start + 1].mean(axis=0))) if t < s.start else 0
            path = (
                np.linalg.norm(np.diff(hand_pos[t : s.start + 1, side], axis=0), axis=1).sum() if t < s.start else 0.0
            )
            if t < s.start and path <= cfg.lookback_path_m:
                prev.end, s.start = t - 1, t
        return steps


def _moving_arm(hand_speed: np.ndarray, moving_m_s: float) -> str:
    """'left', 'right' or 'both' from the mean speed of each hand over a step (index 0 left, 1 right)."""
    m = hand_speed.mean(axis=0)
    if m.min() > moving_m_s and m.min() > 0.5 * m.max():
        return "both"
    return skeleton.HANDS[int(np.argmax(m))]


def _sha256(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


TABLE_RING_PX: int = 25
"""Without a ``table`` mask, the table is sought in the pixels within this many of the objects' masks
(what the objects stand on), less the objects and the person."""


def demo_table_plane(
    demo: HumanDemo, person_ids: tuple[int, ...] = (), frame: int = 0, object_ids: tuple[int, ...] = ()
) -> TablePlane | None:
    """The table plane in the demo's frame ``frame``: RANSAC on the pixels the demo's masks call
    ``table`` (a wide demo view shows more floor than table: measured, the floor won otherwise), else
    (a real recording's masks hold only the objects) on a ring of ``TABLE_RING_PX`` around
    ``object_ids``, else on everything but the person; None when no horizontal plane is in view."""
    assert demo.instance_ids is not None
    ids = demo.instance_ids[frame]
    table = np.isin(ids, [i for i, n in (demo.id_to_name or {}).items() if n == "table"])
    where = table
    if table.sum() <= 500 and object_ids:
        objects = np.isin(ids, object_ids)
        near = cv2.dilate(objects.astype(np.uint8), np.ones((2 * TABLE_RING_PX + 1,) * 2, np.uint8)) > 0
        where = near & ~objects & ~np.isin(ids, person_ids)
    if where.sum() <= 500:
        where = ~np.isin(ids, person_ids)
    try:
        return fit_table_plane(backproject(demo.depth_m[frame], where, demo.K, demo.T_world_camera))[0]
    except NoTable:
        return None


def demo_appearances(
    demo: HumanDemo, candidates: dict[str, int], plane: TablePlane | None, frame: int = 0
) -> dict[str, Appearance]:
    """Each candidate object's look in the demo's frame ``frame`` through the demo's masks, trimmed to the
    object (:func:`~okami_expert.scene_segmentation.trim_mask`: a mask spilling onto the table or the
    background past the object's edge would change its colour and size) — colour and size
    (:mod:`okami_expert.appearance`), for the test-time vision to find it again. Empty without a table
    plane (sizes are measured from it)."""
    assert demo.instance_ids is not None
    if plane is None:
        return {}
    ids, depth, rgb = demo.instance_ids[frame], demo.depth_m[frame], demo.rgb[frame]
    out = {}
    for name, i in candidates.items():
        mask = trim_mask(ids == i, depth, demo.K, demo.T_world_camera, plane)
        if mask.any():
            points = backproject(depth, mask, demo.K, demo.T_world_camera)
            out[name] = describe(rgb, mask, points, plane.height_m(points))
    return out
