"""Success checks and metrics, both ways, by setting the sim state directly."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from okami_envs import objects
from okami_envs import robot as gr1
from okami_envs.tasks import bagging as bagging_task
from okami_envs.tasks import drawer as drawer_task
from okami_envs.tasks import laptop as laptop_task
from okami_envs.tasks import salt as salt_task
from okami_envs.tasks import snacks as snacks_task
from okami_envs.tasks import toy as toy_task


def test_drawer_success_both_ways(drawer_env):
    env = drawer_env
    _, info = env.reset(seed=0)
    assert (
        not info["is_success"] and drawer_task.OPEN_RANGE_M[0] <= info["drawer_open_m"] <= drawer_task.OPEN_RANGE_M[1]
    )
    for open_m, ok in ((0.005, True), (0.0095, True), (0.02, False), (0.05, False)):
        env.task.set_drawer_open_m(env.data, open_m)
        mujoco.mj_forward(env.model, env.data)
        info = env._info()
        assert info["is_success"] is ok, open_m
        assert info["okami_drawer_criterion"] is (open_m <= 0.06)
    # success ends the episode
    env.task.set_drawer_open_m(env.data, 0.0)
    _, reward, terminated, _, info = env.step(gr1.READY_ACTION)
    assert terminated and info["is_success"] and reward == 1.0


def test_drawer_interaction_points_follow_the_drawer(drawer_env):
    env = drawer_env
    env.reset(seed=4)
    pts = env.task.interaction_points(env.model, env.data)
    travel = np.linalg.norm(pts["cabinet/push_start"] - pts["cabinet/push_end"])
    assert (
        travel == np.float64(env.task.drawer_open_m(env.data)) or abs(travel - env.task.drawer_open_m(env.data)) < 1e-9
    )


def _put_grains(env, n_in_bowl: int, where: str = "bowl"):
    m, d = env.model, env.data
    bowl = d.xpos[m.body("bowl").id]
    for i, grain in enumerate(env.task._grain_bodies[:n_in_bowl]):
        a = 2 * np.pi * i / max(n_in_bowl, 1)
        offset = (
            [0.03 * np.cos(a), 0.03 * np.sin(a), 0.012]
            if where == "bowl"
            else [0.03 * np.cos(a), 0.03 * np.sin(a), 0.2]
        )
        objects.place_grain(m, d, grain, bowl + offset)
    mujoco.mj_forward(m, d)


def test_salt_success_both_ways(salt_env):
    env = salt_env
    _, info = env.reset(seed=0)
    assert (
        not info["is_success"]
        and info["grains_in_bowl"] == 0
        and env.task.grains_in_bottle(env.data) == salt_task.N_GRAINS
    )
    env.reset(seed=0)
    _put_grains(env, 2)
    info = env._info()
    assert info["grains_in_bowl"] == 2 and not info["is_success"]
    env.reset(seed=0)
    _put_grains(env, 3)
    info = env._info()
    assert info["grains_in_bowl"] == 3 and info["is_success"]
    env.reset(seed=0)
    _put_grains(env, 5, where="above")  # 20 cm above the bowl is not in it
    assert env._info()["grains_in_bowl"] == 0


def test_salt_grains_stay_in_the_upright_bottle(salt_env):
    env = salt_env
    env.reset(seed=2)
    for _ in range(20):
        env.step(gr1.READY_ACTION)
    assert env.task.grains_in_bottle(env.data) == salt_task.N_GRAINS
    assert env._info()["grains_spilled"] == 0


def test_salt_grains_slide_on_each_other_and_the_bottle_and_grip_the_bowl(salt_env):
    """A grain's contacts with another grain or the bottle's inside have one dimension (no friction), and
    those with the bowl three (friction)."""
    env = salt_env
    m, d = env.model, env.data
    env.reset(seed=1)
    grains = {m.body(f"grain{i}").id for i in range(salt_task.N_GRAINS)}
    _put_grains(env, 4)  # four on the bowl's floor, the rest in the bottle, touching each other
    for _ in range(5):
        env.step(gr1.READY_ACTION)
    dims: dict[str, set[int]] = {}
    for c in d.contact[: d.ncon]:
        b1, b2 = (int(m.body_rootid[m.geom_bodyid[g]]) for g in (c.geom1, c.geom2))
        if {b1, b2} & grains:
            other = b2 if b1 in grains else b1
            name = "grain" if other in grains else m.body(other).name
            dims.setdefault(name, set()).add(int(c.dim))
    assert dims == {"grain": {1}, "bottle": {1}, "bowl": {3}}, dims


def test_salt_grains_translate_without_turning(salt_env):
    """Each grain has three slide joints (world x, y, z): placed where it is put, it falls under gravity
    and never turns, whatever it lands on."""
    env = salt_env
    m, d = env.model, env.data
    env.reset(seed=1)
    grains = env.task._grain_bodies
    assert len(grains) == salt_task.N_GRAINS
    for b in grains:
        j = range(m.body_jntadr[b], m.body_jntadr[b] + m.body_jntnum[b])
        assert [int(m.jnt_type[k]) for k in j] == [int(mujoco.mjtJoint.mjJNT_SLIDE)] * 3
        assert np.allclose([m.jnt_axis[k] for k in j], np.eye(3))
    bowl = d.xpos[m.body("bowl").id].copy()
    g = int(grains[0])
    objects.place_grain(m, d, g, bowl + [0.02, 0.0, 0.08])
    mujoco.mj_forward(m, d)
    assert np.allclose(d.xpos[g], bowl + [0.02, 0.0, 0.08])
    for _ in range(10):
        env.step(gr1.READY_ACTION)
    assert d.xpos[g][2] < bowl[2] + 0.06  # it fell
    assert np.allclose(d.xquat[g], [1, 0, 0, 0])
    assert env.task.grains_in_bowl(d) == 1


def test_okami_pour_criterion(salt_env):
    env = salt_env
    m, d = env.model, env.data
    env.reset(seed=0)
    assert not env._info()["okami_pour_criterion"]
    adr = m.jnt_qposadr[m.body_jntadr[m.body("bottle").id]]
    bowl = d.xpos[m.body("bowl").id].copy()
    h = env.task.params.bottle.height_m
    # bottle upside down with its lid 3 cm from the bowl centre in xy
    d.qpos[adr : adr + 3] = bowl + np.array([0.03, 0.0, 0.1 + h])
    d.qpos[adr + 3 : adr + 7] = [0.0, 1.0, 0.0, 0.0]
    mujoco.mj_forward(m, d)
    assert env._info()["okami_pour_criterion"]
    d.qpos[adr : adr + 3] = bowl + np.array([0.09, 0.0, 0.1 + h])  # 9 cm away: fails
    mujoco.mj_forward(m, d)
    assert not env._info()["okami_pour_criterion"]


def test_laptop_success_both_ways(laptop_env):
    env = laptop_env
    _, info = env.reset(seed=0)
    lo, hi = laptop_task.OPEN_RANGE_DEG
    assert not info["is_success"] and lo <= info["lid_angle_deg"] <= hi
    for deg, ok in ((0.0, True), (4.9, True), (5.2, False), (30.0, False), (100.0, False)):
        env.task.set_lid_angle_rad(env.data, np.deg2rad(deg))
        mujoco.mj_forward(env.model, env.data)
        info = env._info()
        assert info["is_success"] is ok and info["lid_angle_deg"] == pytest.approx(deg), deg
    env.task.set_lid_angle_rad(env.data, 0.0)  # success ends the episode
    _, reward, terminated, _, info = env.step(gr1.READY_ACTION)
    assert terminated and info["is_success"] and reward == 1.0


@pytest.mark.parametrize(("deg", "stays"), [(112.0, True), (95.0, True), (60.0, True), (15.0, False)])
def test_laptop_hinge_friction_holds_the_lid_open_above_about_25_degrees(laptop_env, deg, stays):
    """Friction holds the lid wherever it is left down to ≈ 25°, where gravity's torque on the lid
    overcomes it (a lid let go of near closed falls shut)."""
    env = laptop_env
    env.reset(seed=1)
    env.task.set_lid_angle_rad(env.data, np.deg2rad(deg))
    mujoco.mj_forward(env.model, env.data)
    for _ in range(30):
        env.step(gr1.READY_ACTION)
    after = np.rad2deg(env.task.lid_angle_rad(env.data))
    assert bool(abs(after - deg) < 1.0) is stays, after


def test_laptop_hook_point_swings_with_the_lid(laptop_env):
    env = laptop_env
    env.reset(seed=2)
    pts = env.task.interaction_points(env.model, env.data)
    centre, axis = env.task.hinge(env.data)
    r_open, r_closed = (np.linalg.norm(np.cross(pts[k] - centre, axis)) for k in ("laptop/hook", "laptop/hook_closed"))
    assert r_open == pytest.approx(r_closed, abs=1e-9), "both on one circle about the hinge"
    front = env.data.xmat[env.model.body("laptop").id].reshape(3, 3)[:, 0]
    assert (pts["laptop/hook_closed"] - centre) @ front > env.task.params.size.depth_m - 0.03, "near the front edge"
    assert pts["laptop/hook"][2] > pts["laptop/hook_closed"][2] + 0.12


def _put(env, name, on, offset_m, yaw_rad=0.3, settle=25):
    """Put object ``name`` at ``offset_m`` from object ``on``'s origin (world axes) and let it settle."""
    from okami_envs import layout

    layout.set_body_pose(env.model, env.data, name, env.object_pose(on)[:3, 3] + offset_m, yaw_rad)
    mujoco.mj_forward(env.model, env.data)
    for _ in range(settle):
        env.step(gr1.READY_ACTION)
    return env._info()


