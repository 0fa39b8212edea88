"""Coarser convex hulls for the colliding meshes (the Inspire hands' links), set at load time through
MuJoCo's own ``maxhullvert`` mesh attribute.

MuJoCo collides a mesh geom through the convex hull of its vertices. The Inspire hands' collision meshes
compile to hulls of 700–1200 vertices each, and a hand closed on an object (the salt bottle, a snack bag)
spends most of a step's collision detection on those hulls. A hull of ``max_vertices`` vertices (MuJoCo
keeps the hull points that best span the shape) is a slightly smaller, less rounded finger; no other
geometry, mass or inertia changes (robosuite gives the hands' bodies explicit inertials). MuJoCo picks the
hull's vertices among the mesh's own, so a coarse hull lies inside the shipped one: by up to 2.3 / 3.8 / 6.0 mm
with 256 / 128 / 64 vertices (median link 0.6 / 1.3 / 2.3 mm).
"""

from __future__ import annotations

import mujoco
import numpy as np

MIN_HULL_VERTICES: int = 4
"""The fewest vertices a hull can have (a tetrahedron); MuJoCo refuses ``maxhullvert`` below it."""

COLLISION_HULL_VERTICES: int | None = None
"""The env's default: the hulls as shipped. A 64-vertex hull detects a hand's contacts with the salt bottle in
two thirds of the time, but lies up to 6 mm inside the shipped hull (a median link 2.3 mm). OKAMI succeeded
on 280 dev layouts of 300 with it, and with 256 vertices, against 285 as shipped (``benchmarks/expert_options.py
--option collision_hull_vertices``), so it is an option, not the default."""


def colliding_meshes(spec: mujoco.MjSpec) -> list[mujoco.MjsMesh]:
    """The meshes of ``spec`` that some colliding geom (``contype`` or ``conaffinity`` set) uses."""
    used = {g.meshname for g in spec.geoms if g.type == mujoco.mjtGeom.mjGEOM_MESH and (g.contype or g.conaffinity)}
    return [m for m in spec.meshes if m.name in used]


def check_hull_vertices(value: object, name: str = "collision_hull_vertices") -> None:
    """Raise ``ValueError`` naming ``name`` unless ``value`` is None or an integer ≥ :data:`MIN_HULL_VERTICES`."""
    if value is None:
        return
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < MIN_HULL_VERTICES:
        raise ValueError(f"{name}={value!r} must be None or an integer >= {MIN_HULL_VERTICES}")


def limit_hulls(spec: mujoco.MjSpec, max_vertices: int | None) -> None:
    """Before compile: every colliding mesh's convex hull kept to at most ``max_vertices`` vertices; None
    leaves the meshes as shipped."""
    check_hull_vertices(max_vertices)
    if max_vertices is None:
        return
    for mesh in colliding_meshes(spec):
        mesh.maxhullvert = int(max_vertices)


def hull_vertex_counts(model: mujoco.MjModel) -> dict[str, int]:
    """Vertices of each colliding mesh geom's compiled convex hull, by geom name."""
    out: dict[str, int] = {}
    for g in range(model.ngeom):
        if model.geom_type[g] != mujoco.mjtGeom.mjGEOM_MESH or not (model.geom_contype[g] or model.geom_conaffinity[g]):
            continue
        adr = model.mesh_graphadr[model.geom_dataid[g]]
        if adr >= 0:
            out[mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom{g}"] = int(model.mesh_graph[adr])
    return out
