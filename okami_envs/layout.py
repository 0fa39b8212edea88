"""Layout sampling: where every object goes at reset. Shared by the robot envs and the human-demo scenes,
so that a seed means the same layout in both."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from okami_envs.geometry import yaw_quat
from okami_envs.tasks.base import Placement, Task

DISTRACTOR_REGION = Placement(
    x_range_m=(-0.36, 0.08), y_range_m=(-0.4, 0.4), yaw_range_rad=(-np.pi, np.pi), radius_m=0.0
)
CLEARANCE_M: float = 0.01
MAX_TRIES: int = 500
MAX_LAYOUTS: int = 20
"""Fresh layouts :func:`sample_layout` draws before it gives up: an early object can stand where a later one
has no room (toy seed 588: the toy in the corner of its region that the basket's region needs)."""


@dataclass(frozen=True)
class Distractor:
    """One clutter object: its body name, shape kind ('box', 'cylinder', 'sphere') and footprint radius (m)."""

    name: str
    kind: str
    radius_m: float


def add_distractors(spec: mujoco.MjSpec, n: int, rng: np.random.Generator) -> list[Distractor]:
    """Add ``n`` clutter objects (``distractor0`` …) of random kind and size (half extents 1.5–3.5 cm,
    up to 5 cm tall) to ``spec``; returns them for :func:`sample_layout`."""
    from okami_envs import objects

    out = []
    for i in range(n):
        kind = str(rng.choice(["box", "cylinder", "sphere"]))
        half = rng.uniform([0.015, 0.015, 0.015], [0.035, 0.035, 0.05])
        if kind == "cylinder":
            half[1] = half[0]
        if kind == "sphere":
            half[:] = half[0]
        name = f"distractor{i}"
        objects.add_distractor(spec, name, kind, half, (0.5, 0.5, 0.5, 1.0))
        out.append(Distractor(name, kind, float(np.hypot(half[0], half[1]) if kind == "box" else half[0])))
    return out


def recolour_distractors(
    model: mujoco.MjModel, distractors: list[Distractor], rng: np.random.Generator, lookalike_rgb: np.ndarray
) -> None:
    """Draw a new colour for every distractor (called at each reset): every second one (``distractor1``,
    ``distractor3`` …) takes a task object's colour (a row of ``lookalike_rgb`` (k, 3), within ±0.05),
    so that clutter cannot be told from the task's objects by colour alone; the others any colour."""
    for i, d in enumerate(distractors):
        if i % 2 == 1 and len(lookalike_rgb):
            rgb = np.clip(lookalike_rgb[rng.integers(len(lookalike_rgb))] + rng.uniform(-0.05, 0.05, 3), 0.0, 1.0)
        else:
            rgb = rng.uniform(0.1, 0.95, 3)
        model.geom_rgba[model.body(d.name).geomadr[0], :3] = rgb


def object_colours(model: mujoco.MjModel, body_names: tuple[str, ...]) -> np.ndarray:
    """(k, 3) the distinct RGB colours of the visible geoms of the named bodies and their children."""
    from okami_envs import scene

    geoms = np.isin(model.geom_bodyid, np.concatenate([scene.bodies_of(model, n) for n in body_names]))
    geoms &= model.geom_rgba[:, 3] > 0
    return np.unique(np.round(model.geom_rgba[geoms, :3], 3), axis=0) if geoms.any() else np.zeros((0, 3))


def sample_layout(
    task: Task, distractors: list[Distractor], rng: np.random.Generator, table_z_m: float
) -> list[tuple[str, np.ndarray, float]]:
    """(name, position of the body frame in the world, yaw) for every task object, then every distractor,
    drawn uniformly from their regions by rejection so that no two footprints overlap (``CLEARANCE_M`` apart).
    An object with no room after ``MAX_TRIES`` draws starts a fresh layout (up to ``MAX_LAYOUTS``); a layout
    that needs none draws exactly what it did before restarts existed."""
    items = [(n, r, r.radius_m) for n, r in task.placements().items()] + [
        (d.name, DISTRACTOR_REGION, d.radius_m) for d in distractors
    ]
    stuck = ""
    for _ in range(MAX_LAYOUTS):
        placed: list[tuple[np.ndarray, float]] = []
        out = []
        for name, region, radius in items:
            for _ in range(MAX_TRIES):
                xy, yaw = region.sample(rng)
                if all(np.linalg.norm(xy - p) > radius + r + CLEARANCE_M for p, r in placed):
                    break
            else:
                stuck = name
                break
            placed.append((xy, radius))
            out.append((name, np.array([xy[0], xy[1], table_z_m]), yaw))
        else:
            return out
    raise RuntimeError(
        f"could not place {stuck!r} without overlap in {MAX_LAYOUTS} fresh layouts of {MAX_TRIES} tries an object; "
        "use fewer distractors"
    )


def set_body_pose(
    model: mujoco.MjModel, data: mujoco.MjData, name: str, pos_world_m: np.ndarray, yaw_rad: float
) -> None:
    """Put body ``name`` (a free body, or a fixed body hanging off the world) at ``pos_world_m`` with
    yaw ``yaw_rad``, at rest."""
    body = model.body(name).id
    j = model.body_jntadr[body]
    if j >= 0 and model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
        adr, dof = model.jnt_qposadr[j], model.jnt_dofadr[j]
        data.qpos[adr : adr + 3] = pos_world_m
        data.qpos[adr + 3 : adr + 7] = yaw_quat(yaw_rad)
        data.qvel[dof : dof + 6] = 0.0
    else:
        model.body_pos[body] = pos_world_m
        model.body_quat[body] = yaw_quat(yaw_rad)
