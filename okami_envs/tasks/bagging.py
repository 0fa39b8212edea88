"""Bagging (``OkamiBagging-v0``): a shopping bag stands on the table on the robot's left, its mouth closed by a
sprung flap (it falls shut when let go); a chip bag lies on the robot's right. One hand takes the flap's
handle and holds the mouth open while the other puts the chips in; then both let go.

Success: more than half of the chip bag's footprint points (``N_FOOTPRINT_POINTS`` over its outline, in its
mid-plane) inside the shopping bag's inner volume (within its walls, above its floor, below its rim), the
chip bag touching the shopping bag (come to rest in it, not still falling through its mouth) and no part of
the robot.
Metrics: ``chips_in_bag_share`` (that share, 0–1), ``chips_held`` (touching the robot), ``flap_angle_deg``
(the mouth's opening: 0 shut).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import mujoco
import numpy as np

from okami_envs import objects
from okami_envs.geometry import across_body, hand_frame, rotation_about
from okami_envs.robot import side_of
from okami_envs.tasks.base import DemoSceneView, Placement, Task, robot_body_ids, touching
from okami_envs.tasks.subgoals import Subgoal

IN_BAG_SHARE: float = 0.5
N_FOOTPRINT_POINTS: int = 200
HOLD_OPEN_DEG: float = 80.0
"""How far the holding hand opens the flap: its front edge then leans about 3 cm over the back of the
mouth, leaving the rest free for the chips."""
DROP_CLEAR_OF_DEG: float = 60.0
"""The flap opening the drop point keeps clear of: a robot's hand lifting the handle along the path that opens
the flap to ``HOLD_OPEN_DEG`` in the demonstration opens it 65–70° (the bar turns in its fist and the handle
leans with the flap), so the chips go in front of where the flap's edge is at 60°."""
DROP_ABOVE_RIM_M: float = 0.04
"""How far above the shopping bag's rim the chip bag's underside is when the hand lets it fall."""
DROP_TOWARDS_HAND: float = 0.3
"""Where across the mouth the chips are let fall: this share of the bag's inner half width from its centre
towards the hand that carries them (it keeps that arm's reach across the body short)."""
DROP_MAX_SKEW_RAD: float = np.deg2rad(20.0)
"""How far from lying square across the mouth (along its width) the chips may be turned when let fall."""
MAX_SKEW_RAD: float = np.deg2rad(10.0)
"""How far from square across the chip bag a hand taking it from above may point its fingers (as for the
snack bag)."""
HANDLE_MAX_SKEW_RAD: float = np.deg2rad(35.0)
"""How far from square across the handle's bar a hand taking it may point its fingers: a power grasp round
a bar holds it obliquely too, and square across it the hand on the bag's side twists its wrist in."""


@dataclass(frozen=True)
class BaggingInstance:
    """One object variation of the task: the chip bag's size and colours, the shopping bag's size and
    colours."""

    chips: objects.SnackBagSize
    bag: objects.ShoppingBagSize
    chips_rgba: objects.Rgba
    seal_rgba: objects.Rgba
    bag_rgba: objects.Rgba
    flap_rgba: objects.Rgba
    handle_rgba: objects.Rgba = (0.15, 0.15, 0.15, 1)


CHIPS = objects.SnackBagSize(0.14, 0.062, 0.045, 0.08)


