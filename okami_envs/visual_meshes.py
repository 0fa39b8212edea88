"""Lighter visual meshes for the offscreen cameras: the GR1's and Inspire hands' display-only meshes
(622k triangles, 90% of what a head-camera frame draws) simplified at load time by quadric edge
collapse (``fast_simplification``), with the results cached on disk.

Only meshes that no colliding or inertia-bearing geom uses are touched (robosuite computes the
robot's inertia from its collision geoms, group 0), so physics is unchanged: the same model steps to
the same state. What changes is what cameras draw: surfaces move by a few millimetres (see
:func:`simplify`), about a pixel of the 224² head camera at the hands.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

import mujoco
import numpy as np

from okami_envs.cache import cache_root

VISUAL_MESHES: tuple[str, ...] = ("light", "full")
"""``light``: simplified display meshes (the default); ``full``: the robot's meshes as shipped."""

KEEP_FRACTION: float = 0.1
"""Fraction of each display mesh's triangles kept in ``light`` mode."""

MIN_TRIANGLES: int = 200
"""Meshes with at most this many triangles are left as they are (a simplified one would gain nothing)."""


def cache_dir() -> Path:
    """``meshes/`` under :func:`okami_envs.cache.cache_root`."""
    return cache_root() / "meshes"


def display_only_meshes(spec: mujoco.MjSpec) -> list[mujoco.MjsMesh]:
    """The file-backed meshes of ``spec`` used only by geoms that neither collide nor count towards
    their body's inertia (their group lies outside ``spec.compiler.inertiagrouprange``; robosuite sets
    it to group 0, its collision geoms)."""
    lo, hi = spec.compiler.inertiagrouprange
    used_by_physics: set[str] = set()
    display: set[str] = set()
    for geom in spec.geoms:
        if geom.type != mujoco.mjtGeom.mjGEOM_MESH:
            continue
        if geom.contype or geom.conaffinity or lo <= geom.group <= hi:
            used_by_physics.add(geom.meshname)
        else:
            display.add(geom.meshname)
    return [m for m in spec.meshes if m.file and m.name in display - used_by_physics]


def simplify(vertices_m: np.ndarray, faces: np.ndarray, keep_fraction: float) -> tuple[np.ndarray, np.ndarray]:
    """Quadric-error simplification of one triangle mesh to about ``keep_fraction`` of its triangles.

    Args:
        vertices_m: (V, 3) vertex positions (metres, mesh frame), shared between faces.
        faces: (F, 3) vertex indices.
        keep_fraction: in (0, 1].

    Returns:
        (V', 3) float32 vertices and (F', 3) int32 faces.
    """
    import fast_simplification

    if not 0.0 < keep_fraction <= 1.0:
        raise ValueError(f"keep_fraction must be in (0, 1], got {keep_fraction}")
    if keep_fraction == 1.0 or len(faces) <= MIN_TRIANGLES:
        return vertices_m.astype(np.float32), faces.astype(np.int32)
    v, f = fast_simplification.simplify(
        vertices_m.astype(np.float32), faces.astype(np.int32), target_reduction=1.0 - keep_fraction
    )
    return np.asarray(v, dtype=np.float32), np.asarray(f, dtype=np.int32)


def _welded(path: str) -> tuple[np.ndarray, np.ndarray]:
    """An STL/OBJ file's triangles with coincident vertices merged (STL stores three per face)."""
    import open3d as o3d

    mesh = o3d.io.read_triangle_mesh(path)
    if len(mesh.triangles) == 0:
        raise ValueError(f"{path}: no triangles read")
    mesh.remove_duplicated_vertices()
    return np.asarray(mesh.vertices), np.asarray(mesh.triangles)


def _cached_simplified(path: str, keep_fraction: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`simplify` of the mesh file at ``path``, computed once per file content and fraction."""
    import fast_simplification

    digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()[:20]
    version = getattr(fast_simplification, "__version__", "0")
    out = cache_dir() / f"{Path(path).stem}_{digest}_k{keep_fraction:g}m{MIN_TRIANGLES}_fs{version}.npz"
    if out.exists():
        with np.load(out) as z:
            return z["vertices"], z["faces"]
    v, f = simplify(*_welded(path), keep_fraction)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=out.parent, suffix=".npz")  # atomic: parallel workers may race
    with os.fdopen(fd, "wb") as fh:
        np.savez(fh, vertices=v, faces=f)
    os.replace(tmp, out)
    return v, f


def lighten(spec: mujoco.MjSpec, keep_fraction: float = KEEP_FRACTION) -> None:
    """Replace every display-only mesh of ``spec`` (before compile) by its simplified copy."""
    if keep_fraction == 1.0:
        return
    for mesh in display_only_meshes(spec):
        v, f = _cached_simplified(mesh.file, keep_fraction)
        mesh.file = ""
        mesh.uservert = v.ravel().tolist()
        mesh.userface = f.ravel().tolist()
