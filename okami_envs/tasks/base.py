"""What every task provides to :class:`okami_envs.env.OkamiEnv`.

A task file owns its scene (objects added to the ``MjSpec``), its placement ranges, its success check
and metrics, its interaction points (where a hand must go: grasp or push points) and the human
demonstration script for the task (:mod:`okami_envs.tasks.subgoals`). ``okami_envs.human`` builds on
the tasks, never the other way round.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

import mujoco
import numpy as np

from okami_envs.robot import side_of
from okami_envs.tasks.subgoals import Subgoal

ROBOT_BODY_PREFIXES: tuple[str, ...] = ("robot0_", "gripper0_")
"""Name prefixes of robosuite's robot and hand bodies: an object they touch is held, not resting."""


def robot_body_ids(model: mujoco.MjModel) -> np.ndarray:
    """Ids of the robot's and hands' bodies (:data:`ROBOT_BODY_PREFIXES`)."""
    return np.array([b for b in range(model.nbody) if model.body(b).name.startswith(ROBOT_BODY_PREFIXES)], dtype=int)


def touching(
    model: mujoco.MjModel, data: mujoco.MjData, body: int, support: int, robot_bodies: np.ndarray
) -> tuple[bool, bool]:
    """Whether body ``body`` touches (body ``support``, any of ``robot_bodies``) in the current contacts."""
    bodies = model.geom_bodyid
    on_support = held = False
    for c in data.contact[: data.ncon]:
        b1, b2 = int(bodies[c.geom1]), int(bodies[c.geom2])
        if body not in (b1, b2):
            continue
        other = b2 if b1 == body else b1
        on_support |= other == support
        held |= bool(np.isin(other, robot_bodies))
    return on_support, held


@dataclass(frozen=True)
class Placement:
    """Uniform placement region of one object, world frame.

    The object's footprint centre is drawn uniformly from ``x_range_m × y_range_m`` and its yaw about
    world z from ``yaw_range_rad`` (yaw 0 = the object's +x pointing along world +x, away from the
    robot). ``radius_m`` is the footprint radius used to keep objects from overlapping."""

    x_range_m: tuple[float, float]
    y_range_m: tuple[float, float]
    yaw_range_rad: tuple[float, float]
    radius_m: float

    @classmethod
    def facing_robot(
        cls, front_x_range_m: tuple[float, float], depth_m: float, width_m: float, clearance_m: float
    ) -> Placement:
        """A box-shaped object whose front (its local +x) faces the robot (yaw π ± 15°), its front edge at
        world x in ``front_x_range_m``, its centre ±15 cm sideways; footprint radius = half its diagonal
        plus ``clearance_m``."""
        return cls(
            x_range_m=(front_x_range_m[0] + depth_m / 2, front_x_range_m[1] + depth_m / 2),
            y_range_m=(-0.15, 0.15),
            yaw_range_rad=(np.pi - 0.26, np.pi + 0.26),
            radius_m=0.5 * np.hypot(width_m, depth_m) + clearance_m,
        )

    def sample(self, rng: np.random.Generator) -> tuple[np.ndarray, float]:
        xy = np.array([rng.uniform(*self.x_range_m), rng.uniform(*self.y_range_m)])
        return xy, float(rng.uniform(*self.yaw_range_rad))


class DemoSceneView(Protocol):
    """What a task's demonstration script reads of a laid-out human-demo scene
    (:class:`okami_envs.human.demo_scene.DemoScene`): its MuJoCo model and state, and the person's pose."""

    model: mujoco.MjModel
    data: mujoco.MjData

    def human_joint_poses(self) -> np.ndarray:
        """(52, 4, 4) the person's SMPL-H joint poses in the world frame."""
        ...


class Task(ABC):
    """Base class of the Okami tasks. Subclasses set the class attributes and implement the hooks."""

    name: ClassVar[str]
    env_id: ClassVar[str]
    instruction: ClassVar[str]
    """The task in words (LeRobot's per-frame ``task`` string, a language-conditioned policy's prompt)."""
    max_episode_steps: ClassVar[int]
    instances: ClassVar[dict[str, Any]]
    """Object variations selectable with ``instance=``: name → the task's frozen instance dataclass. Must
    contain 'default'."""
    release_check: ClassVar[str | None] = None
    """The OKAMI release's own (looser) success check in words, reported as the ``okami_*_criterion``
    metric; None where the release has none."""
    graspable_objects: ClassVar[tuple[str, ...]] = ()
    """Bodies a human demonstrator's hand may hold: free objects it picks up, or an articulated part's handle
    (they follow the hand through a weld while it holds them)."""
    demo_revision: ClassVar[int] = 0
    """Raised when a change to this task (its scene's physics, its demo script) changes what a recorded demo
    of it shows, so that cached demos of the task are recorded anew (see ``okami_envs.human.bundled``)."""

    def __init__(self, instance: str = "default") -> None:
        if instance not in self.instances:
            raise ValueError(f"unknown instance {instance!r} for {self.env_id}; valid: {sorted(self.instances)}")
        self.instance = instance
        self.params: Any = self.instances[instance]

    # --- scene -----------------------------------------------------------------------------------
    @property
    @abstractmethod
    def object_names(self) -> tuple[str, ...]:
        """Names of the task objects (root body names), in segmentation-id order."""

    @abstractmethod
    def build(self, spec: mujoco.MjSpec) -> None:
        """Add the task's objects to ``spec``."""

    @abstractmethod
    def placements(self) -> dict[str, Placement]:
        """Placement region of each task object that is randomised at reset."""

    def bind(self, model: mujoco.MjModel) -> None:
        """Look up ids in the compiled model. Called once after compile."""
        self.model = model

    def reset(self, model: mujoco.MjModel, data: mujoco.MjData, rng: np.random.Generator) -> None:  # noqa: B027 (a hook; no-op default)
        """Task-specific state after objects are placed (e.g. the drawer's opening, grains in the bottle)."""

    # --- scoring ---------------------------------------------------------------------------------
    @abstractmethod
    def success(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        """The task's success check on the current sim state."""

    def metrics(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        """Task metrics reported in ``info`` every step (floats or bools)."""
        return {}

    def summary(self, info: dict[str, Any]) -> str:
        """The task's state in a few words from a step's ``info`` (its metrics), for logs."""
        return ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in info.items())

    @abstractmethod
    def interaction_points(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """World points (metres) a hand must reach to do the task, keyed 'object/what' (e.g. a grasp point)."""

    def interaction_sides(self, points: dict[str, np.ndarray]) -> dict[str, str]:
        """The hand ('right' or 'left') that reaches each of :meth:`interaction_points`: by default the
        one on the point's side of the robot (world y < 0 is the robot's right)."""
        return {name: side_of(p) for name, p in points.items()}

    def human_demo_script(self, scene: DemoSceneView) -> list[Subgoal]:
        """The person's demonstration as a list of :class:`~okami_envs.tasks.subgoals.Subgoal`, relative to
        the objects of the laid-out ``scene``."""
        raise NotImplementedError(f"{self.env_id} has no human demonstration script yet")

    def extra_state(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        """Task state beyond object poses for the ``state`` observation (e.g. a joint position)."""
        return np.zeros(0)