class BaggingTask(Task):
    name = "bagging"
    env_id = "OkamiBagging-v0"
    instruction = "put the chips in the shopping bag"
    max_episode_steps = 400  # 20 s at 20 Hz
    instances: ClassVar[dict[str, BaggingInstance]] = {
        "default": BaggingInstance(
            CHIPS,
            objects.ShoppingBagSize(),
            (0.9, 0.75, 0.15, 1),
            (0.8, 0.2, 0.1, 1),
            (0.72, 0.55, 0.36, 1),
            (0.66, 0.5, 0.32, 1),
        ),
        "white_bag": BaggingInstance(
            CHIPS,
            objects.ShoppingBagSize(0.19, 0.25, 0.14),
            (0.2, 0.45, 0.8, 1),
            (0.95, 0.95, 0.95, 1),
            (0.93, 0.93, 0.9, 1),
            (0.88, 0.88, 0.85, 1),
            (0.6, 0.15, 0.15, 1),
        ),
        "small_green_chips": BaggingInstance(
            objects.SnackBagSize(0.125, 0.058, 0.042, 0.07),
            objects.ShoppingBagSize(),
            (0.3, 0.65, 0.3, 1),
            (0.95, 0.9, 0.3, 1),
            (0.72, 0.55, 0.36, 1),
            (0.66, 0.5, 0.32, 1),
        ),
        "deep_red_bag": BaggingInstance(
            CHIPS,
            objects.ShoppingBagSize(0.21, 0.27, 0.17),
            (0.9, 0.75, 0.15, 1),
            (0.8, 0.2, 0.1, 1),
            (0.6, 0.12, 0.12, 1),
            (0.55, 0.1, 0.1, 1),
            (0.9, 0.9, 0.9, 1),
        ),
    }
    params: BaggingInstance
    object_names = ("chips", "bag")
    graspable_objects = ("chips", "bag_handle")

    def build(self, spec: mujoco.MjSpec) -> None:
        p = self.params
        objects.add_snack_bag(spec, "chips", p.chips, p.chips_rgba, p.seal_rgba)
        objects.add_shopping_bag(spec, "bag", p.bag, p.bag_rgba, p.flap_rgba, p.handle_rgba)

    def placements(self) -> dict[str, Placement]:
        """The shopping bag on the robot's left, its front (the side away from the flap's hinge) facing the
        robot (yaw π ± 12°), its centre x ∈ [-0.27, -0.18] m, y ∈ [-0.03, 0.11] m (the hand lifting the
        handle needs room between the bag and the chest); the chip bag on the
        robot's right (x ∈ [-0.33, -0.21] m, y ∈ [-0.30, -0.17] m), its long side between the robot's
        forward and its right (yaw -45° ± 45°, as the snack bag). Footprints are circles: the shopping
        bag's is its half diagonal, the chips' their half length."""
        c, b = self.params.chips, self.params.bag
        return {
            "bag": Placement(
                (-0.27, -0.18), (-0.03, 0.11), (np.pi - 0.21, np.pi + 0.21), 0.5 * np.hypot(b.depth_m, b.width_m)
            ),
            "chips": Placement((-0.33, -0.21), (-0.30, -0.17), (-np.pi / 2, 0.0), 0.5 * c.length_m + 0.01),
        }

    def bind(self, model: mujoco.MjModel) -> None:
        super().bind(model)
        self._chips = model.body("chips").id
        self._bag = model.body("bag").id
        j = model.joint("bag_flap_hinge").id
        self._hinge_qpos = int(model.jnt_qposadr[j])
        self._hinge_dof = int(model.jnt_dofadr[j])
        self._hinge_site = model.site("bag_hinge").id
        self._handle_site = model.site("bag_handle").id
        self._pivot_site = model.site("bag_handle_pivot").id
        j = model.joint("bag_handle_hinge").id
        self._handle_qpos = int(model.jnt_qposadr[j])
        self._handle_dof = int(model.jnt_dofadr[j])
        self._footprint_chips = objects.snack_bag_footprint(self.params.chips, N_FOOTPRINT_POINTS)
        self._robot_bodies = robot_body_ids(model)

    def reset(self, model: mujoco.MjModel, data: mujoco.MjData, rng: np.random.Generator) -> None:
        data.qpos[self._hinge_qpos] = data.qpos[self._handle_qpos] = 0.0
        data.qvel[self._hinge_dof] = data.qvel[self._handle_dof] = 0.0

    # --- state ---
    def flap_angle_rad(self, data: mujoco.MjData) -> float:
        return float(data.qpos[self._hinge_qpos])

    def hinge(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """The flap hinge's centre (world, metres) and its axis (world; positive rotation opens the mouth)."""
        R = data.xmat[self._bag].reshape(3, 3)
        return data.site_xpos[self._hinge_site].copy(), -R[:, 1]

    def handle_point(self, data: mujoco.MjData, angle_rad: float | None = None) -> np.ndarray:
        """The centre of the handle's bar (world, metres): now when ``angle_rad`` is None, else with the flap at
        ``angle_rad`` and the handle standing straight up from its pivot (as it hangs from a hand that lifts it
        without turning)."""
        if angle_rad is None:
            return data.site_xpos[self._handle_site].copy()
        centre, axis = self.hinge(data)
        pivot = centre + rotation_about(axis, angle_rad - self.flap_angle_rad(data)) @ (
            data.site_xpos[self._pivot_site] - centre
        )
        return pivot + np.array([0.0, 0.0, self.params.bag.handle_height_m])

    def towards_hinge(self, data: mujoco.MjData) -> np.ndarray:
        """The horizontal unit vector (world) from the bag's front towards the flap's hinge (its back)."""
        back = -data.xmat[self._bag].reshape(3, 3)[:, 0]
        back[2] = 0.0
        return back / np.linalg.norm(back)

    # --- scoring ---
    def footprint(self, data: mujoco.MjData) -> np.ndarray:
        """(N_FOOTPRINT_POINTS, 3) the chip bag's footprint points in the world frame, metres."""
        R = data.xmat[self._chips].reshape(3, 3)
        return self._footprint_chips @ R.T + data.xpos[self._chips]

    def in_bag(self, data: mujoco.MjData, points_world_m: np.ndarray) -> np.ndarray:
        """Which points lie in the shopping bag's inner volume (inside its walls, above its floor, below its rim)."""
        b = self.params.bag
        R = data.xmat[self._bag].reshape(3, 3)
        return objects.inside_open_box(
            points_world_m, data.xpos[self._bag], R, b.depth_m, b.width_m, b.height_m, b.wall_m
        )

    def in_bag_share(self, data: mujoco.MjData) -> float:
        return float(np.mean(self.in_bag(data, self.footprint(data))))

    def chips_held(self, data: mujoco.MjData) -> bool:
        """Whether the chip bag touches any part of the robot now."""
        return touching(self.model, data, self._chips, self._bag, self._robot_bodies)[1]

    def success(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        if self.in_bag_share(data) <= IN_BAG_SHARE:
            return False
        on_bag, held = touching(self.model, data, self._chips, self._bag, self._robot_bodies)
        return on_bag and not held

    def metrics(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        return {
            "chips_in_bag_share": self.in_bag_share(data),
            "chips_held": self.chips_held(data),
            "flap_angle_deg": float(np.rad2deg(self.flap_angle_rad(data))),
        }

    def summary(self, info: dict) -> str:
        held = ", held" if info["chips_held"] else ""
        share, flap = 100 * info["chips_in_bag_share"], info["flap_angle_deg"]
        return f"{share:.0f}% of the chips in the bag{held}, flap at {flap:.0f}°"

    def interaction_points(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The flap's handle now (``bag/handle``) and with the mouth held open (``bag/handle_open``,
        ``HOLD_OPEN_DEG``); the chip bag's grasp point (its centre, half its thickness up) and the drop
        point: where that grasp point is when the chips, level, hang ``DROP_ABOVE_RIM_M`` above the rim over
        the mouth's free front part (halfway between its front wall and the flap's edge at
        ``DROP_CLEAR_OF_DEG``,
        ``DROP_TOWARDS_HAND`` of the way across towards the carrying hand)."""
        c, b = self.params.chips, self.params.bag
        R_chips = data.xmat[self._chips].reshape(3, 3)
        grasp = data.xpos[self._chips] + R_chips @ np.array([0.0, 0.0, c.thickness_m / 2])
        d = b.depth_m / 2
        front_inner = d - b.wall_m
        flap_edge = -d + b.depth_m * np.cos(np.deg2rad(DROP_CLEAR_OF_DEG))
        R_bag = data.xmat[self._bag].reshape(3, 3)
        towards = np.sign(R_bag[:, 1] @ (grasp - data.xpos[self._bag]))  # the bag's local y towards the chips
        y = towards * DROP_TOWARDS_HAND * (b.width_m / 2 - b.wall_m)
        drop_local = np.array([0.5 * (front_inner + flap_edge), y, b.height_m + DROP_ABOVE_RIM_M + c.thickness_m])
        drop = data.xpos[self._bag] + R_bag @ drop_local
        return {
            "bag/handle": self.handle_point(data),
            "bag/handle_open": self.handle_point(data, np.deg2rad(HOLD_OPEN_DEG)),
            "chips/grasp": grasp,
            "bag/drop": drop,
        }

    def drop_fingers(self, data: mujoco.MjData, side: str) -> np.ndarray:
        """Where the ``side`` hand carrying the chips from above points its fingers when it lets them fall
        (world, horizontal): along the mouth's depth, so the chips lie across it, within
        ``DROP_MAX_SKEW_RAD`` of that, as near as allowed to the hand's natural forward-and-inward."""
        R_bag = data.xmat[self._bag].reshape(3, 3)
        R_mouth = np.column_stack([R_bag[:, 1], -R_bag[:, 0], R_bag[:, 2]])  # its local y along the bag's depth
        return across_body(R_mouth, side, DROP_MAX_SKEW_RAD)

    def handle_fingers(self, data: mujoco.MjData, side: str) -> np.ndarray:
        """Where the ``side`` hand taking the flap's handle from above points its fingers (world, horizontal,
        flap shut): across the bar, towards the hinge, within ``HANDLE_MAX_SKEW_RAD`` of square, as near as
        allowed to the hand's natural forward-and-inward."""
        R_bag = data.xmat[self._bag].reshape(3, 3)
        R_bar = np.column_stack([R_bag[:, 1], -R_bag[:, 0], R_bag[:, 2]])  # its local y along the bag's depth
        f = across_body(R_bar, side, HANDLE_MAX_SKEW_RAD)
        back = self.towards_hinge(data)
        return f if f @ back > 0 else -f

    def interaction_sides(self, points: dict[str, np.ndarray]) -> dict[str, str]:
        """The hand on the chips' side takes them and drops them in; the other holds the flap."""
        chips_side = side_of(points["chips/grasp"])
        other = "left" if chips_side == "right" else "right"
        return {name: (other if name.startswith("bag/handle") else chips_side) for name in points}

    def human_demo_script(self, scene: DemoSceneView) -> list[Subgoal]:
        """The hand on the bag's side takes the flap's handle from above (palm down, fingers towards the
        hinge, a power grasp round the bar) and, as the other hand reaches over the chips (both at once),
        lifts it without turning (the handle turns on its own hinge), swinging the flap open to
        ``HOLD_OPEN_DEG``, and holds it; the other hand takes the chips from above
        round their middle, lifts them, carries them over the mouth's free front part, turned to lie across
        it, lets them fall in and goes up; then the holding hand lets the flap go and goes up."""
        d = scene.data
        c = self.params.chips
        pts = self.interaction_points(scene.model, d)
        sides = self.interaction_sides(pts)
        hold, carry = sides["bag/handle"], sides["chips/grasp"]
        up = np.array([0.0, 0.0, 1.0])
        centre, axis = self.hinge(d)
        R_hold = hand_frame(self.handle_fingers(d, hold), -up)
        h_local = np.array([0.1, 0.035, 0.0])  # the bar in the hand frame (along the fingers, off the palm)
        wrist_h = pts["bag/handle"] - R_hold @ h_local
        wrist_h_open = pts["bag/handle_open"] - R_hold @ h_local
        bar_pivot = centre + np.array([0.0, 0.0, self.params.bag.handle_height_m])  # the bar's arc's centre
        R_take = hand_frame(across_body(d.xmat[self._chips].reshape(3, 3), carry, MAX_SKEW_RAD), -up)
        g_local = np.array([0.075, 0.5 * c.thickness_m + 0.014, 0.0])  # the chips' middle in the hand frame
        grasp = pts["chips/grasp"] - R_take @ g_local
        lift = grasp + 0.12 * up
        R_drop = hand_frame(self.drop_fingers(d, carry), -up)
        drop = pts["bag/drop"] - R_drop @ g_local
        return [
            Subgoal("reach", hold, wrist_h + 0.10 * up, R_hold, "open", 1.0, "reach", "bag"),
            Subgoal("reach", hold, wrist_h, R_hold, "open", 0.5, "reach", "bag", pause_s=0.1),
            Subgoal("grasp", hold, wrist_h, R_hold, "power", 0.5, "reach", "bag", pause_s=0.2, attach="bag_handle"),
            Subgoal(
                "push",
                hold,
                wrist_h_open,
                R_hold,
                "power",
                1.2,
                "manipulation",
                "bag",
                pivot_m=bar_pivot,
                axis=axis,
                arc_point_in_hand_m=h_local,
                with_next=True,
            ),
            Subgoal("reach", carry, grasp + 0.12 * up, R_take, "open", 1.2, "reach", "chips"),
            Subgoal("reach", carry, grasp + 0.03 * up, R_take, "open", 0.5, "reach", "chips", pause_s=0.1),
            Subgoal("grasp", carry, grasp, R_take, "power", 0.7, "reach", "chips", pause_s=0.2, attach="chips"),
            Subgoal("transport", carry, lift, R_take, "power", 0.8, "manipulation", "chips", "bag"),
            Subgoal(
                "transport",
                carry,
                drop,
                R_drop,
                "power",
                1.3,
                "manipulation",
                "chips",
                "bag",
                pause_s=0.2,
                detach="chips",
            ),
            Subgoal("release", carry, drop + 0.12 * up, R_drop, "open", 0.8, "release", "chips", pause_s=0.2),
            Subgoal("release", hold, wrist_h_open, R_hold, "open", 0.4, "release", "bag", detach="bag_handle"),
            Subgoal(
                "release", hold, wrist_h_open + 0.06 * up - 0.05 * R_hold[:, 0], R_hold, "open", 0.6, "release", "bag"
            ),
        ]

    def extra_state(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        return np.array([data.qpos[self._hinge_qpos], data.qpos[self._handle_qpos]])
