"""The OKAMI expert end to end (one short episode per case), the mirror-image plan, clean stops."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from okami_expert.expert import OkamiExpert
from okami_expert.plan import mirror_plan
from okami_expert.planner import Planner


@pytest.fixture(scope="module")
def drawer_plan(record_demo):
    return Planner().plan_file(record_demo("drawer", 1, 0))


def _episode(env, expert, seed, max_steps=200):
    obs, info = env.reset(seed=seed)
    expert.reset(obs)
    for _ in range(max_steps):
        a = expert.act(obs)
        assert a.shape == (26,) and np.all(np.isfinite(a))
        obs, _, terminated, _, info = env.step(a)
        if terminated or (expert.done and expert.reason != "plan complete"):
            break
    return info


def test_okami_without_vision_closes_the_drawer(drawer_env, drawer_plan):
    expert = OkamiExpert(drawer_plan, drawer_env, vision=False)
    info = _episode(drawer_env, expert, seed=0)
    assert info["is_success"], (info["drawer_open_m"], expert.reason)
    assert expert.ik_calls > 0 and expert.ik_time_s / expert.ik_calls < 0.02


def test_a_layout_on_the_other_side_uses_the_mirrored_plan(drawer_env, drawer_plan):
    """Seed 1 puts the cabinet on the robot's left; the demo used the right hand."""
    expert = OkamiExpert(drawer_plan, drawer_env, vision=False)
    drawer_env.reset(seed=1)
    side = "left" if drawer_env.unwrapped.object_pose("cabinet")[1, 3] > 0 else "right"
    info = _episode(drawer_env, expert, seed=1)
    assert expert.plan.steps[0].moving_arm == side
    assert info["is_success"] or expert.reason, "ends with success or a stated reason"


def test_mirroring_twice_is_the_identity(drawer_plan):
    back = mirror_plan(mirror_plan(drawer_plan))
    for a, b in zip(drawer_plan.steps, back.steps):
        assert a.moving_arm == b.moving_arm
        for k in a.arrays:
            np.testing.assert_allclose(a.arrays[k], b.arrays[k], atol=1e-6)
    m = mirror_plan(drawer_plan)
    assert m.steps[0].moving_arm != drawer_plan.steps[0].moving_arm
    np.testing.assert_allclose(m.steps[0].arrays["target_cloud_start"][:, 1], -drawer_plan.steps[0].arrays["target_cloud_start"][:, 1], atol=1e-6)


def test_an_object_out_of_sight_ends_the_episode_cleanly(drawer_env, drawer_plan):
    expert = OkamiExpert(drawer_plan, drawer_env, vision=True)
    obs, _ = drawer_env.reset(seed=0)
    expert.reset(obs)
    e = drawer_env.unwrapped
    e.set_object_pose("cabinet", np.array([3.0, 3.0, 0.0]), 0.0)  # far outside the head camera's view
    mujoco.mj_forward(e.model, e.data)
    a = expert.act(obs)
    assert expert.done and "not visible" in expert.reason, expert.reason
    assert a.shape == (26,)
