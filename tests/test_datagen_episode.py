"""One recorded rollout: what each step keeps, and a physics fault is never kept."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from datagen import GenerateConfig
from datagen.episode import EpisodeRunner


@pytest.fixture(scope="module")
def runner(drawer_plan_dir, tmp_path_factory):
    cfg = GenerateConfig(task="drawer", out=tmp_path_factory.mktemp("ep"), keep="all", image_size=64, depth=True)
    r = EpisodeRunner(cfg, Path(drawer_plan_dir))
    yield r
    r.close()


def test_each_step_keeps_the_frame_state_and_action_before_it(runner):
    result, data = runner.run(0)
    n = result["steps"]
    assert data is not None and len(data) == n
    assert data.rgb.shape == (n, 64, 64, 3) and data.depth is not None and data.depth.shape == (n, 64, 64)
    assert data.state.shape == data.action.shape == (n, 26) and data.sim_state.shape[0] == n
    assert data.done[-1] == 1 and data.done.sum() == 1
    assert result["success"] == bool(data.reward[-1]) and data.meta["expert_log"]
    env = runner.env
    env.set_state(data.sim_state[5])  # frame t is the head camera at the state before action t
    frame = env.render_camera(width=64, height=64, depth=True)
    # MuJoCo draws the body poses of the last substep's start (mj_step does not recompute them after
    # integrating); restored, they are recomputed at the state itself: moving edges may shift by 2 ms
    diff = np.abs(frame["rgb"].astype(int) - data.rgb[5].astype(int))
    assert np.mean(diff.max(axis=-1) > 0) < 0.02 and diff.mean() < 1.0
    np.testing.assert_allclose(env.agent_pos(), data.state[5], atol=1e-6)
    assert 0.2 < float(np.median(data.depth[0])) < 3.0, "depth in metres"


def test_a_physics_fault_is_never_kept(runner, monkeypatch):
    env = runner.env
    steps = {"n": 0}
    real_step = env._physics_step

    def step_then_fault() -> None:
        real_step()
        steps["n"] += 1

    monkeypatch.setattr(env, "_physics_step", step_then_fault)
    monkeypatch.setattr(env, "_physics_fault", lambda: steps["n"] > 12)
    result, data = runner.run(1)
    assert result["outcome"] == "physics_unstable" and not result["kept"] and data is None
