"""One rollout function for every policy (scripted, OKAMI, ORION, and later learned ones).

A policy is anything with ``reset(seed)``, ``act(obs) -> (26,) action`` and a ``status`` (:class:`Status`)
with a ``reason``; :func:`rollout` steps an env with it from a seeded layout and returns an
:class:`Episode` whose :class:`Outcome` says how it ended, so callers never compare reason strings.
"""

from __future__ import annotations

import enum
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np


class Status(enum.Enum):
    """Where a policy stands in its episode."""

    ACTING = "acting"
    DONE = "done"
    """Finished what it meant to do (a plan or script played out); it holds still from here on."""
    FAILED = "failed"
    """Gave up (an object out of sight, a pose out of reach); ``reason`` says why."""


class Outcome(enum.Enum):
    """How an episode ended."""

    SUCCESS = "success"
    POLICY_DONE = "policy done, task not done"
    POLICY_FAILED = "policy failed"
    TIME_LIMIT = "time limit"
    PHYSICS_UNSTABLE = "physics unstable"


class Policy(Protocol):
    """What :func:`rollout` needs of a policy."""

    @property
    def status(self) -> Status: ...

    @property
    def reason(self) -> str | None: ...

    def reset(self, seed: int | None = None) -> None:
        """Start an episode; called right after ``env.reset(seed=seed)``."""

    def act(self, obs: Any) -> np.ndarray:
        """The (26,) action for this control step (arms: absolute joint targets, rad; hands: closures)."""
        ...


OnStep = Callable[[int, Any, np.ndarray, dict[str, Any]], None]
"""``on_step(t, obs, action, info)``: after control step ``t``, with the observation the action was
computed from, the action and the env's info after the step (e.g. to record data or video frames)."""


@dataclass
class Episode:
    """The record of one rollout."""

    seed: int
    outcome: Outcome
    steps: int
    reason: str
    """``outcome``'s text, or the policy's own reason when it failed."""
    final_info: dict[str, Any]
    wall_s: float
    policy_info: dict[str, Any] = field(default_factory=dict)

    @property
    def success(self) -> bool:
        return self.outcome is Outcome.SUCCESS

    def metrics(self) -> dict[str, float]:
        """The env's numeric info at the end (task metrics, counters), rounded for reports."""
        return {
            k: round(float(v), 4)
            for k, v in self.final_info.items()
            if isinstance(v, (int, float, bool, np.number, np.bool_)) and k != "is_success"
        }


def log_episode(desc: str, done: int, total: int, episode: Episode, successes: int, show_progress: bool) -> None:
    """One line per finished episode on stderr when it is not a terminal (a log file, a CI job), where a
    progress bar is switched off: ``desc: episode 3/50 (seed 5002) success, 3 s; 2/3 so far``."""
    if show_progress and not sys.stderr.isatty():
        print(
            f"{desc}: episode {done}/{total} (seed {episode.seed}) {episode.reason}, {episode.wall_s:.0f} s; "
            f"{successes}/{done} so far",
            file=sys.stderr,
            flush=True,
        )


def max_steps_of(env: Any) -> int:
    """The episode length of an env: its registered ``max_episode_steps``, else its task's."""
    spec = getattr(env, "spec", None)
    if spec is not None and spec.max_episode_steps:
        return int(spec.max_episode_steps)
    return int(env.unwrapped.task.max_episode_steps)


def rollout(
    env: Any, policy: Policy, seed: int, max_steps: int | None = None, on_step: OnStep | None = None
) -> Episode:
    """Reset ``env`` to layout ``seed``, then step it with ``policy`` until the task succeeds, the physics
    faults, the policy fails, or ``max_steps`` (default :func:`max_steps_of`) pass. A policy that is
    done keeps being stepped (it holds still) so a late success still counts."""
    n = max_steps_of(env) if max_steps is None else int(max_steps)
    t0 = time.perf_counter()
    obs, info = env.reset(seed=seed)
    policy.reset(seed)
    outcome, t = None, 0
    for t in range(1, n + 1):
        action = policy.act(obs)
        next_obs, _, terminated, truncated, info = env.step(action)
        if on_step is not None:
            on_step(t - 1, obs, action, info)
        obs = next_obs
        if info.get("physics_unstable", False):  # never a success, whatever the faulted state reads as
            outcome = Outcome.PHYSICS_UNSTABLE
        elif terminated and info.get("is_success", False):
            outcome = Outcome.SUCCESS
        elif policy.status is Status.FAILED:
            outcome = Outcome.POLICY_FAILED
        elif terminated or truncated:
            outcome = Outcome.TIME_LIMIT
        if outcome is not None:
            break
    if outcome is None:
        outcome = Outcome.POLICY_DONE if policy.status is Status.DONE else Outcome.TIME_LIMIT
    return _episode(seed, outcome, t, info, t0, policy)


def _episode(seed: int, outcome: Outcome, steps: int, info: dict[str, Any], t0: float, policy: Policy) -> Episode:
    reason = (policy.reason or outcome.value) if outcome is Outcome.POLICY_FAILED else outcome.value
    extra = getattr(policy, "info", None)
    return Episode(
        seed,
        outcome,
        steps,
        reason,
        dict(info),
        time.perf_counter() - t0,
        dict(extra) if isinstance(extra, dict) else {},
    )
