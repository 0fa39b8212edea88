"""The tasks can really be done through physics: scripted joint-space motions (IK on ground truth)."""

from __future__ import annotations

import pytest

import okami_envs
from okami_envs.rollout import Outcome, rollout
from okami_envs.scripted import ScriptedPolicy
from okami_envs.tasks import salt as salt_task


@pytest.mark.parametrize("seed", [0, 7])
def test_fist_closes_the_drawer(drawer_env, seed):
    env = drawer_env
    opened = []
    e = rollout(env, ScriptedPolicy(env), seed, on_step=lambda t, obs, a, info: opened.append(info["drawer_open_m"]))
    assert opened[0] >= 0.095 and e.outcome is Outcome.SUCCESS and e.final_info["drawer_open_m"] <= 0.01


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(1, 6))
def test_fist_closes_the_drawer_more_layouts(drawer_env, seed):
    assert rollout(drawer_env, ScriptedPolicy(drawer_env), 100 + seed).success


@pytest.mark.parametrize("seed", [0, 7])
def test_hooked_fingers_close_the_laptop(laptop_env, seed):
    env = laptop_env
    angles = []
    e = rollout(env, ScriptedPolicy(env), seed, on_step=lambda t, obs, a, info: angles.append(info["lid_angle_deg"]))
    assert angles[0] >= 95.0 and e.outcome is Outcome.SUCCESS and e.final_info["lid_angle_deg"] < 5.0


@pytest.mark.slow
def test_scripted_laptop_over_many_layouts():
    env = okami_envs.make_env("laptop", obs_type="state")
    results = [rollout(env, ScriptedPolicy(env), seed).success for seed in range(100, 120)]
    env.close()
    assert sum(results) >= 18, results


def _pour(env, seed):
    bottle = env.model.body("bottle").id
    lifted = []  # bottle bottom 10 cm above the table at some step
    e = rollout(
        env, ScriptedPolicy(env), seed, on_step=lambda t, obs, a, info: lifted.append(env.data.xpos[bottle][2] > 1.10)
    )
    return any(lifted), e


def test_hand_grasps_carries_and_pours_salt(salt_env):
    lifted, e = _pour(salt_env, seed=1)
    assert lifted, "the Inspire hand must hold the bottle off the table"
    assert e.final_info["grains_in_bowl"] >= salt_task.MIN_GRAINS_IN_BOWL and e.success


def test_a_script_that_played_out_without_success_is_policy_done(drawer_env):
    """Stepping on after the script, the drawer stays open: the episode ends at the time limit as POLICY_DONE."""
    env = drawer_env
    policy = ScriptedPolicy(env)
    e = rollout(
        env, policy, 0, max_steps=250, on_step=lambda t, obs, a, info: env.task.set_drawer_open_m(env.data, 0.12)
    )
    assert e.outcome is Outcome.POLICY_DONE and e.steps == 250 and not e.success and policy.reason == "script complete"


@pytest.mark.slow
def test_scripted_pour_over_many_layouts():
    env = okami_envs.make_env("salt", obs_type="state")
    results = [_pour(env, seed)[1].success for seed in range(10)]
    env.close()
    assert sum(results) >= 6, results


@pytest.mark.parametrize("seed", [0, 7])
def test_a_grasp_from_above_puts_the_toy_in_the_basket(toy_env, seed):
    env = toy_env
    heights = []
    e = rollout(env, ScriptedPolicy(env), seed, on_step=lambda t, obs, a, info: heights.append(info["toy_height_m"]))
    assert max(heights) > 0.1, "the hand must hold the toy well off the table"
    assert e.outcome is Outcome.SUCCESS and e.final_info["toy_in_basket_share"] > 0.5


@pytest.mark.slow
def test_scripted_toy_over_many_layouts():
    env = okami_envs.make_env("toy", obs_type="state")
    results = [rollout(env, ScriptedPolicy(env), seed).success for seed in range(100, 120)]
    env.close()
    assert sum(results) >= 14, results


@pytest.mark.parametrize("seed", [0, 3])
def test_a_grasp_from_above_lays_the_snacks_on_the_plate(snacks_env, seed):
    env = snacks_env
    heights = []
    e = rollout(env, ScriptedPolicy(env), seed, on_step=lambda t, obs, a, info: heights.append(info["snacks_height_m"]))
    assert max(heights) > 0.08, "the hand must hold the bag well off the table"
    assert e.outcome is Outcome.SUCCESS and e.final_info["snacks_on_plate_share"] > 0.5


@pytest.mark.slow
def test_scripted_snacks_over_many_layouts():
    env = okami_envs.make_env("snacks", obs_type="state")
    results = [rollout(env, ScriptedPolicy(env), seed).success for seed in range(100, 120)]
    env.close()
    assert sum(results) >= 11, results  # 13/20 measured: bags near the midline slip out as the hand closes


@pytest.mark.parametrize("seed", [0, 7])
def test_scripted_bagging_holds_the_mouth_open_and_puts_the_chips_in(bagging_env, seed):
    """One hand lifts the flap's handle and holds the mouth open while the other drops the chips in (success
    ends the episode there)."""
    env = bagging_env
    flap, held_open_while_dropping = [], []

    def on_step(t, obs, a, info):
        flap.append(info["flap_angle_deg"])
        if info["chips_in_bag_share"] > 0 and not held_open_while_dropping:
            held_open_while_dropping.append(info["flap_angle_deg"])

    e = rollout(env, ScriptedPolicy(env), seed, on_step=on_step)
    assert max(flap) > 50.0 and held_open_while_dropping[0] > 45.0
    assert e.outcome is Outcome.SUCCESS and e.final_info["chips_in_bag_share"] > 0.9


@pytest.mark.slow
def test_scripted_bagging_over_many_layouts():
    env = okami_envs.make_env("bagging", obs_type="state")
    results = [rollout(env, ScriptedPolicy(env), seed).success for seed in range(100, 120)]
    env.close()
    assert sum(results) >= 14, results  # 16/20 measured: the misses drop the chips on the flap or the rim
