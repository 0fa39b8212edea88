"""Layout sampling: where every object goes at reset. Shared by the robot envs and the human-demo scenes,
so that a seed means the same layout in both."""

from __future__ import annotations

import mujoco
import numpy as np

from okami_envs.tasks.base import Placement, Task, yaw_quat

DISTRACTOR_REGION = Placement(x_range_m=(-0.36, 0.08), y_range_m=(-0.4, 0.4), yaw_range_rad=(-np.pi, np.pi), radius_m=0.0)
CLEARANCE_M: float = 0.01
MAX_TRIES: int = 500


def sample_layout(task: Task, distractors: list[dict], rng: np.random.Generator, table_z_m: float) -> list[tuple[str, np.ndarray, float]]:
    """(name, position of the body frame in the world, yaw) for every task object, then every distractor
    (``{"name", "radius_m"}``), drawn uniformly from their regions by rejection so that no two
    footprints overlap (``CLEARANCE_M`` apart)."""
    placed: list[tuple[np.ndarray, float]] = []
    out = []
    items = [(n, r, r.radius_m) for n, r in task.placements().items()] + [(d["name"], DISTRACTOR_REGION, d["radius_m"]) for d in distractors]
    for name, region, radius in items:
        for _ in range(MAX_TRIES):
            xy, yaw = region.sample(rng)
            if all(np.linalg.norm(xy - p) > radius + r + CLEARANCE_M for p, r in placed):
                break
        else:
            raise RuntimeError(f"could not place {name!r} without overlap after {MAX_TRIES} tries; use fewer distractors")
        placed.append((xy, radius))
        out.append((name, np.array([xy[0], xy[1], table_z_m]), yaw))
    return out


def set_body_pose(model: mujoco.MjModel, data: mujoco.MjData, name: str, pos_world_m: np.ndarray, yaw_rad: float) -> None:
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