def _put_toy(env, offset_m, yaw_rad=0.3, settle=25):
    """Put the toy at ``offset_m`` from the basket's origin (world axes) and let it settle."""
    return _put(env, "toy", "basket", offset_m, yaw_rad, settle)


def test_toy_success_both_ways(toy_env):
    env = toy_env
    _, info = env.reset(seed=0)
    assert not info["is_success"] and info["toy_in_basket_share"] == 0.0 and info["toy_height_m"] < 0.005
    info = _put_toy(env, np.array([0.0, 0.0, 0.02]))  # dropped in the middle: rests on the floor, inside
    assert info["is_success"] and info["toy_in_basket_share"] > 0.95
    env.reset(seed=0)
    b = env.task.params.basket
    info = _put_toy(env, np.array([0.0, 0.0, b.height_m + 0.02]), settle=0)  # hanging just above the rim: out
    assert not info["is_success"] and info["toy_in_basket_share"] == 0.0
    env.reset(seed=0)
    info = _put_toy(env, np.array([0.0, b.width_m / 2 + 0.08, 0.0]))  # on the table beside it
    assert not info["is_success"] and info["toy_in_basket_share"] == 0.0


def test_toy_sample_points_fill_the_toy_and_only_the_toy(toy_env):
    """The scored points lie inside the toy's geoms, spread over its whole length (nose to tail), none
    outside its bounding box."""
    env = toy_env
    env.reset(seed=3)
    pts = env.task.toy_points(env.data)
    assert pts.shape == (toy_task.N_SAMPLE_POINTS, 3)
    R = env.object_pose("toy")[:3, :3]
    local = (pts - env.object_pose("toy")[:3, 3]) @ R
    length = env.task.params.toy.length_m
    assert local[:, 0].min() < -0.3 * length and local[:, 0].max() > 0.5 * length  # tail to snout
    assert local[:, 2].min() >= -0.002 and local[:, 2].max() < 0.55 * length
    assert np.abs(local[:, 1]).max() < 0.25 * length


