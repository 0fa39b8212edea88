"""okami_envs.objects: the open box's inner volume, a grain's placement and what the salt bottle's parts touch."""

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


def test_a_bottles_shell_meets_hand_and_table_and_its_inside_meets_grains_and_table_never_the_hand():
    """A salt bottle pressed 0.5 mm into a table, a grain on its bottom and a robot box (a stand-in for a
    finger) pressed 0.5 mm into its side, where the tube's boxes are flush with the shell: the finger meets
    the shell alone; the grain meets the inner parts, never the shell or the finger; the table meets the
    shell and, flush with it, the bottom disc (``objects.py``'s collision-bit comment)."""
    spec = mujoco.MjSpec()
    spec.worldbody.add_geom(name="table", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.3, 0.3, 0.02], pos=[0, 0, -0.02])
    size = objects.BottleSize()
    bottle = objects.add_salt_bottle(spec, "bottle", size, (1, 1, 1, 1), (0, 0, 0, 1))
    bottle.pos = [0, 0, -0.0005]
    finger = spec.worldbody.add_body(name="finger", pos=[size.radius_m + 0.005 - 0.0005, 0, 0.06])
    finger.add_geom(name="finger", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.005, 0.005, 0.005])
    objects.add_grains(spec, "grain", 1, (1, 1, 1, 1))
    model = spec.compile()
    data = mujoco.MjData(model)
    objects.catch_grains(model, np.array([model.body("finger").id]))
    z_m = size.wall_m - 0.0005 + objects.GRAIN_RADIUS_M - 1e-4  # 0.1 mm into the bottom disc
    objects.place_grain(model, data, model.body("grain0").id, np.array([0.0, 0.0, z_m]))
    mujoco.mj_forward(model, data)
    pairs = {frozenset((model.geom(c.geom1).name, model.geom(c.geom2).name)) for c in data.contact[: data.ncon]}

    def met_by(geom: str) -> set[str]:
        return {n for p in pairs if geom in p for n in p - {geom}}

    assert met_by("finger") == {"bottle_shell"}
    assert met_by("grain0_geom") == {"bottle_bottom"}
    assert met_by("table") == {"bottle_shell", "bottle_bottom"}
