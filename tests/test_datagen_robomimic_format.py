"""The robomimic-style HDF5 of a run: its layout and attributes, and states that replay in the env."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest

import okami_envs
from okami_envs.rollout import max_steps_of


def test_layout_and_attributes(generated_drawer):
    out, summary = generated_drawer
    with h5py.File(out / "robomimic.hdf5", "r") as f:
        data = f["data"]
        assert data.attrs["total"] == data.attrs["num_samples"] == summary["frames_kept"]
        env_args = json.loads(data.attrs["env_args"])
        assert env_args["env_name"] == "OkamiDrawer-v0" and env_args["env_kwargs"]["task"] == "drawer"
        assert "<mujoco" in data.attrs["model_file"]
        assert sorted(data) == [f"demo_{i}" for i in range(summary["kept"])]
        for i, seed in enumerate(summary["seeds_kept"]):
            d = data[f"demo_{i}"]
            n = int(d.attrs["num_samples"])
            assert d.attrs["seed"] == seed
            assert d["obs/robotview_rgb"].shape == (n, 224, 224, 3) and d["obs/robotview_rgb"].dtype == np.uint8
            assert d["obs/joint_states"].shape == d["actions"].shape == (n, 26)
            assert d["rewards"].shape == d["dones"].shape == (n,)
            assert d["dones"][-1] == 1 and d["dones"][:-1].sum() == 0
            assert bool(d["rewards"][-1]) == bool(d.attrs["success"])


@pytest.fixture(scope="module")
def replay_env():
    env = okami_envs.make_env("drawer", obs_type="state")
    yield env
    env.close()


def test_states_replay_in_the_env(generated_drawer, replay_env):
    out, summary = generated_drawer
    env = replay_env
    with h5py.File(out / "robomimic.hdf5", "r") as f:
        d = f["data/demo_0"]
        states, actions, joints = d["states"][()], d["actions"][()], d["obs/joint_states"][()]
        success = bool(d.attrs["success"])
    env.reset(seed=summary["seeds_kept"][0])
    for t in range(0, len(states), 10):  # every stored state restores the recorded moment
        env.set_state(states[t])
        np.testing.assert_allclose(env.agent_pos(), joints[t], atol=1e-6)
    env.set_state(states[0])  # and stepping the recorded actions from the first one replays the episode
    info: dict = {}
    for t, a in enumerate(actions):
        if t:
            np.testing.assert_allclose(env.get_state(), states[t], atol=1e-9)
        _, _, _, _, info = env.step(a)
    assert info["is_success"] == success
    assert len(actions) <= max_steps_of(env)
