"""Plush-toy-in-basket (``OkamiToy-v0``): a light plush puppy lies on the table on the robot's right and an
open basket stands in front of the robot; the robot picks the toy up and drops it into the basket.

Success: more than half of the toy's sample points (``N_SAMPLE_POINTS`` spread uniformly through its
volume) inside the basket's inner volume (within its walls, between its floor and its rim).
Metrics: ``toy_in_basket_share`` (that share, 0–1), ``toy_height_m`` (the toy's lowest sample point above
the table top).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import mujoco
import numpy as np

from okami_envs import objects
from okami_envs.geometry import across_body, hand_frame
from okami_envs.robot import side_of
from okami_envs.tasks.base import DemoSceneView, Placement, Task
from okami_envs.tasks.subgoals import Subgoal

IN_BASKET_SHARE: float = 0.5
N_SAMPLE_POINTS: int = 200
GRASP_AT: tuple[float, float] = (0.0, 0.21)
"""Where a hand takes the toy, in shares of its length: the middle of its body (along its nose, up)."""
DROP_ABOVE_RIM_M: float = 0.04
"""How far above the basket's rim the toy's lowest point is when the hand lets it fall."""
DROP_TOWARDS_HAND: float = 0.2
"""Where over the basket the toy is let fall: this share of the basket's inner half width from its centre
towards the hand that carries it (the near half, as a person drops a toy in; it keeps the far right arm's
reach short)."""


@dataclass(frozen=True)
class ToyInstance:
    """One object variation of the task: the toy's size and colours, the basket's size and colours."""

    toy: objects.ToySize
    basket: objects.BasketSize
    toy_rgba: objects.Rgba
    accent_rgba: objects.Rgba
    basket_rgba: objects.Rgba
    rim_rgba: objects.Rgba


class ToyTask(Task):
    name = "toy"
    env_id = "OkamiToy-v0"
    instruction = "put the plush toy in the basket"
    max_episode_steps = 300  # 15 s at 20 Hz
    instances: ClassVar[dict[str, ToyInstance]] = {
        "default": ToyInstance(
            objects.ToySize(0.12),
            objects.BasketSize(),
            (0.55, 0.36, 0.2, 1),
            (0.85, 0.72, 0.55, 1),
            (0.62, 0.45, 0.25, 1),
            (0.45, 0.3, 0.15, 1),
        ),
        "small_pink": ToyInstance(
            objects.ToySize(0.105, 0.045),
            objects.BasketSize(0.16, 0.24, 0.075),
            (0.95, 0.6, 0.7, 1),
            (0.98, 0.9, 0.9, 1),
            (0.92, 0.92, 0.9, 1),
            (0.7, 0.7, 0.68, 1),
        ),
        "large_white": ToyInstance(
            objects.ToySize(0.135, 0.08),
            objects.BasketSize(0.20, 0.28, 0.085),
            (0.93, 0.92, 0.88, 1),
            (0.2, 0.2, 0.2, 1),
            (0.25, 0.4, 0.7, 1),
            (0.15, 0.25, 0.5, 1),
        ),
        "green_shallow_basket": ToyInstance(
            objects.ToySize(0.12),
            objects.BasketSize(0.18, 0.26, 0.065),
            (0.35, 0.6, 0.3, 1),
            (0.95, 0.85, 0.3, 1),
            (0.3, 0.3, 0.32, 1),
            (0.6, 0.2, 0.2, 1),
        ),
    }
    params: ToyInstance
    object_names = ("toy", "basket")
    graspable_objects = ("toy",)

    def build(self, spec: mujoco.MjSpec) -> None:
        p = self.params
        objects.add_plush_toy(spec, "toy", p.toy, p.toy_rgba, p.accent_rgba)
        objects.add_basket(spec, "basket", p.basket, p.basket_rgba, p.rim_rgba)

    def placements(self) -> dict[str, Placement]:
        """The toy on the robot's right (x ∈ [-0.33, -0.21] m, y ∈ [-0.29, -0.15] m), lying with its nose
        between the robot's forward and its right (yaw -45° ± 45°: a hand reaching from the robot's right
        takes it square across the body without turning the wrist out); the basket in
        front of the robot, its long side across (yaw ±15°), its centre x ∈ [-0.24, -0.12] m, y ∈ [-0.05,
        0.08] m: the right arm carries the toy over its right half. Footprints are circles: the basket's is its half
        diagonal."""
        b, t = self.params.basket, self.params.toy
        return {
            "toy": Placement((-0.33, -0.21), (-0.29, -0.15), (-np.pi / 2, 0.0), 0.55 * t.length_m + 0.01),
            "basket": Placement((-0.24, -0.12), (-0.05, 0.08), (-0.26, 0.26), 0.5 * np.hypot(b.depth_m, b.width_m)),
        }

    def bind(self, model: mujoco.MjModel) -> None:
        super().bind(model)
        self._toy = model.body("toy").id
        self._basket = model.body("basket").id
        self._points_toy = toy_sample_points(model, self._toy, N_SAMPLE_POINTS)

    # --- scoring ---
    def toy_points(self, data: mujoco.MjData) -> np.ndarray:
        """(N_SAMPLE_POINTS, 3) the toy's sample points in the world frame, metres."""
        R = data.xmat[self._toy].reshape(3, 3)
        return self._points_toy @ R.T + data.xpos[self._toy]

    def in_basket(self, data: mujoco.MjData, points_world_m: np.ndarray) -> np.ndarray:
        """Which points lie in the basket's inner volume (inside its walls, above its floor, below its rim)."""
        b = self.params.basket
        R = data.xmat[self._basket].reshape(3, 3)
        return objects.inside_open_box(
            points_world_m, data.xpos[self._basket], R, b.depth_m, b.width_m, b.height_m, b.wall_m
        )

    def in_basket_share(self, data: mujoco.MjData) -> float:
        return float(np.mean(self.in_basket(data, self.toy_points(data))))

    def success(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        return self.in_basket_share(data) > IN_BASKET_SHARE

    def metrics(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        from okami_envs.scene import TABLE_TOP_Z_M

        return {
            "toy_in_basket_share": self.in_basket_share(data),
            "toy_height_m": float(self.toy_points(data)[:, 2].min() - TABLE_TOP_Z_M),
        }

    def summary(self, info: dict) -> str:
        return f"{100 * info['toy_in_basket_share']:.0f}% of the toy in the basket"

    def interaction_points(self, model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, np.ndarray]:
        """The toy's grasp point (``GRASP_AT``: the middle of its body) and the drop point: where that grasp
        point is when the toy, level, hangs ``DROP_ABOVE_RIM_M`` above the basket's rim, ``DROP_TOWARDS_HAND``
        of the way from its centre to its inner wall on the toy's side."""
        t, b = self.params.toy, self.params.basket
        R = data.xmat[self._toy].reshape(3, 3)
        grasp = data.xpos[self._toy] + R @ np.array([GRASP_AT[0], 0.0, GRASP_AT[1]]) * t.length_m
        Rb = data.xmat[self._basket].reshape(3, 3)
        towards = 1.0 if side_of(grasp) == "left" else -1.0  # the basket's local +y is the robot's left
        drop_local = np.array(
            [
                0.0,
                towards * DROP_TOWARDS_HAND * (b.width_m / 2 - b.wall_m),
                b.height_m + DROP_ABOVE_RIM_M + GRASP_AT[1] * t.length_m,
            ]
        )
        return {"toy/grasp": grasp, "basket/drop": data.xpos[self._basket] + Rb @ drop_local}

    def interaction_sides(self, points: dict[str, np.ndarray]) -> dict[str, str]:
        """The hand that takes the toy also drops it: both points belong to the toy's side."""
        side = side_of(points["toy/grasp"])
        return {name: side for name in points}

    def human_demo_script(self, scene: DemoSceneView) -> list[Subgoal]:
        """The person takes the toy from above round the middle of its body with the hand on its side (palm
        down, fingers across the body as :func:`~okami_envs.geometry.across_body` says), lifts it clear of
        the basket's rim, carries it over the basket's near half (:meth:`interaction_points`), lets it fall
        and takes the open hand up."""
        d = scene.data
        t, b = self.params.toy, self.params.basket
        pts = self.interaction_points(scene.model, d)
        c, drop = pts["toy/grasp"], pts["basket/drop"]
        side = side_of(c)
        up = np.array([0.0, 0.0, 1.0])
        f = across_body(d.xmat[self._toy].reshape(3, 3), side)
        R = hand_frame(f, -up)
        g_local = np.array([0.075, 0.2 * t.length_m + 0.014, 0.0])  # the body's middle in the hand frame
        wrist_for = lambda point: point - R @ g_local  # noqa: E731
        grasp = wrist_for(c)
        lift = grasp + (b.height_m + DROP_ABOVE_RIM_M + 0.04) * up  # the toy's belly clears the rim
        above = wrist_for(drop)
        return [
            Subgoal("reach", side, grasp + 0.12 * up, R, "open", 1.0, "reach", "toy"),
            Subgoal("reach", side, grasp + 0.03 * up, R, "open", 0.5, "reach", "toy", pause_s=0.1),
            Subgoal("grasp", side, grasp, R, "power", 0.7, "reach", "toy", pause_s=0.2, attach="toy"),
            Subgoal("transport", side, lift, R, "power", 0.8, "manipulation", "toy", "basket"),
            Subgoal(
                "transport", side, above, R, "power", 1.2, "manipulation", "toy", "basket", pause_s=0.3, detach="toy"
            ),
            Subgoal("release", side, above + 0.08 * up, R, "open", 0.9, "release", "toy"),
        ]


def toy_sample_points(model: mujoco.MjModel, body_id: int, n: int) -> np.ndarray:
    """(n, 3) points spread uniformly through the volume of body ``body_id``'s collision geoms (spheres,
    ellipsoids, capsules), in the body's frame, metres; drawn by rejection from the geoms' bounding box with
    a fixed seed, so that every env scores the same points."""
    geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == body_id]
    rng = np.random.default_rng(0)
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for g in geoms:
        r = float(model.geom_rbound[g])
        lo, hi = np.minimum(lo, model.geom_pos[g] - r), np.maximum(hi, model.geom_pos[g] + r)
    kept: list[np.ndarray] = []
    while sum(len(k) for k in kept) < n:
        p = rng.uniform(lo, hi, size=(4 * n, 3))
        inside = np.zeros(len(p), dtype=bool)
        for g in geoms:
            R = np.empty(9)
            mujoco.mju_quat2Mat(R, model.geom_quat[g])
            local = (p - model.geom_pos[g]) @ R.reshape(3, 3)
            size = model.geom_size[g]
            gtype = model.geom_type[g]
            if gtype == mujoco.mjtGeom.mjGEOM_SPHERE:
                inside |= np.linalg.norm(local, axis=1) < size[0]
            elif gtype == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
                inside |= np.sum((local / size) ** 2, axis=1) < 1.0
            elif gtype == mujoco.mjtGeom.mjGEOM_CAPSULE:
                z = np.clip(local[:, 2], -size[1], size[1])
                inside |= np.linalg.norm(local - np.outer(z, [0, 0, 1]), axis=1) < size[0]
            else:
                raise ValueError(f"toy geom {model.geom(g).name!r}: sample points need spheres, ellipsoids, capsules")
        kept.append(p[inside])
    return np.concatenate(kept)[:n]
