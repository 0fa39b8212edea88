"""okami_envs: a Gymnasium suite of GR1 + Inspire-hand manipulation tasks over robosuite/MuJoCo.

``import okami_envs`` (or just ``gymnasium.make("OkamiSalt-v0")``, through the ``gymnasium.envs``
entry point) registers ``OkamiSalt-v0`` and ``OkamiDrawer-v0``.
"""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")

from okami_envs.robot import ACTION_DIM, ACTION_NAMES, HAND_DOFS  # noqa: E402
from okami_envs.tasks import TASKS  # noqa: E402


def make_env(task: str, **kwargs):
    """Build the env of a task by its short name ('salt', 'drawer', …) without the TimeLimit wrapper."""
    from okami_envs.env import OkamiEnv

    if task not in TASKS:
        raise ValueError(f"unknown task {task!r}; valid: {sorted(TASKS)}")
    return OkamiEnv(TASKS[task], **kwargs)




def register_envs() -> None:
    """Register every task id with Gymnasium (idempotent). Also runs, without importing this package,
    right after ``gymnasium`` is imported (see :mod:`okami_envs._autoregister`)."""
    from okami_envs._autoregister import register_ids

    register_ids()


def _make_salt(**kwargs):
    return make_env("salt", **kwargs)


def _make_drawer(**kwargs):
    return make_env("drawer", **kwargs)


register_envs()

__all__ = ["ACTION_DIM", "ACTION_NAMES", "HAND_DOFS", "TASKS", "make_env", "register_envs"]
