"""Make ``gymnasium.make("OkamiSalt-v0")`` work without ``import okami_envs``.

Gymnasium ≥ 1.0 no longer loads ``gymnasium.envs`` entry-point plugins, so the package installs a
``.pth`` file that imports this module at interpreter start. It is deliberately tiny: it imports
nothing heavy (no gymnasium, mujoco or robosuite) and only adds an import hook that registers the
Okami ids, with lazy string entry points, right after ``gymnasium`` itself is imported.
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import sys

ENV_IDS: dict[str, tuple[str, int]] = {
    "OkamiSalt-v0": ("okami_envs:_make_salt", 300),
    "OkamiDrawer-v0": ("okami_envs:_make_drawer", 200),
}
"""id → (entry point, max_episode_steps); kept equal to the task classes' values by a test."""


def register_ids() -> None:
    import gymnasium

    for env_id, (entry_point, max_steps) in ENV_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry_point, max_episode_steps=max_steps)


class _AfterGymnasium(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path, target=None):
        if fullname != "gymnasium":
            return None
        sys.meta_path.remove(self)
        spec = importlib.machinery.PathFinder.find_spec(fullname, path)
        if spec is None or spec.loader is None:
            return spec
        exec_module = spec.loader.exec_module

        def exec_then_register(module):
            exec_module(module)
            register_ids()

        spec.loader.exec_module = exec_then_register
        return spec


def install() -> None:
    if "gymnasium" in sys.modules:
        register_ids()
    elif not any(isinstance(f, _AfterGymnasium) for f in sys.meta_path):
        sys.meta_path.insert(0, _AfterGymnasium())
