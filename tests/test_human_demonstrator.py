"""The synthetic demonstrator: demos succeed, the person is visible throughout, objects move only when
touched, the file round-trips with its ground truth."""

from __future__ import annotations

import numpy as np
import pytest

from okami_envs.human import read_demo, read_ground_truth, write_demo
from okami_envs.human.demo_scene import PERSON_ID
from okami_envs.human.demonstrator import PRESETS


def _record(performed, task: str, preset: int, seed: int):
    r = performed(task, preset, seed)
    return r.scene, r.script, r.demo, r.ground_truth


def _check_drawer_demo(scene, script, demo, gt, tmp_path=None):
    assert scene.task.success(scene.model, scene.data), (
        f"drawer still open {scene.task.drawer_open_m(scene.data):.3f} m"
    )
    person = (demo.instance_ids == PERSON_ID).reshape(demo.n_frames, -1).sum(axis=1)
    assert person.min() > 1000, "the person must be visible in every frame"
    steps = gt["steps"]
    assert [s["segment"] for s in steps] == ["reach", "manipulation", "release"]
    assert all(s["target"] == "cabinet" for s in steps)
    assert steps[0]["start_frame"] > 0 and steps[-1]["end_frame"] < demo.n_frames - 1
    assert all(a["end_frame"] + 1 == b["start_frame"] for a, b in zip(steps, steps[1:], strict=False))
    # the wrist really follows the script: at each step's end it is at that subgoal's target
    side = script[0].side
    wrist = demo.joint(f"{side}_wrist")[:, :3, 3]
    for g, s in zip(script, steps, strict=True):
        np.testing.assert_allclose(wrist[s["end_frame"]], g.wrist_pos_m, atol=2e-3)
    # the drawer moves only while the hand pushes it: not during reach or release, not after
    drawer = gt["traj_cabinet_drawer"]
    push = steps[1]
    still = lambda a, b: np.abs(drawer[a:b] - drawer[a]).max()  # noqa: E731
    assert still(0, push["start_frame"]) < 1e-4
    assert still(steps[2]["start_frame"], demo.n_frames) < 0.008  # only the settle off its end stop
    assert np.linalg.norm(drawer[push["end_frame"]] - drawer[push["start_frame"]]) > 0.09
    _person_in_frame_throughout(demo)


def test_drawer_demo_preset_1_succeeds_and_round_trips(tmp_path, performed):
    scene, script, demo, gt = _record(performed, "drawer", 1, seed=0)
    _check_drawer_demo(scene, script, demo, gt)
    assert demo.rgb.shape[1:] == (240, 320, 3) and demo.fps == 30
    path = write_demo(tmp_path / "drawer.hdf5", demo, ground_truth=gt)
    back = read_demo(path)
    assert back.n_frames == demo.n_frames and back.meta["demonstrator"].startswith("1:")
    assert read_ground_truth(path)["steps"] == gt["steps"]


@pytest.mark.slow
@pytest.mark.parametrize("preset, seed", [(2, 3), (3, 4), (1, 11), (2, 12), (3, 13)])
def test_drawer_demo_other_presets_and_layouts(performed, preset, seed):
    _check_drawer_demo(*_record(performed, "drawer", preset, seed))


def test_preset_2_is_about_40_percent_faster():
    assert PRESETS[2].speed == pytest.approx(1.4 * PRESETS[1].speed)
    heights = [PRESETS[k].shape.height_m for k in (1, 2, 3)]
    assert min(heights) >= 1.5 and max(heights) <= 1.95 and len(set(heights)) == 3


def _person_in_frame_throughout(demo):
    """Head, wrists and ankles project inside the image in every frame."""
    from okami_envs.camera import CameraParams
    from okami_envs.human import skeleton

    cam = CameraParams(
        "demo", demo.rgb.shape[2], demo.rgb.shape[1], demo.fx, demo.fy, demo.cx, demo.cy, demo.T_world_camera
    )
    idx = [skeleton.SMPLH_JOINTS.index(j) for j in ("head", "left_wrist", "right_wrist", "left_ankle", "right_ankle")]
    uv = cam.project(demo.joints_T_world[:, idx, :3, 3].reshape(-1, 3))
    assert np.all((uv >= 0) & (uv < [cam.width, cam.height])), uv.min(axis=0)


