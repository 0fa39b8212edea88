"""The Okami tasks, one file each. ``TASKS`` maps the short task name to its class."""

from okami_envs.tasks.base import Placement, Task
from okami_envs.tasks.drawer import DrawerTask
from okami_envs.tasks.salt import SaltTask

TASKS: dict[str, type[Task]] = {"salt": SaltTask, "drawer": DrawerTask}

__all__ = ["TASKS", "DrawerTask", "Placement", "SaltTask", "Task"]
