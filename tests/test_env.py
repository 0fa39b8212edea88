"""OkamiEnv: Gymnasium API, determinism, input validation, control behaviour, resets."""

from __future__ import annotations

import subprocess
import sys

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import okami_envs
from okami_envs import robot as gr1
from okami_envs.env import OBS_TYPES
from okami_envs.tasks import TASKS

ENV_IDS = ("OkamiSalt-v0", "OkamiDrawer-v0", "OkamiLaptop-v0", "OkamiToy-v0", "OkamiSnacks-v0", "OkamiBagging-v0")


def _check_env_cases() -> list:
    """Every task × observation type; the fast tier keeps salt × every type and every task × ``state`` and
    ``pixels_agent_pos`` (the task's own state and the LeRobot keys), the image-only types of the other
    tasks (the same camera code) run with ``-m slow``."""
    fast = {"state", "pixels_agent_pos"}
    return [
        pytest.param(env_id, obs, marks=() if env_id == ENV_IDS[0] or obs in fast else pytest.mark.slow)
        for obs in OBS_TYPES
        for env_id in ENV_IDS
    ]


@pytest.mark.parametrize(("env_id", "obs_type"), _check_env_cases())
def test_check_env(env_id, obs_type):
    env = gym.make(env_id, obs_type=obs_type, render_mode="rgb_array", width=96, height=96)
    check_env(env.unwrapped, skip_render_check=False)
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    assert "is_success" in info and info["is_success"] is False
    env.close()


def test_pixels_agent_pos_follows_lerobot_convention(salt_env):
    env = okami_envs.make_env("salt", obs_type="pixels_agent_pos", width=64, height=48)
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"pixels", "agent_pos"}
    assert obs["pixels"]["robotview"].shape == (48, 64, 3) and obs["pixels"]["robotview"].dtype == np.uint8
    assert obs["agent_pos"].shape == (26,) and obs["agent_pos"].dtype == np.float32
    np.testing.assert_allclose(obs["agent_pos"][:14], gr1.READY_ARM_QPOS_RAD, atol=2e-3)
    env.close()


