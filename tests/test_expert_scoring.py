"""Scoring: ground-truth subgoals merge into plan steps; keyframes match one-to-one within tolerance."""

from __future__ import annotations

from okami_expert.plan import Plan, PlanStep
from okami_expert.scoring import score_plan, true_steps

GT = {
    "steps": [
        {
            "kind": "reach",
            "segment": "reach",
            "side": "right",
            "target": "bottle",
            "reference": None,
            "start_frame": 9,
            "end_frame": 30,
        },
        {
            "kind": "grasp",
            "segment": "reach",
            "side": "right",
            "target": "bottle",
            "reference": None,
            "start_frame": 31,
            "end_frame": 50,
        },
        {
            "kind": "transport",
            "segment": "manipulation",
            "side": "right",
            "target": "bottle",
            "reference": "bowl",
            "start_frame": 51,
            "end_frame": 90,
        },
        {
            "kind": "transport",
            "segment": "manipulation",
            "side": "right",
            "target": "bottle",
            "reference": None,
            "start_frame": 91,
            "end_frame": 120,
        },
        {
            "kind": "release",
            "segment": "release",
            "side": "right",
            "target": "bottle",
            "reference": None,
            "start_frame": 121,
            "end_frame": 140,
        },
    ]
}


def _plan(starts, refs=("bowl", None)):
    kinds = [("reach", None), ("manipulation", refs[0]), ("manipulation", refs[1]), ("release", None)]
    ends = [s - 1 for s in starts[1:]] + [150]
    return Plan(
        [PlanStep(a, b, k, "right", "bottle", r) for a, b, (k, r) in zip(starts, ends, kinds, strict=True)],
        demo={},
        objects={},
    )


def test_true_steps_merge_subgoals():
    t = true_steps(GT)
    assert [(s["segment_type"], s["reference_object"], s["start_frame"]) for s in t] == [
        ("reach", None, 9),
        ("manipulation", "bowl", 51),
        ("manipulation", None, 91),
        ("release", None, 121),
    ]


def test_perfect_and_shifted_plans():
    sc = score_plan(_plan([0, 52, 90, 121]), GT)
    assert (sc.n_found, sc.n_true, sc.n_spurious, sc.steps_right) == (3, 3, 0, True) and sorted(sc.offsets) == [
        -1,
        0,
        1,
    ]
    sc = score_plan(_plan([0, 58, 90, 121]), GT)  # 7 frames late: missed, and spurious
    assert (sc.n_found, sc.n_spurious) == (2, 1)
    sc = score_plan(_plan([0, 51, 91, 121], refs=(None, None)), GT)
    assert not sc.steps_right and "reference_object" in sc.errors[0]


def test_subgoals_of_both_hands_over_the_same_frames_are_one_two_hand_true_step():
    from okami_expert.plan import ArmRole, Plan, PlanStep
    from okami_expert.scoring import score_plan, true_steps

    def sg(side, segment, target, a, e, ref=None):
        return {"side": side, "segment": segment, "target": target, "reference": ref, "start_frame": a, "end_frame": e}

    gt = {
        "steps": [
            sg("left", "reach", "bag", 0, 9),
            sg("left", "manipulation", "bag", 10, 19),
            sg("right", "reach", "chips", 10, 19),
            sg("right", "reach", "chips", 20, 29),
            sg("right", "manipulation", "chips", 30, 39, "bag"),
        ]
    }
    truth = true_steps(gt)
    assert [(t["segment_type"], t["moving_arm"], t["target_object"]) for t in truth] == [
        ("reach", "left", "bag"),
        ("manipulation", "both", "bag"),
        ("reach", "right", "chips"),
        ("manipulation", "right", "chips"),
    ]
    assert truth[1]["arm_roles"] == {"left": ("manipulation", "bag", None), "right": ("reach", "chips", None)}
    roles = {"left": ArmRole("manipulation", "bag"), "right": ArmRole("reach", "chips")}
    steps = [
        PlanStep(0, 9, "reach", "left", "bag"),
        PlanStep(10, 19, "manipulation", "both", "bag", arm_roles=roles),
        PlanStep(20, 29, "reach", "right", "chips"),
        PlanStep(30, 39, "manipulation", "right", "chips", "bag"),
    ]
    plan = Plan(steps=steps, demo={}, objects={})
    assert score_plan(plan, gt).steps_right
    steps[1].arm_roles = {"left": ArmRole("manipulation", "bag"), "right": ArmRole("reach", "bag")}
    assert any("arm_roles" in e for e in score_plan(plan, gt).errors)
