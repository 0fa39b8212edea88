"""Tests for okami_envs.collision_hulls: colliding meshes' hulls kept to a vertex count, nothing else."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

import okami_envs
from okami_envs.collision_hulls import colliding_meshes, hull_vertex_counts, limit_hulls


def _sphere_spec() -> mujoco.MjSpec:
    """Two geoms on one body over the same kind of 642-vertex sphere mesh: one colliding, one display-only."""
    spec = mujoco.MjSpec()
    body = spec.worldbody.add_body(name="ball")
    for name, contype in (("collide", 1), ("show", 0)):
        mesh = spec.add_mesh(name=f"{name}_mesh")
        mesh.make_sphere(subdivision=3)
        body.add_geom(
            name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=f"{name}_mesh", contype=contype, conaffinity=contype
        )
    return spec


def test_only_the_colliding_meshes_hulls_are_limited() -> None:
    spec = _sphere_spec()
    assert [m.name for m in colliding_meshes(spec)] == ["collide_mesh"]
    shipped = hull_vertex_counts(spec.compile())
    assert shipped["collide"] > 100  # the sphere's own hull: every vertex
    spec = _sphere_spec()
    limit_hulls(spec, 16)
    assert spec.mesh("show_mesh").maxhullvert == -1
    model = spec.compile()
    assert 4 <= hull_vertex_counts(model)["collide"] <= 16
    spec = _sphere_spec()
    limit_hulls(spec, None)
    assert hull_vertex_counts(spec.compile()) == shipped


@pytest.mark.parametrize("bad", [3, 0, -1, 2.5, True, "64"])
def test_a_limit_that_is_not_an_int_of_four_or_more_is_refused(bad) -> None:
    with pytest.raises(ValueError, match="collision_hull_vertices"):
        limit_hulls(_sphere_spec(), bad)


def test_the_env_keeps_the_shipped_hulls_by_default_and_limits_them_when_asked(salt_env) -> None:
    shipped = salt_env.unwrapped.model
    assert salt_env.unwrapped.collision_hull_vertices is None
    assert max(hull_vertex_counts(shipped).values()) > 500  # the Inspire links' hulls as shipped
    env = okami_envs.make_env("salt", obs_type="state", collision_hull_vertices=32)
    try:
        m = env.unwrapped.model
        counts = hull_vertex_counts(m)
        assert counts.keys() == hull_vertex_counts(shipped).keys() and max(counts.values()) <= 32
        np.testing.assert_array_equal(m.body_mass, shipped.body_mass)
        np.testing.assert_array_equal(m.body_inertia, shipped.body_inertia)
        env.reset(seed=3)
        space = env.action_space
        obs, *_ = env.step(np.clip(np.zeros(space.shape, dtype=np.float32), space.low, space.high))
        assert np.all(np.isfinite(obs))
    finally:
        env.close()
    with pytest.raises(ValueError, match="collision_hull_vertices=3"):
        okami_envs.make_env("salt", obs_type="state", collision_hull_vertices=3)
