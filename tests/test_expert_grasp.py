"""Grasp placement: a grasp puts the object where the Inspire hand holds it, wherever the person held it."""

from __future__ import annotations

import numpy as np

from okami_envs.human import body_model, skeleton
from okami_envs.human.demo_scene import DemoScene
from okami_envs.human.demonstrator import REST_HAND, REST_WRIST_M
from okami_envs.human.okami_release import hand_keypoints_from_joints
from okami_envs.human.pose import HumanPoser
from okami_envs.tasks import TASKS
from okami_expert.grasp import (
    HUMAN_TO_ROBOT_PALM_M,
    INSPIRE_GRASP_ALONG_M,
    INSPIRE_TOP_GRASP_ALONG_M,
    grasp_along_m,
    grasp_palm_offset,
    object_centre_along,
)
from okami_expert.hand_retarget import hand_frame, inspire_closures


def _power_grasp_keypoints(height_m: float, shape: str = "power") -> np.ndarray:
    """(21, 3) right-hand keypoints of a person ``height_m`` tall closing a power grasp (or another hand
    ``shape``), turned as for taking a bottle: fingers forward (+x), palm facing +y, thumb up."""
    scene = DemoScene(TASKS["salt"], body_model.BodyShape(height_m))
    scene.reset(0)
    poser = HumanPoser(scene.human_model, scene.human_data)
    for side in ("left", "right"):
        poser.set_arm(side, REST_WRIST_M[side], REST_HAND[side])
    poser.set_hand_shape("right", shape)
    kp = hand_keypoints_from_joints(scene.human_joint_poses()[None])[0, skeleton.HANDS.index("right")]
    scene.close()
    R, c = hand_frame(kp.astype(np.float64), "right")
    return (kp - c) @ R + c  # R_world_hand → identity


def _cylinder_side(
    axis_xy: np.ndarray, radius_m: float, z_m: tuple[float, float], towards_xy: np.ndarray
) -> np.ndarray:
    """Points on the half of a vertical cylinder's side that faces ``towards_xy`` (a camera's view)."""
    a0 = np.arctan2(*(towards_xy - axis_xy)[::-1])
    a, z = np.meshgrid(a0 + np.linspace(-1.3, 1.3, 30), np.linspace(*z_m, 12))
    return np.stack(
        [axis_xy[0] + radius_m * np.cos(a.ravel()), axis_xy[1] + radius_m * np.sin(a.ravel()), z.ravel()], axis=1
    )


def test_a_grasp_puts_the_object_where_the_inspire_holds_it():
    for height_m in (1.58, 1.90):  # a small and a big hand
        kp = _power_grasp_keypoints(height_m)
        R, c = hand_frame(kp, "right")
        closure = float(np.mean(inspire_closures(kp, "right")[:4]))
        assert closure > 0.9
        for along_m in (-0.02, 0.0, 0.015):  # the person held the bottle near the heel … near the finger bases
            axis = c + along_m * R[:, 0] + 0.035 * R[:, 1]
            cloud = _cylinder_side(axis[:2], 0.022, (axis[2] - 0.05, axis[2] + 0.05), axis[:2] + np.array([0.3, -0.5]))
            np.testing.assert_allclose(
                object_centre_along(cloud, c, R[:, 0]), R[:, 0] @ (np.r_[axis[:2], c[2]] - c), atol=0.002
            )
            robot_palm = c + R @ grasp_palm_offset(kp, "right", cloud)
            got = R[:, 0] @ (np.r_[axis[:2], robot_palm[2]] - robot_palm)
            np.testing.assert_allclose(got, INSPIRE_GRASP_ALONG_M * closure + (1 - closure) * along_m, atol=0.002)
    # a box has no axis: the middle of its extent along the direction
    box = np.array([[x, y, 0.0] for x in np.linspace(0.1, 0.16, 7) for y in (0.0, 0.04)])
    assert abs(object_centre_along(box, np.zeros(3), np.array([1.0, 0.0, 0.0])) - 0.13) < 0.002


def test_palm_offsets_calibrated_to_the_demos_open_hand():
    """A relaxed reconstructed hand reads part closed: calibrated to the demo's most open frames, a step
    with such a hand gets no palm offset (a push), while a real grasp keeps its full offset."""
    from okami_expert.grasp import HUMAN_TO_ROBOT_PALM_M, robot_palm_offset
    from okami_expert.hand_retarget import open_hand_closures

    power = _power_grasp_keypoints(1.72)
    relaxed = 0.55 * _power_grasp_keypoints(1.72, "open") + 0.45 * power  # what a reconstruction gives at rest
    raw = robot_palm_offset(np.stack([relaxed] * 5), "right")
    assert np.linalg.norm(raw) > 0.1 * np.linalg.norm(HUMAN_TO_ROBOT_PALM_M), raw
    demo_open = open_hand_closures(np.stack([relaxed] * 20 + [power] * 5), "right")
    np.testing.assert_allclose(robot_palm_offset(np.stack([relaxed] * 5), "right", demo_open), 0.0, atol=1e-9)
    grasp = robot_palm_offset(np.stack([relaxed, power]), "right", demo_open)
    assert np.linalg.norm(grasp) > 0.5 * np.linalg.norm(raw), (grasp, raw)
    assert np.mean(inspire_closures(power, "right", demo_open)[:4]) > 0.5