def test_registration_with_and_without_the_import():
    """``import okami_envs`` registers every task with one entry point and the task's episode limit;
    ``gym.make("okami_envs:<id>")`` imports it; a bare interpreter imports none of it at start-up."""
    for name, task in TASKS.items():
        spec = gym.spec(task.env_id)
        assert spec.entry_point == okami_envs.ENTRY_POINT and spec.kwargs == {"task": name}
        assert spec.max_episode_steps == task.max_episode_steps
    code = (
        "import sys, gymnasium as gym; assert 'okami_envs' not in sys.modules and 'mujoco' not in sys.modules; "
        "e = gym.make('okami_envs:OkamiDrawer-v0', obs_type='state'); print(e.spec.max_episode_steps, "
        "type(e.unwrapped).__name__)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["200", "OkamiEnv"]
    bare = subprocess.run(
        [sys.executable, "-c", "import sys; print('gymnasium' in sys.modules, 'okami_envs' in sys.modules)"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    assert bare == ["False", "False"]


def test_time_limit_truncates():
    env = gym.make("OkamiDrawer-v0", obs_type="state", max_episode_steps=3)
    env.reset(seed=0)
    flags = [env.step(gr1.READY_ACTION)[3] for _ in range(3)]
    assert flags == [False, False, True]
    env.close()


@pytest.mark.parametrize("task", ["salt", "drawer", "laptop", "toy", "snacks", "bagging"])
def test_same_seed_same_first_obs_and_rollout(rgbd_envs, task):
    env = rgbd_envs[task]
    rng = np.random.default_rng(0)
    actions = [
        np.clip(gr1.READY_ACTION + rng.normal(0, 0.1, 26), env.action_space.low, env.action_space.high)
        for _ in range(15)
    ]

    def rollout(seed):
        obs, _ = env.reset(seed=seed)
        first = (obs["pixels"]["robotview"].copy(), obs["agent_pos"].copy())
        traj = [env.step(a)[0]["agent_pos"] for a in actions]
        return first, np.array(traj), {n: T.copy() for n, T in env.object_poses().items()}

    (img_a, pos_a), traj_a, poses_a = rollout(11)
    (img_b, pos_b), traj_b, poses_b = rollout(11)
    np.testing.assert_array_equal(img_a, img_b)
    np.testing.assert_array_equal(pos_a, pos_b)
    np.testing.assert_array_equal(traj_a, traj_b)
    for n in poses_a:
        np.testing.assert_array_equal(poses_a[n], poses_b[n])
    env.reset(seed=12)
    assert any(not np.allclose(env.object_pose(n), poses_a[n]) for n in poses_a), (
        "a different seed must move the objects"
    )


def test_bad_action_shape_and_values_raise(drawer_env):
    env = drawer_env
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(26,\).*got shape \(25,\)"):
        env.step(np.zeros(25))
    bad = gr1.READY_ACTION.copy()
    bad[16] = np.nan
    with pytest.raises(ValueError, match=r"action\[16\] \(right_hand/middle\)"):
        env.step(bad)
    bad[16] = np.inf
    with pytest.raises(ValueError, match="finite"):
        env.step(bad)


def test_out_of_limit_arm_targets_are_clipped_and_counted(drawer_env):
    env = drawer_env
    env.reset(seed=0)
    a = gr1.READY_ACTION.copy()
    a[1] = 5.0  # right shoulder roll, limit [-3, 0]
    a[10] = -9.0  # left elbow, limit [-3, 0]
    _, _, _, _, info = env.step(a)
    assert info["n_clipped_arm_targets"] == 2
    n = int(np.ceil(abs(gr1.READY_ARM_QPOS_RAD[1]) / (gr1.ARM_MAX_SPEED_RAD_S[1] / env.control_freq_hz)))
    for _ in range(n):  # the clipped target is approached at the speed cap, then held at the limit
        env.step(a)
    assert env.data.ctrl[env.index.arm_actuators[1]] == pytest.approx(env.index.arm_limits_rad[1, 1])
    _, _, _, _, info = env.step(gr1.READY_ACTION)
    assert info["n_clipped_arm_targets"] == 2 * (n + 1)  # cumulative over the episode
    env.reset(seed=0)
    assert env._info()["n_clipped_arm_targets"] == 0


def test_unknown_kwargs_and_instances_list_valid_choices():
    with pytest.raises(TypeError, match="colour"):
        okami_envs.make_env("salt", colour="red")
    with pytest.raises(ValueError, match=r"unknown instance 'huge'.*'default'"):
        okami_envs.make_env("drawer", instance="huge")
    with pytest.raises(ValueError, match=r"obs_type"):
        okami_envs.make_env("drawer", obs_type="depth")
    with pytest.raises(ValueError, match=r"unknown table 'glass'"):
        okami_envs.make_env("drawer", table="glass")
    with pytest.raises(ValueError, match=r"unknown task 'cook'"):
        okami_envs.make_env("cook")


def test_hand_closes_at_the_capped_rate(drawer_env):
    """A full closure command ramps at ``HAND_MAX_CLOSURE_PER_S`` (0.5 s), then the fingers follow within 0.3 s."""
    env = drawer_env
    env.reset(seed=0)
    a = gr1.READY_ACTION.copy()
    a[14:26] = 1.0
    env.step(a)
    assert env.agent_pos()[14:].max() < 0.25  # one step: the command rose by 0.1 only
    for _ in range(int((1.0 / gr1.HAND_MAX_CLOSURE_PER_S + 0.3) * env.control_freq_hz) - 1):
        env.step(a)
    closure = env.agent_pos()[14:]
    assert np.all(closure[[0, 1, 2, 3, 5, 6, 7, 8, 9, 11]] > 0.9), closure  # fingers and thumb rotation
    assert np.all(closure[[4, 10]] > 0.8), closure  # thumb bend stops on the closed fingers
    a[14:26] = 0.0
    for _ in range(16):
        env.step(a)
    assert np.all(env.agent_pos()[14:] < 0.1)


def test_arm_tracking_is_critically_damped(drawer_env):
    """The arm servos alone (the speed cap bypassed: targets written to the actuators), a 0.3 rad step in
    free space: no more than 5% overshoot, within 0.01 rad after 0.25 s."""
    env = drawer_env
    env.reset(seed=0)
    target = gr1.READY_ARM_QPOS_RAD.copy()
    target[[0, 7]] -= 0.3  # shoulder pitch: raise both arms forward, away from everything
    env.data.ctrl[env.index.arm_actuators] = target
    errs = []
    for _ in range(10):
        env._physics_step()
        errs.append(env.agent_pos()[[0, 7]] - target[[0, 7]])
    errs = np.array(errs)
    assert np.all(np.abs(errs[4:]) < 0.01), errs
    assert np.all(errs > -0.015), ("overshoot", errs)  # starts at +0.3; never more than 5% past the target


def test_reset_recompiles_nothing_and_memory_stays_flat(drawer_env):
    env = drawer_env
    model_before = env.model
    env.reset(seed=0)

    def rss_mb():
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * 4096 / 2**20

    for s in range(20):
        env.reset(seed=s)
    start = rss_mb()
    for s in range(200):
        env.reset(seed=s)
    assert env.model is model_before
    assert rss_mb() - start < 30.0


def test_control_frequency_divides_the_sim_rate(drawer_env):
    assert drawer_env._substeps * drawer_env.model.opt.timestep == pytest.approx(1.0 / 20)


def test_distractors_and_variations(tmp_path):
    env = okami_envs.make_env(
        "salt",
        obs_type="rgbd",
        distractors=4,
        instance="stout_bottle_wide_bowl",
        table="dark_wood",
        width=128,
        height=128,
    )
    obs, _ = env.reset(seed=5)
    assert env.instance_names[-4:] == ("distractor0", "distractor1", "distractor2", "distractor3")
    xy = np.array([T[:2, 3] for T in env.object_poses().values()])
    d = np.linalg.norm(xy[:, None] - xy[None], axis=-1) + np.eye(len(xy))
    assert d.min() > 0.03, "objects overlap"
    assert env.task.params.bowl.radius_m == pytest.approx(0.09)
    colours_a = env.model.geom_rgba[env.model.body("distractor0").geomadr[0]].copy()
    env.reset(seed=6)
    assert not np.allclose(colours_a, env.model.geom_rgba[env.model.body("distractor0").geomadr[0]])
    env.close()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"distractors": 9}, r"distractors=9 must be an integer \[0, 8\]"),
        ({"distractors": 2.7}, r"distractors=2.7 must be an integer"),
        ({"width": 0}, r"width=0 must be an integer \[1, 4096\]"),
        ({"height": -4}, r"height=-4"),
        ({"render_width": 10_000}, r"render_width=10000"),
        ({"render_height": 240.5}, r"render_height=240.5"),
        ({"distractor_seed": -1}, r"distractor_seed=-1 must be an integer >= 0"),
    ],
)
def test_bad_sizes_and_counts_raise_naming_the_argument(kwargs, match):
    with pytest.raises(ValueError, match=match):
        okami_envs.make_env("drawer", **kwargs)


