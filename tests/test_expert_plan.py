"""The plan directory format: round trip, and clear errors on what is wrong."""

from __future__ import annotations

import json

import numpy as np
import pytest

from okami_expert.plan import Plan, PlanError, PlanStep, load_plan, save_plan


def _step_arrays(n: int, reference: bool) -> dict[str, np.ndarray]:
    cloud = np.ones((5, 3), np.float32)
    out = {
        "target_cloud_start": cloud,
        "target_cloud_end": cloud,
        "joints_T_world": np.tile(np.eye(4, dtype=np.float32), (n, 52, 1, 1)),
        "hand_keypoints": np.zeros((n, 2, 21, 3), np.float32),
    }
    if reference:
        out["reference_cloud_start"] = cloud
    return out


def _plan():
    s0 = PlanStep(0, 9, "reach", "right", "bottle")
    s0.arrays = _step_arrays(10, reference=False)
    s1 = PlanStep(10, 30, "manipulation", "right", "bottle", "bowl", "non-contact")
    s1.arrays = _step_arrays(21, reference=True)
    demo = {
        "path": "x.hdf5",
        "fps": 30.0,
        "n_frames": 31,
        "task": "salt",
        "K": np.eye(3).tolist(),
        "T_world_camera": np.eye(4).tolist(),
        "image_size_px": [320, 240],
    }
    return Plan(
        [s0, s1],
        demo=demo,
        objects={"bottle": {"id": 3, "relevant": True}},
        arrays={"hand_speed_m_s": np.zeros((31, 2), np.float32)},
    )


def test_round_trip(tmp_path):
    d = save_plan(_plan(), tmp_path / "p")
    doc = json.loads((d / "plan.json").read_text())
    assert doc["steps"][1] == {
        "start_frame": 10,
        "end_frame": 30,
        "segment_type": "manipulation",
        "moving_arm": "right",
        "target_object": "bottle",
        "reference_object": "bowl",
        "relation": "non-contact",
    }
    assert doc["steps"][0]["reference_object"] is None and doc["keyframes"] == [0, 10]
    back = load_plan(d)
    assert back.steps[1].arrays["target_cloud_start"].shape == (5, 3) and "joints_T_world" in back.steps[1].arrays
    assert back.arrays["hand_speed_m_s"].shape == (31, 2) and back.task_relevant_objects == ["bottle"]
    assert not list(d.glob("*partial*"))


def test_errors_name_the_problem(tmp_path):
    with pytest.raises(PlanError, match="no plan.json"):
        load_plan(tmp_path)
    d = save_plan(_plan(), tmp_path / "p")
    doc = json.loads((d / "plan.json").read_text())
    doc["version"] = 99
    (d / "plan.json").write_text(json.dumps(doc))
    with pytest.raises(PlanError, match="version 99"):
        load_plan(d)
    doc["version"] = 1
    doc["steps"][0]["segment_type"] = "dance"
    (d / "plan.json").write_text(json.dumps(doc))
    with pytest.raises(PlanError, match=r"steps\[0\]"):
        load_plan(d)
    with pytest.raises(ValueError, match="moving_arm"):
        PlanStep(0, 1, "reach", "middle", "x")


def _broken(tmp_path, edit_doc=None, edit_arrays=None):
    d = save_plan(_plan(), tmp_path / "p")
    if edit_doc is not None:
        doc = json.loads((d / "plan.json").read_text())
        (d / "plan.json").write_text(json.dumps(edit_doc(doc)))
    if edit_arrays is not None:
        with np.load(d / "arrays.npz") as z:
            arrays = {k: z[k] for k in z.files}
        edit_arrays(arrays)
        np.savez(d / "arrays.npz", **arrays)
    return d


@pytest.mark.parametrize(
    ("edit_doc", "match"),
    [
        (lambda doc: [doc], r"expected a JSON object .* got a list"),
        (lambda doc: {k: v for k, v in doc.items() if k != "demo"}, r"'demo' must be an object"),
        (
            lambda doc: {**doc, "demo": {k: v for k, v in doc["demo"].items() if k != "T_world_camera"}},
            r"demo.T_world_camera is missing",
        ),
        (lambda doc: {**doc, "demo": {**doc["demo"], "K": [[1, 0], [0, 1]]}}, r"demo.K .*shape \(3, 3\)"),
        (lambda doc: {**doc, "demo": {**doc["demo"], "fps": 0}}, r"demo.fps .*positive"),
        (lambda doc: {**doc, "steps": []}, r"'steps' must be a non-empty list"),
        (lambda doc: {**doc, "objects": ["bottle"]}, r"'objects' must be an object"),
    ],
)
def test_a_malformed_plan_json_is_refused_at_load_naming_the_field(tmp_path, edit_doc, match):
    with pytest.raises(PlanError, match=match):
        load_plan(_broken(tmp_path, edit_doc=edit_doc))


def _drop(key):
    return lambda a: a.pop(key)


def _reshape(key, shape):
    def edit(a):
        a[key] = np.zeros(shape, np.float32)

    return edit


@pytest.mark.parametrize(
    ("edit_arrays", "match"),
    [
        (_drop("step1_joints_T_world"), r"step1_joints_T_world is missing; expected shape \(21, 52, 4, 4\)"),
        (_drop("step1_reference_cloud_start"), r"step1_reference_cloud_start is missing"),
        (
            _reshape("step0_hand_keypoints", (9, 2, 21, 3)),
            r"step0_hand_keypoints has shape \(9, 2, 21, 3\); expected \(10, 2, 21, 3\)",
        ),
        (
            _reshape("step0_target_cloud_start", (5, 2)),
            r"step0_target_cloud_start has shape \(5, 2\); expected \('N', 3\)",
        ),
        (
            lambda a: a.update(step0_target_cloud_end=np.full((4, 3), np.nan, np.float32)),
            r"step0_target_cloud_end must be finite",
        ),
    ],
)
def test_a_plan_missing_or_misshaping_an_array_is_refused_at_load(tmp_path, edit_arrays, match):
    with pytest.raises(PlanError, match=match):
        load_plan(_broken(tmp_path, edit_arrays=edit_arrays))


def test_arm_roles_need_both_arms():
    from okami_expert.plan import ArmRole, PlanStep

    reach = ArmRole("reach", "chips")
    with pytest.raises(ValueError, match="arm_roles need moving_arm 'both'"):
        PlanStep(0, 5, "manipulation", "left", "bag", arm_roles={"left": reach, "right": reach})
    with pytest.raises(ValueError, match="one role per arm"):
        PlanStep(0, 5, "manipulation", "both", "bag", arm_roles={"right": reach})
    with pytest.raises(ValueError, match="segment_type"):
        ArmRole("wave", "bag")
    s = PlanStep(
        0, 5, "manipulation", "both", "bag", arm_roles={"left": ArmRole("manipulation", "bag"), "right": reach}
    )
    assert s.role("right") == reach and s.role("left").target_object == "bag"
    assert "arm_roles" not in PlanStep(0, 5, "reach", "left", "bag").summary()  # one-arm plans read as before
