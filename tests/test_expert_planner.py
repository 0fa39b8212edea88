"""Plan generation on synthetic demos, scored against their ground truth (which the planner never reads)."""

from __future__ import annotations

import difflib
import json
import os
from pathlib import Path

import h5py
import numpy as np
import pytest

from okami_envs.human.demo_file import read_demo, read_ground_truth, write_demo
from okami_expert.plan import load_plan, save_plan
from okami_expert.planner import MasksMissing, Planner, PlanningFailed
from okami_expert.scoring import score_plan, true_steps


def _check(path, allow_spurious: int = 0):
    plan = Planner().plan_file(path)
    gt = read_ground_truth(path)
    sc = score_plan(plan, gt)
    assert sc.n_found == sc.n_true, (sc, plan.keyframes, [s["start_frame"] for s in true_steps(gt)])
    assert sc.n_spurious <= allow_spurious, sc
    assert sc.steps_right, sc.errors
    return plan, gt


def test_drawer_plan_preset_1(record_demo, tmp_path):
    path = record_demo("drawer", 1, 0)
    plan, gt = _check(path)
    assert [s.segment_type for s in plan.steps] == ["reach", "manipulation", "release"]
    assert plan.task_relevant_objects == ["cabinet"]
    # clouds in the world frame: the cabinet's points sit on the table, around its true position
    push = plan.steps[1]
    cloud = push.arrays["target_cloud_start"]
    assert len(cloud) > 100 and cloud[:, 2].min() > 0.99
    assert np.linalg.norm(np.median(cloud[:, :2], axis=0) - gt["traj_cabinet"][0][:2]) < 0.15
    # the static part is the cabinet without its drawer: none of it moved by the push's end
    static, end = push.arrays["target_static_start"], push.arrays["target_cloud_end"]
    moved_of_all = np.mean(np.min(np.linalg.norm(cloud[:, None] - end[None], axis=2), axis=1) > 0.015)
    moved_of_static = np.mean(np.min(np.linalg.norm(static[:, None] - end[None], axis=2), axis=1) > 0.015)
    assert moved_of_all > 0.05 and moved_of_static < 0.01 and len(static) > 0.5 * len(cloud)
    # each step's start clouds come from a frame at or before its start, recorded in the plan
    frames = plan.info["start_cloud_frames"]
    assert len(frames) == len(plan.steps)
    assert all(0 <= t <= s.start_frame for f, s in zip(frames, plan.steps, strict=True) for t in f.values())
    # human motion sliced per step
    assert push.arrays["joints_T_world"].shape == (push.n_frames, 52, 4, 4)
    assert push.arrays["hand_keypoints"].shape == (push.n_frames, 2, 21, 3)
    # the plan directory round-trips
    back = load_plan(save_plan(plan, tmp_path / "plan"))
    assert [s.summary() for s in back.steps] == [s.summary() for s in plan.steps]
    np.testing.assert_array_equal(back.steps[1].arrays["target_cloud_start"], cloud)


def test_salt_plan_preset_2_has_pour_reference(record_demo):
    plan, _ = _check(record_demo("salt", 2, 1))
    manip = [s for s in plan.steps if s.segment_type == "manipulation"]
    assert [(s.target_object, s.reference_object, s.relation) for s in manip] == [
        ("bottle", "bowl", "non-contact"),
        ("bottle", None, None),
    ]
    assert len(plan.steps[1].arrays["reference_cloud_end"]) > 20
    # the bottle moves as a whole (carried and put back): its "static part" is all of it
    np.testing.assert_array_equal(
        plan.steps[0].arrays["target_static_start"], plan.steps[0].arrays["target_cloud_start"]
    )
    assert sorted(plan.task_relevant_objects) == ["bottle", "bowl"]


def test_a_hand_hovering_over_a_flat_object_is_still_reaching_for_it(record_demo):
    """Snack bag, noise 1 (track and masks): the hand pausing above the bag hides most of it and mask
    noise erodes its rim in one frame, which made the unmoved bag's rim look moved and cut the reach before
    the descent (warping the descent with the plate); the reach now ends at the grasp, as in the exact demo."""
    plan, _ = _check(record_demo("snacks", 1, 0, noise=1.0, mask_noise=1.0))
    reach = plan.steps[0]
    assert reach.segment_type == "reach" and reach.target_object == "snacks"
    bag = reach.arrays["target_cloud_start"]
    hand_end = reach.arrays["hand_keypoints"][-1, 1].mean(axis=0)  # the right hand, (left, right) order
    assert hand_end[2] - bag[:, 2].max() < 0.08, (hand_end, bag[:, 2].max())