def _check_salt_demo(scene, script, demo, gt):
    from okami_envs.tasks.salt import MIN_GRAINS_IN_BOWL

    m = scene.task.metrics(scene.model, scene.data)
    assert m["grains_in_bowl"] >= MIN_GRAINS_IN_BOWL and scene.task.success(scene.model, scene.data), m
    steps = gt["steps"]
    assert [s["segment"] for s in steps][0] == "reach" and steps[-1]["segment"] == "release"
    pour = [s for s in steps if s["kind"] == "tilt"][0]
    assert (pour["target"], pour["reference"]) == ("bottle", "bowl")
    # the bottle stands still until the grasp has closed, the bowl never moves, the bottle is put back
    bottle, bowl = gt["traj_bottle"], gt["traj_bowl"]
    grasp_end = [s for s in steps if s["kind"] == "grasp"][0]["end_frame"]
    assert np.abs(bottle[: grasp_end + 1] - bottle[0]).max() < 5e-3  # the closing palm may nudge it a few mm
    assert np.abs(bottle).max() > 0 and np.ptp(bottle[:, 2]) > 0.1  # it was lifted
    assert np.abs(bowl - bowl[0]).max() < 0.01  # never knocked; landing grains nudge it by a few mm
    assert np.linalg.norm(bottle[-1] - bottle[0]) < 0.01
    _person_in_frame_throughout(demo)


def test_salt_demo_preset_1_pours_salt_into_the_bowl(performed):
    _check_salt_demo(*_record(performed, "salt", 1, seed=0))


@pytest.mark.slow
@pytest.mark.parametrize("preset, seed", [(2, 4), (3, 4), (1, 21)])
def test_salt_demo_other_presets_and_layouts(performed, preset, seed):
    _check_salt_demo(*_record(performed, "salt", preset, seed))


def _check_laptop_demo(scene, script, demo, gt):
    assert scene.task.success(scene.model, scene.data), (
        f"lid still {np.rad2deg(scene.task.lid_angle_rad(scene.data)):.0f}°"
    )
    steps = gt["steps"]
    assert [s["segment"] for s in steps] == ["reach", "reach", "reach", "manipulation", "release"]
    assert all(s["target"] == "laptop" for s in steps)
    side = script[0].side
    wrist = demo.joint(f"{side}_wrist")[:, :3, 3]
    for g, s in zip(script, steps, strict=True):
        np.testing.assert_allclose(wrist[s["end_frame"]], g.wrist_pos_m, atol=2e-3)
    # the swing follows the hinge: the hooked fingers stay (within 1.5 cm) on a circle about its axis
    push, g = steps[3], script[3]
    assert g.arc_point_in_hand_m is not None and np.allclose(g.R_world_hand, script[2].R_world_hand)
    centre, axis = scene.task.hinge(scene.data)
    rel = wrist[push["start_frame"] : push["end_frame"] + 1] + g.R_world_hand @ g.arc_point_in_hand_m - centre
    radius = np.linalg.norm(rel - (rel @ axis)[:, None] * axis, axis=1)
    assert np.ptp(radius) < 0.03 and np.linalg.norm(wrist[push["end_frame"]] - wrist[push["start_frame"]]) > 0.15
    _person_in_frame_throughout(demo)


def test_laptop_demo_hooks_the_lid_and_swings_it_shut(performed):
    _check_laptop_demo(*_record(performed, "laptop", 1, seed=0))


@pytest.mark.slow
@pytest.mark.parametrize("preset, seed", [(2, 0), (3, 0), (1, 1), (3, 3)])  # (2, 1) fails: see the README
def test_laptop_demo_other_presets_and_layouts(performed, preset, seed):
    _check_laptop_demo(*_record(performed, "laptop", preset, seed))


def _check_pick_and_put_demo(scene, script, demo, gt, obj: str, onto: str, rise_m: float, state: str):
    """A one-hand pick-and-put demo (toy into basket, snacks onto plate) that succeeded: three reach
    subgoals, two carrying ``obj`` onto ``onto``, one release; the wrist where each subgoal put it; ``obj``
    still (within 1 cm: the palm nudges it) until the hand closes on it, then lifted more than ``rise_m``;
    ``onto`` still."""
    assert scene.task.success(scene.model, scene.data), state
    steps = gt["steps"]
    assert [s["segment"] for s in steps] == ["reach", "reach", "reach", "manipulation", "manipulation", "release"]
    assert all(s["target"] == obj for s in steps) and [s["reference"] for s in steps[3:5]] == [onto] * 2
    side = script[0].side
    wrist = demo.joint(f"{side}_wrist")[:, :3, 3]
    for g, s in zip(script, steps, strict=True):
        np.testing.assert_allclose(wrist[s["end_frame"]], g.wrist_pos_m, atol=2e-3)
    moved, support = gt[f"traj_{obj}"], gt[f"traj_{onto}"]
    grasped = steps[2]["end_frame"]
    assert np.abs(moved[:grasped] - moved[0]).max() < 0.01 and moved[:, 2].max() - moved[0, 2] > rise_m
    assert np.abs(support - support[0]).max() < 0.005
    _person_in_frame_throughout(demo)


