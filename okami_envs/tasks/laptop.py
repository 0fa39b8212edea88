"""Close-the-laptop (``OkamiLaptop-v0``): a laptop stands on the table with its lid open 95–115°
(upright is 90°), held there by the hinge's friction; the robot pushes the lid shut.

Success: the lid closed onto the base (hinge angle below 5°).
Metrics: ``lid_angle_deg`` (the current opening).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import mujoco
import numpy as np

from okami_envs import objects
from okami_envs.geometry import hand_frame
from okami_envs.robot import side_of
from okami_envs.tasks.base import DemoSceneView, Placement, Task
from okami_envs.tasks.subgoals import Subgoal

CLOSED_DEG: float = 5.0
HOOK_DEPTH_M: float = 0.025
HOOK_OFF_M: float = 0.018
"""Where hooked fingers hold the lid: this far down its outer face from the free edge and this far off the
face (a finger's thickness); deep enough that a robot hand whose fingers curl 1 cm shorter than the
person's still holds the edge."""
OPEN_RANGE_DEG: tuple[float, float] = (95.0, 115.0)
# A lid leaning back cannot be pushed shut from the front, and the GR1's arm does not reach behind a lid
# open 95–115°: so a hand hooks its fingers over the top edge, pulls the lid past upright and, fingers
# still on the edge, presses it down.


@dataclass(frozen=True)
class LaptopInstance:
    """One object variation of the task: the laptop's size and its base, lid, screen and keyboard colours."""

    size: objects.LaptopSize
    base_rgba: objects.Rgba
    lid_rgba: objects.Rgba
    screen_rgba: objects.Rgba = (0.05, 0.07, 0.12, 1)
    keys_rgba: objects.Rgba = (0.12, 0.12, 0.12, 1)


class LaptopTask(Task):
    name = "laptop"
    env_id = "OkamiLaptop-v0"
    instruction = "close the laptop"
    max_episode_steps = 200  # 10 s at 20 Hz
    instances: ClassVar[dict[str, LaptopInstance]] = {
        "default": LaptopInstance(objects.LaptopSize(0.30, 0.18), (0.72, 0.73, 0.75, 1), (0.62, 0.63, 0.66, 1)),
        "small_white": LaptopInstance(objects.LaptopSize(0.26, 0.16), (0.94, 0.94, 0.92, 1), (0.9, 0.9, 0.88, 1)),
        "wide_black": LaptopInstance(
            objects.LaptopSize(0.34, 0.20, 0.022),
            (0.15, 0.15, 0.16, 1),
            (0.1, 0.1, 0.11, 1),
            keys_rgba=(0.3, 0.3, 0.3, 1),
        ),
        "blue": LaptopInstance(objects.LaptopSize(0.31, 0.19), (0.25, 0.35, 0.6, 1), (0.2, 0.3, 0.55, 1)),
    }
    params: LaptopInstance
    object_names = ("laptop",)

    def build(self, spec: mujoco.MjSpec) -> None:
        p = self.params
        objects.add_laptop(spec, "laptop", p.size, p.base_rgba, p.lid_rgba, p.screen_rgba, p.keys_rgba)

    def placements(self) -> dict[str, Placement]:
        """The laptop's front faces the robot (yaw π ± 15°), its front edge 2–11 cm ahead of the table's
        front edge (x ∈ [-0.38, -0.29] m), its centre ±15 cm sideways: the open lid's top edge, 9 cm
        behind the hinge at 115°, stays within the arm's reach."""
        size = self.params.size
        return {"laptop": Placement.facing_robot((-0.38, -0.29), size.depth_m, size.width_m, 0.06)}

    def bind(self, model: mujoco.MjModel) -> None:
        super().bind(model)
        j = model.joint("laptop_lid_hinge").id
        self._hinge_qpos = int(model.jnt_qposadr[j])
        self._hinge_dof = int(model.jnt_dofadr[j])
        self._hinge_site = model.site("laptop_hinge").id
        self._laptop_body = model.body("laptop").id

    def reset(self, model: mujoco.MjModel, data: mujoco.MjData, rng: np.random.Generator) -> None:
        data.qpos[self._hinge_qpos] = np.deg2rad(rng.uniform(*OPEN_RANGE_DEG))
        data.qvel[self._hinge_dof] = 0.0

    def lid_angle_rad(self, data: mujoco.MjData) -> float:
        return float(data.qpos[self._hinge_qpos])

    def set_lid_angle_rad(self, data: mujoco.MjData, angle_rad: float) -> None:
        data.qpos[self._hinge_qpos] = angle_rad

    def success(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        return self.lid_angle_rad(data) < np.deg2rad(CLOSED_DEG)

    def metrics(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        return {"lid_angle_deg": float(np.rad2deg(self.lid_angle_rad(data)))}

    def lid_frame(self, data: mujoco.MjData, angle_rad: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """For the lid at ``angle_rad`` (now when None): the unit vector from the hinge along the lid and
        the normal of the lid's outer face (up when closed), world frame."""
        R = data.xmat[self._laptop_body].reshape(3, 3)
        th = self.lid_angle_rad(data) if angle_rad is None else angle_rad
        return R @ np.array([np.cos(th), 0.0, np.sin(th)]), R @ np.array([-np.sin(th), 0.0, np.cos(th)])

    def summary(self, info: dict) -> str:
        return f"lid at {info['lid_angle_deg']:.0f}°"

    def hinge(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """The hinge's centre (world, metres) and its axis (world; positive rotation opens the lid)."""
        R = data.xmat[self._laptop_body].reshape(3, 3)
        return data.site_xpos[self._hinge_site].copy(), -R[:, 1]

    def towards_hinge(self, data: mujoco.MjData) -> np.ndarray:
        """The horizontal unit vector (world) from the laptop's front towards its hinge: where a hand
        hooking the lid from the front points its fingers."""
        back = -data.xmat[self._laptop_body].reshape(3, 3)[:, 0]
        back[2] = 0.0
        return back / np.linalg.norm(back)

    def interaction_points(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """Where a hand's curled fingers hook the lid: just behind the centre of its free edge, now and once
        the lid is closed (the edge then lies over the base's front)."""
        return {f"laptop/{name}": self.hook_point(data, th) for name, th in (("hook", None), ("hook_closed", 0.0))}

    def hook_point(self, data: mujoco.MjData, angle_rad: float | None = None) -> np.ndarray:
        """The point ``HOOK_DEPTH_M`` down the lid's outer face from the middle of its free edge and
        ``HOOK_OFF_M`` off it (world, metres), for the lid at ``angle_rad`` (now when None)."""
        centre, _ = self.hinge(data)
        along, outer = self.lid_frame(data, angle_rad)
        return centre + (self.params.size.depth_m - HOOK_DEPTH_M) * along + HOOK_OFF_M * outer

    def human_demo_script(self, scene: DemoSceneView) -> list[Subgoal]:
        """The hand level and palm down above the lid's top edge, fingers pointing over it; curl them down
        behind the edge (a hook) and swing the hand about the hinge, pulling the lid past upright and
        pressing it down onto the base; open the hand and lift it. The hand on the laptop's side does it."""
        d = scene.data
        centre, axis = self.hinge(d)
        side = side_of(centre)
        joints = scene.human_joint_poses()
        wrist_j, middle_j = (21, 40) if side == "right" else (20, 25)  # SMPL-H wrist and middle-finger base
        palm_m = float(np.linalg.norm(joints[middle_j, :3, 3] - joints[wrist_j, :3, 3]))
        back = self.towards_hinge(d)
        down = np.array([0.0, 0.0, -1.0])
        R = hand_frame(back + 0.2 * down, down)
        # where the hooked fingers' distal joints sit in the hand frame (fingers, palm normal), in palm
        # lengths (measured on the three demonstrators' hands)
        tips_hand = np.array([1.25 * palm_m, 0.42 * palm_m, 0.0])
        tips_in_hand = R @ tips_hand

        def wrist(angle_rad: float | None, over_m: float = 0.0, clear_m: float = 0.0) -> np.ndarray:
            """The wrist for the hooked fingers ``over_m`` beyond the edge along the lid, ``clear_m`` off it."""
            along, outer = self.lid_frame(d, angle_rad)
            return self.hook_point(d, angle_rad) + over_m * along + clear_m * outer - tips_in_hand

        shut = np.deg2rad(-3.0)
        return [
            Subgoal("reach", side, wrist(None, 0.08, 0.03), R, "open", 1.3, "reach", "laptop"),
            Subgoal("reach", side, wrist(None, 0.04, 0.02), R, "hook", 0.5, "reach", "laptop"),
            Subgoal("reach", side, wrist(None), R, "hook", 0.4, "reach", "laptop", pause_s=0.1),
            Subgoal(
                "push",
                side,
                wrist(shut),
                R,
                "hook",
                2.0,
                "manipulation",
                "laptop",
                pause_s=0.2,
                pivot_m=centre,
                axis=axis,
                arc_point_in_hand_m=tips_hand,
            ),
            Subgoal("release", side, wrist(0.0, 0.0, 0.08), R, "open", 0.8, "release", "laptop"),
        ]

    def extra_state(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        return np.array([data.qpos[self._hinge_qpos]])
