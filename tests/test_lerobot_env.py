"""The Okami env config in LeRobot's env registry: ``lerobot-eval --env.type=okami`` runs a policy."""

from __future__ import annotations

import json
import subprocess
import sys

from okami_envs.lerobot_env import OkamiEnvConfig


def test_the_config_maps_the_suites_observations():
    c = OkamiEnvConfig(task="OkamiSalt-v0", observation_height=96, observation_width=96, episode_length=7)
    assert c.gym_id == "OkamiSalt-v0" and c.type == "okami"
    assert c.gym_kwargs == {"obs_type": "pixels_agent_pos", "render_mode": "rgb_array", "width": 96, "height": 96,
                            "max_episode_steps": 7}  # fmt: skip
    assert c.features["pixels/robotview"].shape == (96, 96, 3) and c.features["agent_pos"].shape == (26,)
    assert c.features_map["pixels/robotview"] == "observation.images.robotview"


def test_lerobot_eval_runs_a_trained_policy_in_the_suite(trained_tiny, tmp_path):
    ckpt = trained_tiny[0] / "checkpoints" / "last" / "pretrained_model"
    cmd = [sys.executable, "-m", "lerobot.scripts.lerobot_eval", f"--policy.path={ckpt}", "--env.type=okami"]
    cmd += ["--env.task=OkamiDrawer-v0", "--env.episode_length=5", "--eval.n_episodes=1", "--eval.batch_size=1"]
    cmd += ["--policy.device=cpu", f"--output_dir={tmp_path}"]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, (res.stdout + res.stderr)[-3000:]
    info = json.loads((tmp_path / "eval_info.json").read_text())
    assert info["overall"]["n_episodes"] == 1