def test_a_hooked_hand_puts_the_inspires_distal_joints_on_the_persons(drawer_env):
    """The wrap offset (a bottle's) leaves a hooking Inspire's curled fingers short of the edge the
    person's fingers hook; the hook offset lands its distal joints on the person's."""
    from okami_expert.grasp import bearing_point, hook_palm_offset, robot_palm_offset
    from okami_expert.kinematics import CLOSURE_GRID, distal_in_palm

    table = distal_in_palm(drawer_env.unwrapped.model, "right")
    for height_m in (1.58, 1.90):
        kp = _power_grasp_keypoints(height_m, "hook")
        R, c = hand_frame(kp, "right")
        closure = float(np.mean(inspire_closures(kp, "right")[:4]))
        robot_distal = np.array([np.interp(closure, CLOSURE_GRID, table[:, k]) for k in range(3)])

        human = bearing_point(kp)
        hook = c + R @ (hook_palm_offset(kp, "right", table) + robot_distal)
        wrap = c + R @ (robot_palm_offset(kp, "right") + robot_distal)
        assert np.linalg.norm(hook - human) < 1e-9
        assert np.linalg.norm(wrap - human) > 0.015


def test_what_fits_in_the_hand():
    from okami_expert.grasp import fits_in_hand

    bottle = _cylinder_side(np.array([0.1, -0.2]), 0.025, (1.0, 1.12), np.array([-0.5, 0.0]))
    lid = np.array([[x, y, 1.1] for x in np.linspace(-0.2, -0.19, 3) for y in np.linspace(-0.15, 0.15, 31)])
    assert fits_in_hand(bottle) and not fits_in_hand(lid)


def test_a_palm_down_grasp_holds_the_object_under_the_finger_bases():
    """Palm facing sideways: ``INSPIRE_GRASP_ALONG_M``; facing down: ``INSPIRE_TOP_GRASP_ALONG_M``; blended
    between."""
    assert grasp_along_m(np.array([0.0, 1.0, 0.0])) == INSPIRE_GRASP_ALONG_M
    assert grasp_along_m(np.array([0.0, 0.0, -1.0])) == INSPIRE_TOP_GRASP_ALONG_M
    mid = grasp_along_m(np.array([0.0, np.sqrt(1 - 0.7**2), -0.7]))
    assert INSPIRE_GRASP_ALONG_M < mid < INSPIRE_TOP_GRASP_ALONG_M


def test_a_grasp_slides_the_palm_level_along_pitched_fingers():
    """A palm-down hand whose fingers pitch up 15°: the palm slides along the fingers' horizontal direction
    to put the object where the Inspire holds it, keeping its height above the object."""
    kp = _power_grasp_keypoints(1.75)
    R0, c0 = hand_frame(kp, "right")
    # turn the hand palm down (normal −z), fingers forward and pitched up 15°
    pitch = np.deg2rad(15.0)
    f = np.array([np.cos(pitch), 0.0, np.sin(pitch)])
    n = np.array([np.sin(pitch), 0.0, -np.cos(pitch)])
    R_target = np.stack([f, n, np.cross(f, n)], axis=1)
    c = np.array([0.0, 0.0, 1.1])
    kp_down = (kp - c0) @ (R_target @ R0.T).T + c
    R, c1 = hand_frame(kp_down, "right")
    lying = _box_cloud(c1 + np.array([0.03, 0.0, -0.045]), np.array([0.025, 0.06, 0.02]))
    closure = float(np.mean(inspire_closures(kp_down, "right")[:4]))
    shift = R @ grasp_palm_offset(kp_down, "right", lying)
    assert abs(shift[2] - closure * (R @ np.array([0.0, HUMAN_TO_ROBOT_PALM_M[1], 0.0]))[2]) < 1e-9, "level slide"
    robot_palm = c1 + shift
    along = lying[:, 0].mean() - robot_palm[0]  # the object's middle ahead of the robot's palm, horizontally
    np.testing.assert_allclose(
        along, closure * grasp_along_m(n) + (1 - closure) * (lying[:, 0].mean() - c1[0]), atol=0.004
    )


def _box_cloud(centre: np.ndarray, half: np.ndarray, n: int = 600) -> np.ndarray:
    rng = np.random.default_rng(0)
    return centre + rng.uniform(-1, 1, (n, 3)) * half
