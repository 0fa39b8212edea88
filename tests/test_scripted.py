"""The tasks can really be done through physics: scripted joint-space motions (IK on ground truth)."""

from __future__ import annotations

import pytest

import okami_envs
from okami_envs import scripted
from okami_envs.tasks import salt as salt_task


@pytest.mark.parametrize("seed", [0, 7])
def test_fist_closes_the_drawer(drawer_env, seed):
    env = drawer_env
    env.reset(seed=seed)
    start = env.task.drawer_open_m(env.data)
    ok, info, _ = scripted.run_script(env, scripted.drawer_script(env))
    assert start >= 0.10 and ok and info["drawer_open_m"] <= 0.01


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(1, 6))
def test_fist_closes_the_drawer_more_layouts(drawer_env, seed):
    env = drawer_env
    env.reset(seed=100 + seed)
    ok, _, _ = scripted.run_script(env, scripted.drawer_script(env))
    assert ok


def _pour(env, seed):
    env.reset(seed=seed)
    script = scripted.SaltScript(env)
    info = {}
    lifted = False
    bottle = env.model.body("bottle").id
    while not script.done:
        _, _, _, _, info = env.step(script.act(env))
        lifted |= env.data.xpos[bottle][2] > 1.10  # bottle bottom 10 cm above the table
    return lifted, info


def test_hand_grasps_carries_and_pours_salt(salt_env):
    lifted, info = _pour(salt_env, seed=1)
    assert lifted, "the Inspire hand must hold the bottle off the table"
    assert info["grains_in_bowl"] >= salt_task.MIN_GRAINS_IN_BOWL and info["is_success"]


@pytest.mark.slow
def test_scripted_pour_over_many_layouts():
    env = okami_envs.make_env("salt", obs_type="state")
    results = [_pour(env, seed)[1]["is_success"] for seed in range(10)]
    env.close()
    assert sum(results) >= 6, results
