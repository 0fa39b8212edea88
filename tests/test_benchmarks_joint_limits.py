"""benchmarks/joint_limits.py: what counts as at a limit, and the per-step shares it reports."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.fixture(scope="module")
def jl(load_benchmark):
    return load_benchmark("joint_limits")


def test_a_joint_is_at_a_limit_within_the_margin_of_either_end(jl):
    limits = np.array([[-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0], [0.0, 2.0]])
    q = np.array([-0.99, 0.0, 0.985, 1.5])
    assert jl.at_limits(q, limits).tolist() == [True, False, True, False]


def test_shares_are_split_by_outcome_and_name_the_commonest_joint(jl):
    ok = {"success": True, "steps": {1: {"control_steps": 10, "at_limit": 2, "joints": {"r_shoulder_roll": 2}}}}
    bad = {
        "success": False,
        "steps": {
            1: {"control_steps": 10, "at_limit": 6, "joints": {"r_shoulder_roll": 5, "r_elbow": 1}},
            2: {"control_steps": 5, "at_limit": 0, "joints": {}},
        },
    }
    rows = jl.summarise([ok, bad])
    assert rows[0] == {"step": 1, "successes": 0.2, "failures": 0.6, "joint": "r_shoulder_roll"}
    assert rows[1] == {"step": 2, "successes": None, "failures": 0.0, "joint": "—"}
