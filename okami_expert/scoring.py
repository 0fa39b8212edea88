"""Scoring a plan against a synthetic demo's ground truth (tests and benchmarks only).

The ground truth lists the demonstrator's subgoals (reach, grasp, transport, tilt, push, release …),
each tagged with its plan segment (reach / manipulation / release), target and reference. A plan
step is a run of consecutive subgoals with the same (segment, target, reference): the salt demo's
two reaches and the grasp are one *reach* step, lifting, carrying, pouring and tilting back are one
*manipulation bottle → bowl* step, carrying back and setting down one *manipulation bottle* step,
then the *release*. The true keyframes are the first frames of those steps after the first.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from okami_expert.plan import Plan

LEAD_RANK: dict[str, int] = {"manipulation": 0, "release": 1, "reach": 2}
"""Which of two hands acting at once a step is named after (as the planner names it): the one manipulating,
else the one letting go."""


def true_steps(gt: dict[str, Any]) -> list[dict[str, Any]]:
    """The ground-truth plan steps: subgoals of the two hands over the same frames as one step (arm 'both',
    named after the leading hand, ``arm_roles`` each hand's (segment, target, reference)), then consecutive
    steps merged by (segment, target, reference, arm)."""
    groups: list[list[dict[str, Any]]] = []
    for s in gt["steps"]:
        if groups and (groups[-1][0]["start_frame"], groups[-1][0]["end_frame"]) == (s["start_frame"], s["end_frame"]):
            groups[-1].append(s)
        else:
            groups.append([s])
    out: list[dict[str, Any]] = []
    for g in groups:
        lead = min(g, key=lambda s: LEAD_RANK[s["segment"]])
        arm = "both" if len(g) > 1 else lead["side"]
        key = (lead["segment"], lead["target"], lead["reference"], arm)
        roles = {s["side"]: (s["segment"], s["target"], s["reference"]) for s in g} if len(g) > 1 else {}
        last = out[-1] if out else None
        if (
            last
            and (last["segment_type"], last["target_object"], last["reference_object"], last["moving_arm"]) == key
            and not roles
        ):
            last["end_frame"] = g[0]["end_frame"]
        else:
            out.append(
                {
                    "segment_type": key[0],
                    "target_object": key[1],
                    "reference_object": key[2],
                    "start_frame": g[0]["start_frame"],
                    "end_frame": g[0]["end_frame"],
                    "moving_arm": arm,
                    "arm_roles": roles,
                }
            )
    return out


@dataclass
class PlanScore:
    n_true: int  # true interior boundaries
    n_found: int  # of those, matched by a plan keyframe within the tolerance
    n_spurious: int  # plan keyframes matching no true boundary
    offsets: list[int]  # plan − true frame of each match
    steps_right: bool  # same number of steps, and every step's segment, target and reference right
    errors: list[str]

    @property
    def recall(self) -> float:
        return self.n_found / self.n_true if self.n_true else 1.0


def score_plan(plan: Plan, gt: dict[str, Any], tolerance: int = 5) -> PlanScore:
    """Match plan keyframes to true boundaries one-to-one (nearest first) within ``tolerance`` frames."""
    truth = true_steps(gt)
    tb = [s["start_frame"] for s in truth[1:]]
    pk = plan.keyframes[1:]
    pairs = sorted((abs(p - t), i, j) for i, t in enumerate(tb) for j, p in enumerate(pk) if abs(p - t) <= tolerance)
    used_t, used_p, offsets = set(), set(), []
    for _, i, j in pairs:
        if i not in used_t and j not in used_p:
            used_t.add(i)
            used_p.add(j)
            offsets.append(pk[j] - tb[i])
    errors = []
    if len(plan.steps) != len(truth):
        errors.append(
            f"{len(plan.steps)} steps, expected {len(truth)}: "
            f"{[(s.segment_type, s.target_object, s.reference_object) for s in plan.steps]} vs "
            f"{[(s['segment_type'], s['target_object'], s['reference_object']) for s in truth]}"
        )
    else:
        for k, (p, t) in enumerate(zip(plan.steps, truth, strict=False)):
            for f in ("segment_type", "target_object", "reference_object", "moving_arm"):
                if getattr(p, f) != t[f]:
                    errors.append(f"step {k} {f}: {getattr(p, f)!r}, expected {t[f]!r}")
            roles = {side: (r.segment_type, r.target_object, r.reference_object) for side, r in p.arm_roles.items()}
            if t["arm_roles"] and roles != t["arm_roles"]:
                errors.append(f"step {k} arm_roles: {roles}, expected {t['arm_roles']}")
    return PlanScore(len(tb), len(used_t), len(pk) - len(used_p), offsets, not errors, errors)