def _put_snacks(env, offset_m, yaw_rad=0.4, settle=25):
    """Put the bag at ``offset_m`` from the plate's origin (world axes) and let it settle."""
    return _put(env, "snacks", "plate", offset_m, yaw_rad, settle)


def test_snacks_success_both_ways(snacks_env):
    env = snacks_env
    _, info = env.reset(seed=0)
    assert not info["is_success"] and info["snacks_on_plate_share"] == 0.0 and abs(info["snacks_height_m"]) < 0.003
    pl = env.task.params.plate
    info = _put_snacks(env, np.array([0.02, -0.01, pl.height_m + 0.01]))  # laid on the plate, a little off centre
    assert info["is_success"] and info["snacks_on_plate_share"] > 0.95 and info["snacks_resting_on_plate"]
    assert info["snacks_height_m"] == pytest.approx(pl.height_m, abs=0.004)
    env.reset(seed=0)
    info = _put_snacks(env, np.array([0.0, 0.0, pl.height_m + 0.03]), settle=0)  # hanging above it: not resting
    assert not info["is_success"] and info["snacks_on_plate_share"] > 0.95 and not info["snacks_resting_on_plate"]
    env.reset(seed=0)
    half = pl.radius_m + env.task.params.bag.pillow_half_length_m  # the bag's far end just past the plate's edge
    info = _put_snacks(env, np.array([0.0, half, 0.0]), yaw_rad=np.pi / 2)  # on the table beside the plate
    assert not info["is_success"] and info["snacks_on_plate_share"] < 0.05


