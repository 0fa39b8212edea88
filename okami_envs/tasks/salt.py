"""Sprinkle-salt (``OkamiSalt-v0``): a hollow salt bottle holding 20 loose grains and a bowl stand on
the table; the robot picks the bottle up, carries it over the bowl and tilts it.

Success: at least 3 grains inside the bowl (within its inner radius, between its floor and its rim,
and not inside the bottle).
Metrics: ``grains_in_bowl``, ``grains_spilled`` (off the bottle, not in the bowl),
``okami_pour_criterion`` (the OKAMI release's geometric check: the bottle's lid within 6 cm of the
bowl centre in xy and the bottle pointing down, i.e. its axis below horizontal).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import mujoco
import numpy as np

from okami_envs import objects
from okami_envs.geometry import hand_frame, rotation_about
from okami_envs.robot import side_of
from okami_envs.tasks.base import DemoSceneView, Placement, Task
from okami_envs.tasks.subgoals import Subgoal

N_GRAINS: int = 20
MIN_GRAINS_IN_BOWL: int = 3
OKAMI_LID_XY_TOL_M: float = 0.06


@dataclass(frozen=True)
class SaltInstance:
    """One object variation of the task: bottle and bowl sizes, and colours (RGBA in [0, 1])."""

    bottle: objects.BottleSize
    bowl: objects.BowlSize
    bottle_rgba: objects.Rgba
    lid_rgba: objects.Rgba
    bowl_rgba: objects.Rgba


class SaltTask(Task):
    name = "salt"
    env_id = "OkamiSalt-v0"
    instruction = "pick up the salt bottle and sprinkle salt into the bowl"
    max_episode_steps = 300  # 15 s at 20 Hz
    release_check = "lid over the bowl, bottle upside down, at any step"
    demo_revision = 2  # 1: frictionless grains; 2: grains that do not turn
    instances: ClassVar[dict[str, SaltInstance]] = {
        "default": SaltInstance(
            bottle=objects.BottleSize(0.022, 0.12),
            bowl=objects.BowlSize(0.075, 0.05),
            bottle_rgba=(0.95, 0.95, 0.92, 1),
            lid_rgba=(0.8, 0.1, 0.1, 1),
            bowl_rgba=(0.2, 0.35, 0.8, 1),
        ),
        "slim_bottle_small_bowl": SaltInstance(
            bottle=objects.BottleSize(0.019, 0.13, opening_radius_m=0.0125),
            bowl=objects.BowlSize(0.065, 0.045),
            bottle_rgba=(0.3, 0.6, 0.3, 1),
            lid_rgba=(0.9, 0.9, 0.9, 1),
            bowl_rgba=(0.85, 0.5, 0.15, 1),
        ),
        "stout_bottle_wide_bowl": SaltInstance(
            bottle=objects.BottleSize(0.025, 0.11),
            bowl=objects.BowlSize(0.09, 0.055),
            bottle_rgba=(0.15, 0.15, 0.5, 1),
            lid_rgba=(0.95, 0.8, 0.1, 1),
            bowl_rgba=(0.9, 0.9, 0.85, 1),
        ),
        "tall_bottle_deep_bowl": SaltInstance(
            bottle=objects.BottleSize(0.021, 0.14),
            bowl=objects.BowlSize(0.07, 0.07),
            bottle_rgba=(0.7, 0.3, 0.6, 1),
            lid_rgba=(0.2, 0.2, 0.2, 1),
            bowl_rgba=(0.4, 0.75, 0.75, 1),
        ),
    }
    params: SaltInstance
    object_names = ("bottle", "bowl")
    graspable_objects = ("bottle",)

    def build(self, spec: mujoco.MjSpec) -> None:
        p = self.params
        objects.add_salt_bottle(spec, "bottle", p.bottle, p.bottle_rgba, p.lid_rgba)
        objects.add_bowl(spec, "bowl", p.bowl, p.bowl_rgba)
        objects.add_grains(spec, "grain", N_GRAINS, (0.97, 0.97, 0.97, 1))

    def placements(self) -> dict[str, Placement]:
        """Bottle on the robot's right, bowl in front of the robot's centre; ±7–9 cm in x, ±6.5–10 cm in y,
        any yaw. The bowl stays within the pour reach of the right arm, which carries the bottle there:
        a bowl further left than y = 0.05 m puts the pour pose out of the GR1's reach (shoulder roll
        stops at 0), though a person standing in the robot's place reaches it."""
        bottle, bowl = self.params.bottle, self.params.bowl
        return {
            "bottle": Placement((-0.32, -0.18), (-0.30, -0.10), (-np.pi, np.pi), bottle.radius_m + 0.03),
            "bowl": Placement((-0.30, -0.14), (-0.08, 0.05), (-np.pi, np.pi), bowl.radius_m + 0.01),
        }

    def bind(self, model: mujoco.MjModel) -> None:
        super().bind(model)
        self._bottle = model.body("bottle").id
        self._bowl = model.body("bowl").id
        self._lid_site = model.site("bottle_lid").id
        self._grain_bodies = np.array([model.body(f"grain{i}").id for i in range(N_GRAINS)])

    def reset(self, model: mujoco.MjModel, data: mujoco.MjData, rng: np.random.Generator) -> None:
        """Fill the bottle: grains stacked in layers of 4 inside the tube, just touching nothing."""
        b = self.params.bottle
        adr = model.jnt_qposadr[model.body_jntadr[self._bottle]]
        base = data.qpos[adr : adr + 3]
        r_ring = max(b.radius_m - b.wall_m - objects.GRAIN_RADIUS_M - 0.002, 0.0)
        dz = 2 * objects.GRAIN_RADIUS_M + 0.001
        for i, grain in enumerate(self._grain_bodies):
            layer, k = divmod(i, 4)
            a = np.pi / 2 * k + (np.pi / 4) * (layer % 2)
            objects.place_grain(
                model,
                data,
                grain,
                base + [r_ring * np.cos(a), r_ring * np.sin(a), b.wall_m + objects.GRAIN_RADIUS_M + 0.001 + dz * layer],
            )

    # --- scoring ---
    def grains_in_bowl(self, data: mujoco.MjData) -> int:
        bowl = self.params.bowl
        p = data.xpos[self._grain_bodies]
        c = data.xpos[self._bowl]
        z_axis = data.xmat[self._bowl].reshape(3, 3)[:, 2]
        rel = p - c
        h = rel @ z_axis
        r = np.linalg.norm(rel - np.outer(h, z_axis), axis=1)
        inside = (r < bowl.radius_m - bowl.wall_m) & (h > -0.005) & (h < bowl.height_m + 0.005)
        return int(np.count_nonzero(inside & ~self._in_bottle(data)))

    def grains_in_bottle(self, data: mujoco.MjData) -> int:
        return int(np.count_nonzero(self._in_bottle(data)))

    def _in_bottle(self, data: mujoco.MjData) -> np.ndarray:
        b = self.params.bottle
        rel = data.xpos[self._grain_bodies] - data.xpos[self._bottle]
        R = data.xmat[self._bottle].reshape(3, 3)
        local = rel @ R
        return (
            (np.hypot(local[:, 0], local[:, 1]) < b.radius_m)
            & (local[:, 2] > -0.005)
            & (local[:, 2] < b.height_m + 0.005)
        )

    def success(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        return self.grains_in_bowl(data) >= MIN_GRAINS_IN_BOWL

    def okami_pour_criterion(self, data: mujoco.MjData) -> bool:
        lid = data.site_xpos[self._lid_site]
        bowl = data.xpos[self._bowl]
        axis_z = data.xmat[self._bottle].reshape(3, 3)[2, 2]  # world-z component of the bottle's axis
        return bool(np.linalg.norm(lid[:2] - bowl[:2]) < OKAMI_LID_XY_TOL_M and axis_z < 0.0)

    def metrics(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        n_bowl = self.grains_in_bowl(data)
        return {
            "grains_in_bowl": n_bowl,
            "grains_spilled": N_GRAINS - n_bowl - self.grains_in_bottle(data),
            "okami_pour_criterion": self.okami_pour_criterion(data),
        }

    def human_demo_script(self, scene: DemoSceneView) -> list[Subgoal]:
        """The person grasps the bottle from its right side with the right hand (power grasp, thumb up),
        lifts it over the bowl, turns the forearm to pour for 1.2 s, turns it back, puts the bottle
        back where it stood and lets go."""

        d = scene.data
        b = self.params.bottle
        c = d.xpos[self._bottle] + np.array([0.0, 0.0, 0.45 * b.height_m])  # grasp point on the axis
        bowl = d.xpos[self._bowl]
        up = np.array([0.0, 0.0, 1.0])
        shoulder = scene.human_joint_poses()[17, :3, 3]  # right_shoulder
        f = c - shoulder
        f[2] = 0.0
        f /= np.linalg.norm(f)  # fingers point forward, from the shoulder towards the bottle
        n = np.cross(up, f)  # palm faces left, towards the bottle; thumb up
        R = hand_frame(f, n)
        g_local = np.array([0.06, b.radius_m + 0.013, 0.0])  # bottle axis in the hand frame (fingers, normal, lateral)
        wrist_for = lambda axis_point, Rh: axis_point - Rh @ g_local  # noqa: E731
        grasp = wrist_for(c, R)
        pre = grasp - 0.08 * n + 0.03 * up
        # pour: turn the forearm (about the fingers' axis) so the lid tips towards the bowl
        to_bowl = bowl - c
        to_bowl[2] = 0.0
        turn = np.sign(np.cross(f, to_bowl) @ up) or 1.0  # +1: the bowl is to the left of the fingers
        theta = np.deg2rad(115.0) * turn
        rot = rotation_about(f, -theta)
        R_pour = rot @ R
        u = rot @ up  # the bottle's axis when poured
        bowl_top = bowl[2] + self.params.bowl.height_m
        lid_off = 0.55 * b.height_m  # grasp point → lid, along the bottle's axis
        carry_z = bowl_top + b.height_m + 0.05  # the bottle's bottom clears the bowl's rim while carried
        lift = grasp + (carry_z - b.height_m + 0.45 * b.height_m - c[2]) * up
        above = wrist_for(np.array([bowl[0], bowl[1], carry_z - b.height_m + 0.45 * b.height_m]), R)
        lid_goal = bowl + np.array([0.0, 0.0, self.params.bowl.height_m + 0.06])
        pour = wrist_for(lid_goal - lid_off * u, R_pour)
        return [
            Subgoal(
                "reach", "right", pre + 0.12 * up, R, "open", 0.8, "reach", "bottle"
            ),  # over the top, not through it
            Subgoal("reach", "right", pre, R, "open", 0.6, "reach", "bottle", pause_s=0.1),
            Subgoal("grasp", "right", grasp, R, "power", 0.7, "reach", "bottle", pause_s=0.2, attach="bottle"),
            Subgoal("transport", "right", lift, R, "power", 0.8, "manipulation", "bottle", "bowl"),
            Subgoal("transport", "right", above, R, "power", 1.2, "manipulation", "bottle", "bowl"),
            Subgoal("tilt", "right", pour, R_pour, "power", 1.0, "manipulation", "bottle", "bowl", pause_s=1.2),
            Subgoal("tilt", "right", above, R, "power", 0.8, "manipulation", "bottle", "bowl"),
            Subgoal("transport", "right", lift, R, "power", 1.2, "manipulation", "bottle", None),
            Subgoal(
                "transport",
                "right",
                grasp + 0.003 * up,
                R,
                "power",
                0.8,
                "manipulation",
                "bottle",
                None,
                pause_s=0.2,
                detach="bottle",
            ),
            Subgoal("release", "right", pre + 0.05 * up, R, "open", 1.0, "release", "bottle"),
        ]

    def interaction_sides(self, points: dict[str, np.ndarray]) -> dict[str, str]:
        """The hand that takes the bottle also pours: both points belong to the bottle's side."""
        side = side_of(points["bottle/grasp"])
        return {name: side for name in points}

    def summary(self, info: dict) -> str:
        return f"{info['grains_in_bowl']} grains in the bowl"

    def interaction_points(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The bottle's grasp point (its axis at 45% height) and the pour point 15 cm above the bowl."""
        b = self.params.bottle
        R = data.xmat[self._bottle].reshape(3, 3)
        return {
            "bottle/grasp": data.xpos[self._bottle] + R[:, 2] * 0.45 * b.height_m,
            "bowl/pour": data.xpos[self._bowl] + np.array([0.0, 0.0, 0.15]),
        }
