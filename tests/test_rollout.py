"""The rollout seam: how an episode ends (outcome enum, never reason strings), what on_step sees."""

from __future__ import annotations

import numpy as np
import pytest

import okami_envs
from okami_envs import robot as gr1
from okami_envs.rollout import Outcome, Status, max_steps_of, rollout


class _Env:
    """A stand-in env whose step ``succeed_at`` succeeds and step ``fault_at`` faults (1-based)."""

    def __init__(self, succeed_at: int | None = None, fault_at: int | None = None) -> None:
        self.succeed_at, self.fault_at, self.t, self.spec = succeed_at, fault_at, 0, None
        self.unwrapped = self
        self.task = type("T", (), {"max_episode_steps": 10})()

    def reset(self, seed=None):
        self.t = 0
        return {"t": 0}, {"is_success": False}

    def step(self, action):
        self.t += 1
        ok = self.t == self.succeed_at
        fault = self.t == self.fault_at
        return {"t": self.t}, float(ok), ok, fault, {"is_success": ok, "physics_unstable": fault, "drawer_open_m": 0.1}


class _Policy:
    def __init__(self, done_at: int | None = None, fail_at: int | None = None) -> None:
        self.done_at, self.fail_at, self.calls, self.seen = done_at, fail_at, 0, []
        self.status, self.reason = Status.ACTING, None

    def reset(self, seed=None):
        self.calls, self.status, self.reason, self.seed = 0, Status.ACTING, None, seed

    def act(self, obs):
        self.seen.append(obs["t"])
        self.calls += 1
        if self.calls == self.fail_at:
            self.status, self.reason = Status.FAILED, "step 1: not visible: 'cabinet'"
        elif self.calls == self.done_at:
            self.status, self.reason = Status.DONE, "plan complete"
        return np.zeros(26, np.float32)


@pytest.mark.parametrize(
    ("env", "policy", "outcome", "steps", "reason"),
    [
        (_Env(succeed_at=4), _Policy(), Outcome.SUCCESS, 4, "success"),
        (_Env(fault_at=3, succeed_at=3), _Policy(), Outcome.PHYSICS_UNSTABLE, 3, "physics unstable"),
        (_Env(), _Policy(fail_at=2), Outcome.POLICY_FAILED, 2, "step 1: not visible: 'cabinet'"),
        (_Env(), _Policy(done_at=2), Outcome.POLICY_DONE, 10, "policy done, task not done"),
        (_Env(succeed_at=7), _Policy(done_at=2), Outcome.SUCCESS, 7, "success"),  # a late success still counts
        (_Env(), _Policy(), Outcome.TIME_LIMIT, 10, "time limit"),
    ],
)
def test_outcomes(env, policy, outcome, steps, reason):
    e = rollout(env, policy, seed=5)
    assert (e.outcome, e.steps, e.reason, e.success, e.seed) == (outcome, steps, reason, outcome is Outcome.SUCCESS, 5)
    assert policy.seed == 5 and e.metrics()["drawer_open_m"] == 0.1


def test_on_step_sees_the_observation_the_action_came_from():
    seen = []
    policy = _Policy()
    rollout(_Env(), policy, seed=0, max_steps=3, on_step=lambda t, obs, a, info: seen.append((t, obs["t"], a.shape)))
    assert seen == [(0, 0, (26,)), (1, 1, (26,)), (2, 2, (26,))] and policy.seen == [0, 1, 2]


def test_episode_length_from_the_registration_or_the_task():
    import gymnasium as gym

    env = gym.make("OkamiDrawer-v0", obs_type="state", max_episode_steps=7)
    assert max_steps_of(env) == 7 and max_steps_of(env.unwrapped) == okami_envs.TASKS["drawer"].max_episode_steps
    env.close()


def test_a_real_env_holding_still_runs_to_the_time_limit(drawer_env):
    class Hold(_Policy):
        def act(self, obs):
            return gr1.READY_ACTION

    e = rollout(drawer_env, Hold(), seed=2, max_steps=5)
    assert e.outcome is Outcome.TIME_LIMIT and e.steps == 5 and e.final_info["drawer_open_m"] > 0.09