def test_multi_ccd_is_on_by_default_and_off_gives_one_contact_a_pair():
    """The salt bottle's flat base stands on the table on several contact points a touching pair of geoms with
    multi-CCD (the default) and on one without; nothing but that flag differs, and a non-bool is refused."""
    from collections import Counter

    def bottle_table_contacts(env) -> tuple[int, list[int]]:
        e = env.unwrapped
        env.reset(seed=5000)
        m, d = e.model, e.data
        bottle, table = m.body("bottle").id, m.body("table").id
        pairs = Counter(
            (c.geom1, c.geom2)
            for c in d.contact[: d.ncon]
            if {m.geom_bodyid[c.geom1], m.geom_bodyid[c.geom2]} == {bottle, table}
        )
        return int(m.opt.enableflags), sorted(pairs.values())

    flags_on, on = bottle_table_contacts(okami_envs.make_env("salt", obs_type="state"))
    flags_off, off = bottle_table_contacts(okami_envs.make_env("salt", obs_type="state", multi_ccd=False))
    bit = int(mujoco.mjtEnableBit.mjENBL_MULTICCD)
    assert flags_on & bit and flags_off == flags_on & ~bit
    assert len(on) == len(off) >= 1 and max(on) >= 3 and set(off) == {1}, (on, off)
    with pytest.raises(ValueError, match="multi_ccd must be True or False, got 'no'"):
        okami_envs.make_env("salt", obs_type="state", multi_ccd="no")


def test_step_before_reset_raises():
    env = okami_envs.make_env("drawer", obs_type="state")
    with pytest.raises(gym.error.ResetNeeded):
        env.step(gr1.READY_ACTION)
    env.reset(seed=0)
    env.step(gr1.READY_ACTION)
    env.close()