class _Clouds:
    """A stand-in for the planner's demo clouds: a bag carried onto a still plate (30 fps), hidden by the
    hand in the last frame of the carry (``hidden``) — as demonstrator 3's big hand hid the snack bag."""

    class demo:
        fps = 30.0

    def __init__(self, hidden: tuple[int, ...]) -> None:
        rng = np.random.default_rng(0)
        self.plate = rng.uniform([-0.1, -0.1, 1.0], [0.1, 0.1, 1.016], (200, 3))
        self.hidden = hidden

    def bag_at(self, t: int) -> np.ndarray:
        x = 0.4 - 0.4 * min(t, 20) / 20  # slides in over frames 0-20 and stays, 3 cm above the plate's top
        return np.random.default_rng(t).uniform([x - 0.06, -0.03, 1.04], [x + 0.06, 0.03, 1.08], (40, 3))

    def get(self, name: str, t: int, clean: bool = True) -> np.ndarray:
        if name == "plate":
            return self.plate
        return np.zeros((0, 3)) if t in self.hidden else self.bag_at(t)

    def moved_share(self, name: str, a: int, b: int, moved_m: float) -> float:
        return 0.0 if name == "plate" else 1.0


def test_a_target_hidden_at_the_end_of_its_carry_is_related_where_last_seen():
    """The end relation of a carry whose target the hand hides in its last frames (masks flicker from frame
    to frame) is read at the last frame before that sees it; hidden longer than the look-back (0.35 s),
    or before the carry ends, there is nothing to read."""
    planner = Planner()
    names = ["bag", "plate"]
    assert planner._end_relation("bag", 0, 30, _Clouds(hidden=()), names) == "plate"
    assert planner._end_relation("bag", 0, 30, _Clouds(hidden=(30, 29)), names) == "plate"
    assert planner._end_relation("bag", 0, 30, _Clouds(hidden=tuple(range(15, 31))), names) is None
    assert planner._end_relation("bag", 0, 10, _Clouds(hidden=()), names) is None  # not over it yet at frame 10


def test_a_demo_without_masks_says_how_to_supply_them(record_demo, tmp_path):
    demo = read_demo(record_demo("drawer", 1, 0))
    demo.instance_ids = demo.id_to_name = None
    path = write_demo(tmp_path / "nomasks.hdf5", demo)
    with pytest.raises(MasksMissing, match="instance_ids.*Grounded-SAM"):
        Planner().plan_file(path)


def test_the_planner_never_reads_ground_truth(record_demo, tmp_path):
    """Scrambling the ground-truth group leaves the plan unchanged."""
    src = record_demo("drawer", 1, 0)
    dst = tmp_path / "scrambled.hdf5"
    dst.write_bytes(src.read_bytes())
    with h5py.File(dst, "a") as f:
        del f["ground_truth"]
        f.create_group("ground_truth").attrs["steps"] = "[]"
    a, b = Planner().plan_file(src), Planner().plan_file(dst)
    assert [s.summary() for s in a.steps] == [s.summary() for s in b.steps]


@pytest.mark.slow
@pytest.mark.parametrize("task", ["drawer", "salt"])
@pytest.mark.parametrize("preset", [1, 2, 3])
@pytest.mark.parametrize("seed, distractors, noise", [(21, 0, 0.0), (22, 4, 1.0)])
def test_plans_on_unseen_layouts_demonstrators_clutter_and_noise(record_demo, task, preset, seed, distractors, noise):
    path = record_demo(task, preset, seed, distractors=distractors, noise=noise)
    knocked = read_ground_truth(path).get("disturbed_distractors", [])
    # the person's hand knocked clutter over (the ground truth's steps do not know): the task's own steps must
    # still be there
    if knocked:
        plan = Planner().plan_file(path)
        mine = [
            (s.segment_type, s.target_object, s.reference_object)
            for s in plan.steps
            if not s.target_object.startswith("distractor")
        ]
        truth = [
            (s["segment_type"], s["target_object"], s["reference_object"]) for s in true_steps(read_ground_truth(path))
        ]
        assert [t for t in truth if t[0] == "manipulation"] == [t for t in mine if t[0] == "manipulation"], (
            mine,
            truth,
        )
        return
    plan, _ = _check(path)
    assert not any(n.startswith("distractor") for n in plan.task_relevant_objects)


GOLDEN = Path(__file__).parent / "golden"


def _digest(plan) -> dict:
    """What a plan decides, without timings or arrays: its steps and which objects are task-relevant."""
    return {"steps": [s.summary() for s in plan.steps], "task_relevant": plan.task_relevant_objects}


