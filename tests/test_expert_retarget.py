"""pink IK on the arm model: palm targets are met, the frozen arm stays put, limb frames are consistent;
a grasp puts the object where the Inspire hand holds it, wherever the person held it."""

from __future__ import annotations

import numpy as np

from okami_envs import robot as gr1
from okami_expert.kinematics import ArmKinematics
from okami_envs.human import body_model, skeleton
from okami_envs.human.demo_scene import DemoScene
from okami_envs.human.demonstrator import REST_HAND, REST_WRIST_M
from okami_envs.human.okami_release import hand_keypoints_from_joints
from okami_envs.human.pose import HumanPoser
from okami_envs.tasks import TASKS
from okami_expert.hand_retarget import hand_frame, inspire_closures
from okami_expert.retarget import INSPIRE_GRASP_ALONG_M, ArmIK, ArmTargets, grasp_palm_offset, limb_frames, object_centre_along


def test_ik_reaches_a_reachable_palm_pose(drawer_env):
    kin = ArmKinematics.from_mujoco(drawer_env.unwrapped.model)
    ik = ArmIK(kin)
    q_ready = np.asarray(gr1.READY_ARM_QPOS_RAD, dtype=np.float64)
    rng = np.random.default_rng(3)
    for _ in range(5):
        q_goal = q_ready + rng.uniform(-0.3, 0.3, 14)
        q_goal = np.clip(q_goal, kin.lower, kin.upper)
        T = kin.fk(q_goal, "right_palm")
        q = ik.solve(q_ready, ArmTargets({"right": T}, {}, {}), ("right",), iters=40)
        got = kin.fk(q, "right_palm")
        assert np.linalg.norm(got[:3, 3] - T[:3, 3]) < 0.005
        np.testing.assert_array_equal(q[7:], q_ready[7:])  # the left arm was not asked to move


def test_limb_frames_are_rotations_with_x_along_the_bone():
    U, F, n = limb_frames(np.array([0.0, 0, 0]), np.array([0.0, 0, -0.3]), np.array([0.25, 0, -0.35]))
    for R in (U, F):
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) > 0.999
    np.testing.assert_allclose(U[:, 0], [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(U[:, 2], F[:, 2], atol=1e-12)  # the arm-plane normal is shared
    # a straight arm keeps the previous normal
    _, _, n2 = limb_frames(np.zeros(3), np.array([0.0, 0, -0.3]), np.array([0.0, 0, -0.6]), prev_normal=n)
    np.testing.assert_allclose(n2, n)


def _power_grasp_keypoints(height_m: float) -> np.ndarray:
    """(21, 3) right-hand keypoints of a person ``height_m`` tall closing a power grasp, turned as for
    taking a bottle: fingers forward (+x), palm facing +y, thumb up."""
    scene = DemoScene(TASKS["salt"], body_model.BodyShape(height_m))
    scene.reset(0)
    poser = HumanPoser(scene.human_model, scene.human_data)
    for side in ("left", "right"):
        poser.set_arm(side, REST_WRIST_M[side], REST_HAND[side])
    poser.set_hand_shape("right", "power")
    kp = hand_keypoints_from_joints(scene.human_joint_poses()[None])[0, skeleton.HANDS.index("right")]
    scene.close()
    R, c = hand_frame(kp.astype(np.float64), "right")
    return (kp - c) @ R + c  # R_world_hand → identity


def _cylinder_side(axis_xy: np.ndarray, radius_m: float, z_m: tuple[float, float], towards_xy: np.ndarray) -> np.ndarray:
    """Points on the half of a vertical cylinder's side that faces ``towards_xy`` (a camera's view)."""
    a0 = np.arctan2(*(towards_xy - axis_xy)[::-1])
    a, z = np.meshgrid(a0 + np.linspace(-1.3, 1.3, 30), np.linspace(*z_m, 12))
    return np.stack([axis_xy[0] + radius_m * np.cos(a.ravel()), axis_xy[1] + radius_m * np.sin(a.ravel()), z.ravel()], axis=1)


def test_a_grasp_puts_the_object_where_the_inspire_holds_it():
    for height_m in (1.58, 1.90):  # a small and a big hand
        kp = _power_grasp_keypoints(height_m)
        R, c = hand_frame(kp, "right")
        closure = float(np.mean(inspire_closures(kp, "right")[:4]))
        assert closure > 0.9
        for along_m in (-0.02, 0.0, 0.015):  # the person held the bottle near the heel … near the finger bases
            axis = c + along_m * R[:, 0] + 0.035 * R[:, 1]
            cloud = _cylinder_side(axis[:2], 0.022, (axis[2] - 0.05, axis[2] + 0.05), axis[:2] + np.array([0.3, -0.5]))
            np.testing.assert_allclose(object_centre_along(cloud, c, R[:, 0]), R[:, 0] @ (np.r_[axis[:2], c[2]] - c), atol=0.002)
            robot_palm = c + R @ grasp_palm_offset(kp, "right", cloud)
            got = R[:, 0] @ (np.r_[axis[:2], robot_palm[2]] - robot_palm)
            np.testing.assert_allclose(got, INSPIRE_GRASP_ALONG_M * closure + (1 - closure) * along_m, atol=0.002)
    # a box has no axis: the middle of its extent along the direction
    box = np.array([[x, y, 0.0] for x in np.linspace(0.1, 0.16, 7) for y in (0.0, 0.04)])
    assert abs(object_centre_along(box, np.zeros(3), np.array([1.0, 0.0, 0.0])) - 0.13) < 0.002