def test_a_physics_fault_ends_the_episode_and_is_never_a_success(drawer_env):
    """A huge velocity makes MuJoCo reset its own state, which closes the drawer (slide at 0): without the
    fault check that read as a success."""
    env = drawer_env
    env.reset(seed=0)
    assert env.task.drawer_open_m(env.data) > 0.09
    env.data.qvel[env.task._slide_dof] = 1e12
    _, reward, terminated, truncated, info = env.step(gr1.READY_ACTION)
    assert env.task.drawer_open_m(env.data) == 0.0  # MuJoCo reset the state
    assert (reward, terminated, truncated, info["is_success"], info["physics_unstable"]) == (
        0.0,
        False,
        True,
        False,
        True,
    )
    with pytest.raises(gym.error.ResetNeeded):
        env.step(gr1.READY_ACTION)
    env.reset(seed=0)
    assert env.step(gr1.READY_ACTION)[4]["physics_unstable"] is False


def test_arm_targets_move_at_most_the_speed_cap(drawer_env):
    """A target 1 rad away is approached at ``ARM_MAX_SPEED_RAD_S``: the commanded target moves that far
    per step, and the rate-limited targets are counted."""
    env = drawer_env
    env.reset(seed=0)
    a = gr1.READY_ACTION.copy()
    a[0] -= 1.0  # right shoulder pitch: raise the arm forward
    per_step = gr1.ARM_MAX_SPEED_RAD_S[0] / env.control_freq_hz
    commanded = []
    for _ in range(3):
        info = env.step(a)[4]
        commanded.append(env.data.ctrl[env.index.arm_actuators[0]])
    np.testing.assert_allclose(np.diff([gr1.READY_ARM_QPOS_RAD[0], *commanded]), -per_step, atol=1e-9)
    assert info["n_rate_limited_arm_targets"] == 3
    for _ in range(int(np.ceil(1.0 / per_step))):
        env.step(a)
    assert env.data.ctrl[env.index.arm_actuators[0]] == pytest.approx(a[0])


def test_the_head_camera_renders_each_modality_once_per_state(drawer_rgbd):
    env = drawer_rgbd.unwrapped
    obs, _ = env.reset(seed=2)  # the observation renders RGB, depth and segmentation
    n = env.render_passes
    again = env.render_camera(depth=True, segmentation=True)
    assert env.render_passes == n, "served from this state's frame, not rendered again"
    np.testing.assert_array_equal(again["rgb"], obs["pixels"]["robotview"])
    again["rgb"][:] = 0  # a caller's edit never reaches the cache
    assert env.render_camera()["rgb"].any()
    env.step(gr1.READY_ACTION)
    env.render_camera(rgb=False, depth=True)
    assert env.render_passes == n + 1, "a new state is a new frame (the step's observation; depth served again)"
    env.render_camera(width=48, height=48)
    assert env.render_passes == n + 1, "other sizes and cameras bypass the cache"


def test_get_state_set_state_resumes_the_episode_exactly(drawer_env):
    env = drawer_env.unwrapped
    env.reset(seed=5)
    rng = np.random.default_rng(0)
    for _ in range(3):
        env.step(env.action_space.sample())
    s = env.get_state()
    actions = [env.action_space.low + rng.random(26) * (env.action_space.high - env.action_space.low) for _ in range(6)]
    first = [env.step(a)[0] for a in actions]
    env.reset(seed=5)  # the layout (fixed bodies' placement) comes from the seed; the state from set_state
    for a in actions[::-1]:
        env.step(a)
    env.set_state(s)
    second = [env.step(a)[0] for a in actions]
    np.testing.assert_array_equal(np.stack(first), np.stack(second))  # speed caps carried over too
    with pytest.raises(ValueError, match="state must have shape"):
        env.set_state(s[:-1])


def test_the_robot_alone_from_its_model(drawer_env):
    """The robot-only depth matches the scene's depth on the robot's pixels and leaves the model as it was."""
    env = drawer_env.unwrapped
    env.reset(seed=0)
    rgba = env.model.geom_rgba.copy()
    robot_depth = env.render_robot_depth()
    np.testing.assert_array_equal(env.model.geom_rgba, rgba)
    frame = env.render_camera(depth=True, segmentation=True, rgb=False)
    robot = frame["segmentation"] == env.instance_names.index("robot")
    assert robot.sum() > 1000
    np.testing.assert_allclose(robot_depth[robot], frame["depth"][robot], atol=1e-4)
    assert np.all(robot_depth[~robot] >= frame["depth"][~robot] - 1e-4), "nothing but the robot drawn"
