"""The plan directory format: round trip, and clear errors on what is wrong."""

from __future__ import annotations

import json

import numpy as np
import pytest

from okami_expert.plan import Plan, PlanError, PlanStep, load_plan, save_plan


def _plan():
    s0 = PlanStep(0, 9, "reach", "right", "bottle")
    s1 = PlanStep(10, 30, "manipulation", "right", "bottle", "bowl", "non-contact")
    s1.arrays = {"target_cloud_start": np.ones((5, 3), np.float32), "joints_T_world": np.zeros((21, 52, 4, 4), np.float32)}
    return Plan([s0, s1], demo={"path": "x.hdf5", "fps": 30.0, "n_frames": 31}, objects={"bottle": {"id": 3, "relevant": True}},
                arrays={"hand_speed_m_s": np.zeros((31, 2), np.float32)})


def test_round_trip(tmp_path):
    d = save_plan(_plan(), tmp_path / "p")
    doc = json.loads((d / "plan.json").read_text())
    assert doc["steps"][1] == {"start_frame": 10, "end_frame": 30, "segment_type": "manipulation", "moving_arm": "right",
                               "target_object": "bottle", "reference_object": "bowl", "relation": "non-contact"}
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