@pytest.mark.parametrize(("task", "preset", "seed"), [("drawer", 1, 0), ("salt", 1, 0)])
def test_plans_of_the_bundled_demos_match_their_golden_files(record_demo, task, preset, seed):
    """A planner change that moves a keyframe or relabels a step shows here as a diff. After a deliberate
    change, rewrite the files with ``OKAMI_UPDATE_GOLDEN=1 pytest tests/test_expert_planner.py -k golden``."""
    got = _digest(Planner().plan_file(record_demo(task, preset, seed)))
    path = GOLDEN / f"plan_{task}_d{preset}_s{seed}.json"
    if os.environ.get("OKAMI_UPDATE_GOLDEN"):
        path.write_text(json.dumps(got, indent=2) + "\n")
    assert path.exists(), f"no golden file {path}: write it with OKAMI_UPDATE_GOLDEN=1"
    want = json.loads(path.read_text())
    assert got == want, "".join(
        difflib.unified_diff(
            json.dumps(want, indent=2).splitlines(True),
            json.dumps(got, indent=2).splitlines(True),
            str(path),
            "this planner",
        )
    )


def test_a_demo_in_which_nothing_moves_is_refused(record_demo):
    """The first frame held for a second: no step, no task-relevant object, an error naming the file."""
    from dataclasses import replace

    demo = read_demo(record_demo("drawer", 1, 0))
    hold = lambda a: np.repeat(a[:1], 30, axis=0)  # noqa: E731
    still = replace(
        demo,
        rgb=hold(demo.rgb),
        depth_m=hold(demo.depth_m),
        instance_ids=hold(demo.instance_ids),
        joints_T_world=hold(demo.joints_T_world),
        hand_keypoints=hold(demo.hand_keypoints),
    )
    with pytest.raises(PlanningFailed, match=r"still\.hdf5: no (step|task-relevant object) found"):
        Planner().plan(still, source="still.hdf5")


def test_the_plan_records_how_each_object_looks(plans):
    """Colour and size from the demo's first frame, for vision to find the object at test time."""
    from okami_expert.appearance import Appearance

    plan = plans("salt")
    bowl = Appearance.from_json(plan.objects["bowl"]["appearance"])
    bottle = Appearance.from_json(plan.objects["bottle"]["appearance"])
    assert 0.03 < bowl.height_m < 0.07 and bowl.width_m > 0.1, "a wide, low bowl"
    assert bottle.height_m > 0.09 and bottle.width_m < 0.07, "a tall, narrow bottle"


@pytest.mark.parametrize("noise", [0.0, 1.0])
def test_a_two_hand_demo_gives_each_hand_its_role(record_demo, tmp_path, noise):
    """Bagging: one hand opens the bag while the other reaches for the chips (the same frames), then holds it
    while the other carries the chips in. The plan has one step with both arms, each with its own role and
    clouds, and one-arm steps around it; the holding arm's steps frame the other's."""
    path = record_demo("bagging", 1, 0, noise=noise, mask_noise=noise)
    plan = Planner().plan_file(path)
    got = [(s.segment_type, s.moving_arm, s.target_object, s.reference_object) for s in plan.steps]
    assert got == [
        ("reach", "left", "bag", None),
        ("manipulation", "both", "bag", None),
        ("reach", "right", "chips", None),
        ("manipulation", "right", "chips", "bag"),
        ("release", "right", "chips", None),
        ("release", "left", "bag", None),
    ], got
    both = plan.steps[1]
    assert {k: (r.segment_type, r.target_object) for k, r in both.arm_roles.items()} == {
        "left": ("manipulation", "bag"),
        "right": ("reach", "chips"),
    }
    assert len(both.arrays["right_target_cloud_start"]) > 20 and len(both.arrays["left_target_cloud_start"]) > 100
    # the two-hand step is where the demo had both hands at once
    truth = [s for s in read_ground_truth(path)["steps"] if s["kind"] == "push"][0]
    overlap = min(both.end_frame, truth["end_frame"]) - max(both.start_frame, truth["start_frame"])
    assert overlap > 0.7 * (truth["end_frame"] - truth["start_frame"])
    # the roles and their clouds survive saving, and mirroring swaps them
    back = load_plan(save_plan(plan, tmp_path / "plan"))
    assert [s.summary() for s in back.steps] == [s.summary() for s in plan.steps]
    np.testing.assert_array_equal(
        back.steps[1].arrays["right_target_cloud_start"], both.arrays["right_target_cloud_start"]
    )
    from okami_expert.plan import mirror_plan

    m = mirror_plan(plan).steps[1]
    assert m.arm_roles["right"].target_object == "bag" and m.arm_roles["left"].target_object == "chips"
    np.testing.assert_allclose(
        m.arrays["left_target_cloud_start"][:, 1], -both.arrays["right_target_cloud_start"][:, 1], atol=1e-6
    )
