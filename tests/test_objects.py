"""okami_envs.objects: the open box's inner volume and a grain's placement."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from okami_envs import objects
from okami_envs.geometry import yaw_quat


def test_inside_open_box_is_within_the_walls_above_the_floor_below_the_rim():
    """A box 0.2 deep (x), 0.3 wide (y), 0.1 high with 1 cm walls, its floor centre at (1, 2, 0.5) and
    turned 90° about z: its local x runs along world y."""
    R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    pos = np.array([1.0, 2.0, 0.5])
    local = np.array(
        [
            [0.0, 0.0, 0.05],  # the middle: in
            [0.085, 0.135, 0.09],  # near a corner, below the rim: in
            [0.095, 0.0, 0.05],  # in the front wall (inner face at 0.09): out
            [0.0, 0.145, 0.05],  # in a side wall (inner face at 0.14): out
            [0.0, 0.0, 0.003],  # in the floor, under its 5 mm of slack: out
            [0.0, 0.0, 0.11],  # above the rim: out
        ]
    )
    world = local @ R.T + pos
    inside = objects.inside_open_box(world, pos, R, 0.2, 0.3, 0.1, 0.01)
    assert inside.tolist() == [True, True, False, False, False, False]
    # the same points taken as if the box were not turned: the corner point falls outside
    assert not objects.inside_open_box(world, pos, np.eye(3), 0.2, 0.3, 0.1, 0.01)[1]


def test_place_grain_refuses_a_body_that_is_not_a_grain():
    spec = mujoco.MjSpec()
    box = spec.worldbody.add_body(name="box", pos=[0, 0, 0.1], quat=yaw_quat(0.0))
    box.add_freejoint()
    box.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.01, 0.01, 0.01])
    model = spec.compile()
    data = mujoco.MjData(model)
    with pytest.raises(ValueError, match=r"'box' is not a grain of add_grains: it has 1 joint\(s\)"):
        objects.place_grain(model, data, model.body("box").id, np.zeros(3))
