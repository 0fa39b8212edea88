"""Place-snacks-on-plate (``OkamiSnacks-v0``): a sealed snack bag lies flat on the table on the robot's right
and a plate stands in front of the robot; the robot picks the bag up and lays it on the plate.

Success: more than half of the bag's footprint (``N_FOOTPRINT_POINTS`` spread over its outline, in its
mid-plane) over the plate's top face, and the bag resting on the plate: touching it, touching no part of
the robot.
Metrics: ``snacks_on_plate_share`` (that share, 0–1), ``snacks_resting_on_plate`` (the resting condition),
``snacks_height_m`` (the bag's lowest point above the table top).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import mujoco
import numpy as np

from okami_envs import objects
from okami_envs.geometry import across_body, hand_frame
from okami_envs.robot import side_of
from okami_envs.tasks.base import DemoSceneView, Placement, Task, robot_body_ids, touching
from okami_envs.tasks.subgoals import Subgoal

ON_PLATE_SHARE: float = 0.5
N_FOOTPRINT_POINTS: int = 200
PLACE_ABOVE_M: float = 0.015
"""How far above the plate's top face the bag's underside is when the hand lets it go (it settles the rest)."""
MAX_SKEW_RAD: float = np.deg2rad(10.0)
"""How far from square across the bag a hand taking it from above may point its fingers: a bag held 35°
off square (the toy's allowance) is pushed away by the closing fingers."""


@dataclass(frozen=True)
class SnacksInstance:
    """One object variation of the task: the bag's size and colours, the plate's size and colours."""

    bag: objects.SnackBagSize
    plate: objects.PlateSize
    bag_rgba: objects.Rgba
    seal_rgba: objects.Rgba
    plate_rgba: objects.Rgba
    rim_rgba: objects.Rgba


class SnacksTask(Task):
    name = "snacks"
    env_id = "OkamiSnacks-v0"
    instruction = "place the snacks on the plate"
    max_episode_steps = 300  # 15 s at 20 Hz
    instances: ClassVar[dict[str, SnacksInstance]] = {
        "default": SnacksInstance(
            objects.SnackBagSize(),
            objects.PlateSize(),
            (0.95, 0.55, 0.1, 1),
            (0.85, 0.15, 0.1, 1),
            (0.95, 0.95, 0.93, 1),
            (0.3, 0.45, 0.75, 1),
        ),
        "small_green": SnacksInstance(
            objects.SnackBagSize(0.115, 0.06, 0.035, 0.04),
            objects.PlateSize(0.095),
            (0.3, 0.7, 0.3, 1),
            (0.95, 0.95, 0.9, 1),
            (0.55, 0.7, 0.9, 1),
            (0.2, 0.3, 0.6, 1),
        ),
        "large_blue": SnacksInstance(
            objects.SnackBagSize(0.145, 0.072, 0.045, 0.06),
            objects.PlateSize(0.115, 0.018),
            (0.2, 0.35, 0.8, 1),
            (0.95, 0.8, 0.2, 1),
            (0.92, 0.88, 0.8, 1),
            (0.6, 0.45, 0.3, 1),
        ),
        "red_on_dark_plate": SnacksInstance(
            objects.SnackBagSize(),
            objects.PlateSize(0.105),
            (0.8, 0.1, 0.12, 1),
            (0.95, 0.9, 0.3, 1),
            (0.22, 0.22, 0.25, 1),
            (0.7, 0.7, 0.7, 1),
        ),
    }
    params: SnacksInstance
    object_names = ("snacks", "plate")
    graspable_objects = ("snacks",)

    def build(self, spec: mujoco.MjSpec) -> None:
        p = self.params
        objects.add_snack_bag(spec, "snacks", p.bag, p.bag_rgba, p.seal_rgba)
        objects.add_plate(spec, "plate", p.plate, p.plate_rgba, p.rim_rgba)

    def placements(self) -> dict[str, Placement]:
        """The bag on the robot's right (x ∈ [-0.33, -0.21] m, y ∈ [-0.29, -0.15] m), its long side between
        the robot's forward and its right (yaw -45° ± 45°: a hand reaching from the robot's right takes it
        square across without turning the wrist out); the plate in front of the robot, its centre x ∈
        [-0.24, -0.12] m, y ∈ [-0.05, 0.08] m, any yaw (it is round). Footprints are circles: the bag's
        is its half length."""
        b, pl = self.params.bag, self.params.plate
        return {
            "snacks": Placement((-0.33, -0.21), (-0.29, -0.15), (-np.pi / 2, 0.0), 0.5 * b.length_m + 0.01),
            "plate": Placement((-0.24, -0.12), (-0.05, 0.08), (-np.pi, np.pi), pl.radius_m + 0.01),
        }

    def bind(self, model: mujoco.MjModel) -> None:
        super().bind(model)
        self._bag = model.body("snacks").id
        self._plate = model.body("plate").id
        self._pillow = model.geom("snacks_pillow").id
        self._footprint_bag = objects.snack_bag_footprint(self.params.bag, N_FOOTPRINT_POINTS)
        self._robot_bodies = robot_body_ids(model)

    # --- scoring ---
    def footprint(self, data: mujoco.MjData) -> np.ndarray:
        """(N_FOOTPRINT_POINTS, 3) the bag's footprint points (its outline's inside, in its mid-plane) in the
        world frame, metres."""
        R = data.xmat[self._bag].reshape(3, 3)
        return self._footprint_bag @ R.T + data.xpos[self._bag]

    def on_plate_share(self, data: mujoco.MjData) -> float:
        """The share of the bag's footprint points over the plate's top face (within its radius, in the
        plate's frame)."""
        R = data.xmat[self._plate].reshape(3, 3)
        local = (self.footprint(data) - data.xpos[self._plate]) @ R
        return float(np.mean(np.hypot(local[:, 0], local[:, 1]) < self.params.plate.radius_m))

    def resting_on_plate(self, data: mujoco.MjData) -> bool:
        on_plate, held = touching(self.model, data, self._bag, self._plate, self._robot_bodies)
        return on_plate and not held

    def lowest_point_z(self, data: mujoco.MjData) -> float:
        """World z (m) of the bag's lowest point: its pillow ellipsoid's, exactly (the seals lie at its
        mid-plane, inside the ellipsoid's height)."""
        R = data.geom_xmat[self._pillow].reshape(3, 3)
        semi_axes = self.model.geom_size[self._pillow]
        return float(data.geom_xpos[self._pillow][2] - np.linalg.norm(R[2] * semi_axes))

    def success(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        return self.on_plate_share(data) > ON_PLATE_SHARE and self.resting_on_plate(data)

    def metrics(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        from okami_envs.scene import TABLE_TOP_Z_M

        return {
            "snacks_on_plate_share": self.on_plate_share(data),
            "snacks_resting_on_plate": self.resting_on_plate(data),
            "snacks_height_m": self.lowest_point_z(data) - TABLE_TOP_Z_M,
        }

    def summary(self, info: dict) -> str:
        resting = "resting on it" if info["snacks_resting_on_plate"] else "not resting on it"
        return f"{100 * info['snacks_on_plate_share']:.0f}% of the bag over the plate, {resting}"

    def interaction_points(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The bag's grasp point (its centre, half its thickness up) and the place point: where that grasp
        point is when the bag, level, hangs ``PLACE_ABOVE_M`` above the middle of the plate's top face."""
        b, pl = self.params.bag, self.params.plate
        R = data.xmat[self._bag].reshape(3, 3)
        grasp = data.xpos[self._bag] + R @ np.array([0.0, 0.0, b.thickness_m / 2])
        place = data.xpos[self._plate] + np.array([0.0, 0.0, pl.height_m + PLACE_ABOVE_M + b.thickness_m / 2])
        return {"snacks/grasp": grasp, "plate/place": place}

    def interaction_sides(self, points: dict[str, np.ndarray]) -> dict[str, str]:
        """The hand that takes the bag also lays it down: both points belong to the bag's side."""
        side = side_of(points["snacks/grasp"])
        return {name: side for name in points}

    def human_demo_script(self, scene: DemoSceneView) -> list[Subgoal]:
        """The person takes the bag from above round its middle with the hand on its side (palm down, fingers
        across it as :func:`~okami_envs.geometry.across_body` says), lifts it, carries it over the plate's
        middle (:meth:`interaction_points`) until it almost touches, lets go and takes the open hand up."""
        d = scene.data
        b, pl = self.params.bag, self.params.plate
        pts = self.interaction_points(scene.model, d)
        c, place = pts["snacks/grasp"], pts["plate/place"]
        side = side_of(c)
        up = np.array([0.0, 0.0, 1.0])
        R = hand_frame(across_body(d.xmat[self._bag].reshape(3, 3), side, MAX_SKEW_RAD), -up)
        g_local = np.array([0.075, 0.5 * b.thickness_m + 0.014, 0.0])  # the bag's middle in the hand frame
        wrist_for = lambda point: point - R @ g_local  # noqa: E731
        grasp = wrist_for(c)
        lift = grasp + (pl.height_m + 0.1) * up
        above = wrist_for(place)
        return [
            Subgoal("reach", side, grasp + 0.12 * up, R, "open", 1.0, "reach", "snacks"),
            Subgoal("reach", side, grasp + 0.03 * up, R, "open", 0.5, "reach", "snacks", pause_s=0.1),
            Subgoal("grasp", side, grasp, R, "power", 0.7, "reach", "snacks", pause_s=0.2, attach="snacks"),
            Subgoal("transport", side, lift, R, "power", 0.8, "manipulation", "snacks", "plate"),
            Subgoal(
                "transport",
                side,
                above,
                R,
                "power",
                1.2,
                "manipulation",
                "snacks",
                "plate",
                pause_s=0.3,
                detach="snacks",
            ),
            Subgoal("release", side, above + 0.08 * up, R, "open", 0.9, "release", "snacks"),
        ]
