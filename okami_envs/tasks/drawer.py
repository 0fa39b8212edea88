"""Close-the-drawer (``OkamiDrawer-v0``): a cabinet stands on the table with its drawer open by
10–16 cm; the robot pushes it shut.

Success: the drawer is within 1 cm of closed (slide joint ≤ 0.01 m).
Metrics: ``drawer_open_m`` (current opening), ``okami_drawer_criterion`` (the OKAMI release's looser
check: within 6 cm of closed).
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

CLOSED_TOL_M: float = 0.01
OKAMI_CLOSED_TOL_M: float = 0.06
OPEN_RANGE_M: tuple[float, float] = (0.10, 0.16)


@dataclass(frozen=True)
class DrawerInstance:
    """One object variation of the task: the cabinet's size and its body's and drawer's colours (RGBA)."""

    size: objects.CabinetSize
    body_rgba: objects.Rgba
    drawer_rgba: objects.Rgba


class DrawerTask(Task):
    name = "drawer"
    env_id = "OkamiDrawer-v0"
    instruction = "close the drawer"
    max_episode_steps = 200  # 10 s at 20 Hz
    release_check = "drawer within 6 cm of closed"
    instances: ClassVar[dict[str, DrawerInstance]] = {
        "default": DrawerInstance(objects.CabinetSize(0.30, 0.22, 0.18), (0.82, 0.78, 0.7, 1), (0.55, 0.38, 0.22, 1)),
        "small_white": DrawerInstance(
            objects.CabinetSize(0.26, 0.20, 0.16), (0.95, 0.95, 0.95, 1), (0.3, 0.5, 0.75, 1)
        ),
        "wide_dark": DrawerInstance(objects.CabinetSize(0.38, 0.24, 0.20), (0.25, 0.22, 0.2, 1), (0.7, 0.25, 0.2, 1)),
        "tall_green": DrawerInstance(objects.CabinetSize(0.30, 0.22, 0.22), (0.35, 0.55, 0.35, 1), (0.9, 0.85, 0.5, 1)),
    }
    params: DrawerInstance
    object_names = ("cabinet",)

    def build(self, spec: mujoco.MjSpec) -> None:
        p = self.params
        objects.add_cabinet(spec, "cabinet", p.size, p.body_rgba, p.drawer_rgba, (0.15, 0.15, 0.15, 1))

    def placements(self) -> dict[str, Placement]:
        """The cabinet's front faces the robot (yaw π ± 15°); the closed drawer front lies 22–32 cm
        ahead of the table's front edge (x ∈ [-0.18, -0.08] m), the cabinet centre ±15 cm sideways."""
        size = self.params.size
        return {"cabinet": Placement.facing_robot((-0.18, -0.08), size.depth_m, size.width_m, 0.08)}

    def bind(self, model: mujoco.MjModel) -> None:
        super().bind(model)
        j = model.joint("cabinet_drawer_slide").id
        self._slide_qpos = int(model.jnt_qposadr[j])
        self._slide_dof = int(model.jnt_dofadr[j])
        self._front_site = model.site("cabinet_drawer_front").id
        self._cabinet_body = model.body("cabinet").id

    def reset(self, model: mujoco.MjModel, data: mujoco.MjData, rng: np.random.Generator) -> None:
        data.qpos[self._slide_qpos] = rng.uniform(*OPEN_RANGE_M)
        data.qvel[self._slide_dof] = 0.0

    def drawer_open_m(self, data: mujoco.MjData) -> float:
        return float(data.qpos[self._slide_qpos])

    def set_drawer_open_m(self, data: mujoco.MjData, open_m: float) -> None:
        data.qpos[self._slide_qpos] = open_m

    def success(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        return self.drawer_open_m(data) <= CLOSED_TOL_M

    def metrics(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        o = self.drawer_open_m(data)
        return {"drawer_open_m": o, "okami_drawer_criterion": bool(o <= OKAMI_CLOSED_TOL_M)}

    def summary(self, info: dict) -> str:
        return f"still open {1000 * info['drawer_open_m']:.1f} mm"

    def interaction_points(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The drawer front's centre now, and where it will be once closed."""
        front = data.site_xpos[self._front_site].copy()
        axis = data.xmat[self._cabinet_body].reshape(3, 3)[:, 0]
        return {"cabinet/push_start": front, "cabinet/push_end": front - axis * self.drawer_open_m(data)}

    def human_demo_script(self, scene: DemoSceneView) -> list[Subgoal]:
        """Reach in front of the open drawer with a flat hand (fingers up, palm to the drawer), push it
        shut, take the hand back. The hand on the cabinet's side does it."""

        pts = self.interaction_points(scene.model, scene.data)
        start, end = pts["cabinet/push_start"], pts["cabinet/push_end"]
        push = end - start
        push[2] = 0.0
        push /= np.linalg.norm(push)
        side = side_of(start)
        up = np.array([0.0, 0.0, 1.0])
        R = hand_frame(up, push)
        palm_half_m = 0.014
        wrist_drop_m = 0.05  # the wrist sits below the palm centre, fingers up
        # wrist for the palm on point p of the drawer front; the palm meets the handle first
        at = lambda p: p - (palm_half_m + objects.HANDLE_PROTRUSION_M) * push - wrist_drop_m * up  # noqa: E731
        pre = at(start) - 0.07 * push
        return [
            Subgoal("reach", side, pre, R, "flat", 1.3, "reach", "cabinet", pause_s=0.1),
            Subgoal("push", side, at(end) + 0.004 * push, R, "flat", 1.4, "manipulation", "cabinet", pause_s=0.2),
            Subgoal("release", side, at(end) - 0.10 * push + 0.04 * up, R, "open", 1.0, "release", "cabinet"),
        ]

    def extra_state(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        return np.array([data.qpos[self._slide_qpos]])
