"""okami_envs: a Gymnasium suite of GR1 + Inspire-hand manipulation tasks over robosuite/MuJoCo.

Importing the package registers one id per task (``OkamiSalt-v0``, ``OkamiDrawer-v0``, …), all with the
entry point :class:`okami_envs.env.OkamiEnv` and the task's name in ``kwargs``, as gym-aloha does::

    import okami_envs
    env = gymnasium.make("OkamiSalt-v0")
    env = gymnasium.make("okami_envs:OkamiSalt-v0")   # the same, without the import

It also sets ``MUJOCO_GL=egl`` unless set: headless rendering (osmesa does not work with robosuite here).
"""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")

import gymnasium  # noqa: E402

from okami_envs.robot import ACTION_DIM, ACTION_NAMES, HAND_DOFS  # noqa: E402
from okami_envs.tasks import TASKS  # noqa: E402

ENTRY_POINT: str = "okami_envs.env:OkamiEnv"


def make_env(task: str, **kwargs):
    """The env of a task by its short name ('salt', 'drawer', …), without gymnasium's wrappers (no
    TimeLimit: a caller steps it for as long as it likes); keyword arguments as :class:`~okami_envs.env.OkamiEnv`."""
    from okami_envs.env import OkamiEnv

    return OkamiEnv(task, **kwargs)


def register_envs() -> None:
    """Register every task's id with Gymnasium (idempotent; runs at import)."""
    for name, task in TASKS.items():
        if task.env_id not in gymnasium.registry:
            gymnasium.register(
                id=task.env_id, entry_point=ENTRY_POINT, max_episode_steps=task.max_episode_steps, kwargs={"task": name}
            )


register_envs()

__all__ = ["ACTION_DIM", "ACTION_NAMES", "ENTRY_POINT", "HAND_DOFS", "TASKS", "make_env", "register_envs"]