def _check_toy_demo(scene, script, demo, gt):
    state = f"only {scene.task.in_basket_share(scene.data):.0%} of the toy in the basket"
    _check_pick_and_put_demo(scene, script, demo, gt, "toy", "basket", 0.1, state)


def test_toy_demo_picks_the_toy_up_and_drops_it_in_the_basket(performed):
    _check_toy_demo(*_record(performed, "toy", 1, seed=0))


@pytest.mark.slow
@pytest.mark.parametrize("preset, seed", [(2, 1), (3, 2)])
def test_toy_demo_other_presets_and_layouts(performed, preset, seed):
    _check_toy_demo(*_record(performed, "toy", preset, seed))


def _check_snacks_demo(scene, script, demo, gt):
    state = f"only {scene.task.on_plate_share(scene.data):.0%} of the bag over the plate"
    _check_pick_and_put_demo(scene, script, demo, gt, "snacks", "plate", 0.08, state)


def test_snacks_demo_picks_the_bag_up_and_lays_it_on_the_plate(performed):
    _check_snacks_demo(*_record(performed, "snacks", 1, seed=0))


@pytest.mark.slow
@pytest.mark.parametrize("preset, seed", [(2, 1), (3, 2)])
def test_snacks_demo_other_presets_and_layouts(performed, preset, seed):
    _check_snacks_demo(*_record(performed, "snacks", preset, seed))


def _check_bagging_demo(scene, script, demo, gt):
    """Both hands at once: the bag's hand lifts the handle (opening the flap) over the same frames as the
    other reaches over the chips; the flap stays open until the chips are in; the chips end in the bag."""
    t = scene.task
    assert scene.task.success(scene.model, scene.data), f"only {t.in_bag_share(scene.data):.0%} of the chips in"
    steps = gt["steps"]
    assert len(steps) == len(script)
    opening = next(i for i, g in enumerate(script) if g.with_next)
    a, b = steps[opening], steps[opening + 1]
    assert {a["side"], b["side"]} == {"left", "right"} and (a["start_frame"], a["end_frame"]) == (
        b["start_frame"],
        b["end_frame"],
    )
    assert a["segment"] == "manipulation" and a["target"] == "bag" and b["segment"] == "reach"
    wrist = {s: demo.joint(f"{s}_wrist")[:, :3, 3] for s in ("left", "right")}
    frames = slice(a["start_frame"], a["end_frame"] + 1)
    for s in ("left", "right"):
        assert np.linalg.norm(wrist[s][frames][-1] - wrist[s][frames][0]) > 0.1, f"the {s} hand moves too"
    for g, s in zip(script, steps, strict=True):
        np.testing.assert_allclose(wrist[g.side][s["end_frame"]], g.wrist_pos_m, atol=2e-3)
    # the flap's handle rose with the hand and stayed up while the chips went in
    handle = gt["traj_bag_handle"]
    dropped = next(s for g, s in zip(script, steps, strict=True) if g.detach == "chips")["end_frame"]
    assert handle[a["end_frame"], 2] - handle[0, 2] > 0.1 and handle[dropped, 2] - handle[0, 2] > 0.1
    _person_in_frame_throughout(demo)


def test_bagging_demo_holds_the_bag_open_with_one_hand_and_puts_the_chips_in_with_the_other(performed):
    _check_bagging_demo(*_record(performed, "bagging", 1, seed=0))


@pytest.mark.slow
@pytest.mark.parametrize("preset, seed", [(2, 1), (3, 2)])
def test_bagging_demo_other_presets_and_layouts(performed, preset, seed):
    _check_bagging_demo(*_record(performed, "bagging", preset, seed))


def test_subgoals_run_together_only_for_different_hands():
    from okami_envs.tasks.subgoals import Subgoal, together

    def g(side, with_next=False):
        return Subgoal("reach", side, np.zeros(3), np.eye(3), "open", 1.0, "reach", "x", with_next=with_next)

    groups = together([g("left"), g("left", True), g("right"), g("right")])
    assert [[s.side for s in grp] for grp in groups] == [["left"], ["left", "right"], ["right"]]
    with pytest.raises(ValueError, match="same hand"):
        together([g("left", True), g("left")])
    with pytest.raises(ValueError, match="nothing follows"):
        together([g("left"), g("right", True)])
