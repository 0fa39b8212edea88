"""One recorded rollout: the expert on a seeded layout, with what a dataset keeps of every control step.

Per step ``t``: the head-camera RGB (and depth) *before* action ``t``, ``state`` = the 26 measured joint
positions and hand closures (the env's ``agent_pos``), ``action`` = the 26-D command, ``sim_state`` = the
flattened MuJoCo state (:meth:`okami_envs.env.OkamiEnv.get_state`), ``reward`` (1 once the task is
done) and ``done`` (1 on the last step).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from datagen.config import EXPERT_CAMERA_PX, GenerateConfig


@dataclass
class EpisodeData:
    """The arrays of one episode (T control steps)."""

    rgb: np.ndarray
    """(T, S, S, 3) uint8 head-camera RGB before each action."""
    depth: np.ndarray | None
    """(T, S, S) float32 head-camera z-depth in metres, or None."""
    state: np.ndarray
    """(T, 26) float32 measured joint angles (rad) and hand closures (0 open … 1 closed)."""
    action: np.ndarray
    """(T, 26) float32 commands (absolute joint targets, rad; closures)."""
    sim_state: np.ndarray
    """(T, n) float64 MuJoCo states before each action."""
    reward: np.ndarray
    """(T,) float32."""
    done: np.ndarray
    """(T,) uint8."""
    meta: dict[str, Any] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.action)


class _Recorder:
    """A :class:`okami_envs.rollout.Policy` wrapper that keeps what the dataset needs before each action."""

    def __init__(self, policy: Any, env: Any, image_size: int, depth: bool) -> None:
        self.policy, self.env, self.size, self.depth = policy, env.unwrapped, image_size, depth
        self.rows: dict[str, list[np.ndarray]] = {}

    @property
    def status(self):
        return self.policy.status

    @property
    def reason(self):
        return self.policy.reason

    @property
    def info(self) -> dict[str, Any]:
        return getattr(self.policy, "info", {})

    def reset(self, seed: int | None = None) -> None:
        self.rows = {k: [] for k in ("rgb", "depth", "state", "action", "sim_state")}
        self.policy.reset(seed)

    def act(self, obs: Any) -> np.ndarray:
        e = self.env
        self.rows["state"].append(e.agent_pos())
        self.rows["sim_state"].append(e.get_state())
        action = np.asarray(self.policy.act(obs), dtype=np.float32)
        # after the policy: at a step start the expert has rendered depth + segmentation of this very
        # state, and the env serves it again (at the expert's resolution) instead of a second pass
        frame = e.render_camera(width=self.size, height=self.size, depth=self.depth)
        self.rows["rgb"].append(frame["rgb"])
        if self.depth:
            self.rows["depth"].append(frame["depth"])
        self.rows["action"].append(action)
        return action

    def data(self, steps: int, rewards: list[float], meta: dict[str, Any]) -> EpisodeData:
        r = {k: v[:steps] for k, v in self.rows.items()}
        done = np.zeros(steps, dtype=np.uint8)
        done[-1] = 1
        return EpisodeData(
            rgb=np.stack(r["rgb"]),
            depth=np.stack(r["depth"]).astype(np.float32) if self.depth else None,
            state=np.stack(r["state"]).astype(np.float32),
            action=np.stack(r["action"]).astype(np.float32),
            sim_state=np.stack(r["sim_state"]),
            reward=np.asarray(rewards[:steps], dtype=np.float32),
            done=done,
            meta=meta,
        )


class EpisodeRunner:
    """An env and an OKAMI (or ORION) expert, built once per worker, that run and store seeds."""

    def __init__(self, cfg: GenerateConfig, plan_dir: Path) -> None:
        import okami_envs
        from okami_expert.expert import OkamiExpert
        from okami_expert.plan import load_plan

        self.cfg = cfg
        self.plan = load_plan(plan_dir)
        self.env = okami_envs.make_env(
            cfg.task,
            obs_type="state",
            width=EXPERT_CAMERA_PX,
            height=EXPERT_CAMERA_PX,
            **cfg.env_kwargs(),
        )
        self.expert = OkamiExpert(self.plan, self.env, localisation=cfg.localisation, method=cfg.method)
        self.recorder = _Recorder(self.expert, self.env, cfg.image_size, cfg.depth)

    def run(self, seed: int) -> tuple[dict[str, Any], EpisodeData | None]:
        """Roll out layout ``seed``; returns its result row and, when kept, its data."""
        from okami_envs.rollout import Outcome, rollout

        rewards: list[float] = []

        def on_step(t: int, obs: Any, action: np.ndarray, info: dict[str, Any]) -> None:
            rewards.append(float(info.get("is_success", False)))

        t0 = time.perf_counter()
        ep = rollout(self.env, self.recorder, seed, on_step=on_step)
        unstable = ep.outcome is Outcome.PHYSICS_UNSTABLE
        kept = not unstable and (ep.success or self.cfg.keep == "all")
        log = ep.policy_info.get("expert_log", [])
        result: dict[str, Any] = {
            "seed": seed,
            "success": ep.success,
            "kept": kept,
            "outcome": ep.outcome.name.lower(),
            "reason": ep.reason,
            "steps": ep.steps,
            "metrics": ep.metrics(),
            "mirrored": bool(ep.policy_info.get("expert_mirrored")),
            "wall_s": round(time.perf_counter() - t0, 3),
        }
        data = None
        if kept:
            meta = {**{k: v for k, v in result.items() if k != "wall_s"}, "expert_log": log}
            data = self.recorder.data(ep.steps, rewards, meta)
        return result, data

    def close(self) -> None:
        self.env.close()