def test_snacks_footprint_fills_the_outline_evenly():
    size = objects.SnackBagSize()
    pts = objects.snack_bag_footprint(size, snacks_task.N_FOOTPRINT_POINTS)
    a, b = size.pillow_half_length_m, size.width_m / 2
    inside = (pts[:, 0] / a) ** 2 + (pts[:, 1] / b) ** 2
    assert pts.shape == (snacks_task.N_FOOTPRINT_POINTS, 3) and inside.max() < 1.0
    assert np.mean(pts[:, 0] > 0) == pytest.approx(0.5, abs=0.05), "front half as full as the back half"
    assert np.mean(inside < 0.5) == pytest.approx(0.5, abs=0.05), "even over the area, not bunched at the middle"
    np.testing.assert_allclose(pts[:, 2], size.thickness_m / 2)


def test_bagging_success_both_ways(bagging_env):
    env = bagging_env
    _, info = env.reset(seed=0)
    assert not info["is_success"] and info["chips_in_bag_share"] == 0.0 and abs(info["flap_angle_deg"]) < 1.0
    info = _put(env, "chips", "bag", np.array([0.0, 0.0, 0.02]))  # dropped in: lies on the bag's floor, inside
    assert info["is_success"] and info["chips_in_bag_share"] > 0.95 and not info["chips_held"]
    env.reset(seed=0)
    b = env.task.params.bag
    info = _put(env, "chips", "bag", np.array([0.0, 0.0, b.height_m + 0.03]), settle=0)  # above the mouth: out
    assert not info["is_success"] and info["chips_in_bag_share"] == 0.0
    env.reset(seed=0)
    info = _put(env, "chips", "bag", np.array([0.0, -(b.width_m / 2 + 0.09), 0.0]))  # on the table beside it
    assert not info["is_success"] and info["chips_in_bag_share"] == 0.0


def _set_flap(env, deg):
    env.data.qpos[env.model.jnt_qposadr[env.model.joint("bag_flap_hinge").id]] = np.deg2rad(deg)
    mujoco.mj_forward(env.model, env.data)


def test_bagging_flap_falls_shut_when_let_go(bagging_env):
    """The flap is sprung: let go of anywhere it closes the mouth again (a bag a hand must hold open). (Layout
    2: the bag stands clear of the hand resting at the ready pose, which the flap swings into on some.)"""
    env = bagging_env
    for deg in (30.0, 80.0):
        env.reset(seed=2)
        _set_flap(env, deg)
        for _ in range(30):
            env.step(gr1.READY_ACTION)
        assert env.task.flap_angle_rad(env.data) < np.deg2rad(3.0), deg


def test_bagging_handle_point_follows_the_flap(bagging_env):
    """``handle_point(θ)`` is the bar's centre with the handle upright on its pivot, the pivot on its circle
    about the flap's hinge; at the flap's own angle the modelled bar is where the sim's is."""
    env = bagging_env
    env.reset(seed=2)
    d = env.data
    centre, axis = env.task.hinge(d)
    h = env.task.params.bag.handle_height_m
    np.testing.assert_allclose(env.task.handle_point(d, 0.0), env.task.handle_point(d), atol=2e-3)
    pivots = [env.task.handle_point(d, np.deg2rad(deg)) - [0.0, 0.0, h] for deg in (0.0, 40.0, 80.0)]
    radii = [np.linalg.norm(np.cross(p - centre, axis)) for p in pivots]
    np.testing.assert_allclose(radii, radii[0], atol=1e-9)
    assert pivots[2][2] > pivots[1][2] > pivots[0][2] + 0.05, "opening lifts it"
    _set_flap(env, 50.0)
    env.data.qpos[env.model.jnt_qposadr[env.model.joint("bag_handle_hinge").id]] = -np.deg2rad(50.0)  # upright
    mujoco.mj_forward(env.model, env.data)
    np.testing.assert_allclose(env.task.handle_point(d, np.deg2rad(50.0)), env.task.handle_point(d), atol=1e-6)


def test_bagging_drop_point_is_over_the_free_part_of_the_mouth(bagging_env):
    env = bagging_env
    for seed in range(5):
        env.reset(seed=seed)
        pts = env.task.interaction_points(env.model, env.data)
        b = env.task.params.bag
        T = env.object_pose("bag")
        local = T[:3, :3].T @ (pts["bag/drop"] - T[:3, 3])
        flap_edge = -b.depth_m / 2 + b.depth_m * np.cos(np.deg2rad(bagging_task.DROP_CLEAR_OF_DEG))
        assert flap_edge < local[0] < b.depth_m / 2 - b.wall_m and abs(local[1]) < b.width_m / 2 - b.wall_m
        assert local[2] > b.height_m, "above the rim"
        sides = env.task.interaction_sides(pts)
        assert sides["bag/handle"] != sides["chips/grasp"] == sides["bag/drop"]
