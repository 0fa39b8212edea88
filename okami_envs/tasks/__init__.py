"""The Okami tasks, one file each. ``TASKS`` maps the short task name to its class."""

from okami_envs.tasks.bagging import BaggingTask
from okami_envs.tasks.base import Placement, Task
from okami_envs.tasks.drawer import DrawerTask
from okami_envs.tasks.laptop import LaptopTask
from okami_envs.tasks.salt import SaltTask
from okami_envs.tasks.snacks import SnacksTask
from okami_envs.tasks.toy import ToyTask

TASKS: dict[str, type[Task]] = {
    "salt": SaltTask,
    "drawer": DrawerTask,
    "laptop": LaptopTask,
    "toy": ToyTask,
    "snacks": SnacksTask,
    "bagging": BaggingTask,
}

__all__ = ["TASKS", "BaggingTask", "DrawerTask", "LaptopTask", "Placement", "SaltTask", "SnacksTask", "Task", "ToyTask"]
