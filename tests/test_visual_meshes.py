"""Lighter display meshes: which meshes are touched, how close the simplified surface stays, the
on-disk cache, and that physics is unchanged while the camera still sees the robot where it is."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import open3d as o3d
import pytest

import okami_envs
from okami_envs import visual_meshes
from okami_envs.env import ROBOT_ID


def _sphere_stl(path: Path, radius_m: float = 0.05, resolution: int = 60) -> Path:
    mesh = o3d.geometry.TriangleMesh.create_sphere(radius=radius_m, resolution=resolution)
    mesh.compute_triangle_normals()
    o3d.io.write_triangle_mesh(str(path), mesh)
    return path


def _spec_with(display_file: Path, shared_file: Path) -> mujoco.MjSpec:
    """A body with a display-only mesh geom and a second mesh drawn by one geom and collided by another."""
    spec = mujoco.MjSpec()
    spec.compiler.inertiagrouprange = [0, 0]  # as robosuite's models: inertia from the collision geoms
    spec.add_mesh(name="display", file=str(display_file))
    spec.add_mesh(name="shared", file=str(shared_file))
    body = spec.worldbody.add_body(name="b", pos=[0, 0, 1])
    body.add_freejoint()
    body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="display", contype=0, conaffinity=0, group=1)
    body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="shared", contype=0, conaffinity=0, group=1)
    body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="shared", group=0)
    return spec


def test_display_only_meshes_leave_out_a_mesh_any_colliding_geom_uses(tmp_path):
    spec = _spec_with(_sphere_stl(tmp_path / "a.stl"), _sphere_stl(tmp_path / "b.stl"))
    assert [m.name for m in visual_meshes.display_only_meshes(spec)] == ["display"]


def test_a_display_geom_that_bears_inertia_keeps_its_mesh(tmp_path):
    spec = _spec_with(_sphere_stl(tmp_path / "a.stl"), _sphere_stl(tmp_path / "b.stl"))
    spec.compiler.inertiagrouprange = [0, 5]  # MuJoCo's default: every geom's mass counts
    assert visual_meshes.display_only_meshes(spec) == []


def test_simplify_keeps_a_tenth_of_the_triangles_within_a_millimetre_of_the_surface():
    sphere = o3d.geometry.TriangleMesh.create_sphere(radius=0.05, resolution=80)
    v, f = np.asarray(sphere.vertices), np.asarray(sphere.triangles)
    v2, f2 = visual_meshes.simplify(v, f, keep_fraction=0.1)
    assert 0.05 * len(f) <= len(f2) <= 0.12 * len(f)
    assert np.abs(np.linalg.norm(v2, axis=1) - 0.05).max() < 1e-3
    with pytest.raises(ValueError, match="keep_fraction"):
        visual_meshes.simplify(v, f, keep_fraction=0.0)


def test_lighten_simplifies_display_meshes_only_and_caches_them_per_file_content(tmp_path, monkeypatch):
    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path / "cache"))
    display, shared = _sphere_stl(tmp_path / "a.stl"), _sphere_stl(tmp_path / "b.stl")
    full = _spec_with(display, shared).compile()
    spec = _spec_with(display, shared)
    visual_meshes.lighten(spec)
    light = spec.compile()
    assert light.mesh_facenum[0] <= 0.12 * full.mesh_facenum[0]  # the display-only mesh
    assert light.mesh_facenum[1] == full.mesh_facenum[1]  # collided with: untouched
    np.testing.assert_array_equal(light.body_inertia, full.body_inertia)
    assert len(list((tmp_path / "cache" / "meshes").glob("a_*.npz"))) == 1

    def refuse(*args, **kwargs):
        raise AssertionError("simplified again instead of read from the cache")

    monkeypatch.setattr(visual_meshes, "simplify", refuse)
    again = _spec_with(display, shared)
    visual_meshes.lighten(again)
    assert again.compile().mesh_facenum[0] == light.mesh_facenum[0]
    _sphere_stl(display, resolution=40)  # new content: a new cache entry
    with pytest.raises(AssertionError, match="simplified again"):
        visual_meshes.lighten(_spec_with(display, shared))


def test_light_meshes_step_the_same_physics_and_draw_the_robot_where_full_meshes_do(load_benchmark):
    run = load_benchmark("light_meshes").run  # 30 steps of swinging arms on drawer layout 3
    (q_full, obs_full, faces_full), (q_light, obs_light, faces_light) = (
        run("drawer", "full", 3),
        run("drawer", "light", 3),
    )
    np.testing.assert_array_equal(q_light, q_full)
    assert faces_light < 0.15 * faces_full
    a, b = obs_full["segmentation"]["robotview"] == ROBOT_ID, obs_light["segmentation"]["robotview"] == ROBOT_ID
    assert a.sum() > 2000  # the arms and hands are in view
    assert (a & b).sum() / (a | b).sum() > 0.95


def test_an_unknown_visual_meshes_mode_is_refused_naming_the_valid_ones():
    with pytest.raises(ValueError, match=r"visual_meshes 'coarse' not in \['light', 'full'\]"):
        okami_envs.make_env("drawer", obs_type="state", visual_meshes="coarse")
