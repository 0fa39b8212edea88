"""pink IK on the arm model: palm targets are met, the frozen arm stays put, limb frames are consistent."""

from __future__ import annotations

import numpy as np

from okami_envs import robot as gr1
from okami_expert.arm_ik import ArmIK, ArmTargets, limb_frames
from okami_expert.kinematics import ArmKinematics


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


def test_the_arm_plane_turns_smoothly_as_the_elbow_straightens_and_bends_in_another_plane():
    """The forearm swings through straight from the x–z plane to the y–z plane at 20 frames per swing:
    read raw, the plane jumps 90° in one frame; followed, it never turns more than 20° a frame and ends
    in the new plane."""
    sh, el = np.zeros(3), np.array([0.0, 0.0, -0.3])
    bends = np.concatenate([np.linspace(0.6, 0.0, 20), np.linspace(0.0, 0.6, 20)[1:]])
    dirs = [np.array([1.0, 0, 0])] * 20 + [np.array([0, 1.0, 0])] * 19
    n = None
    normals = []
    for b, d in zip(bends, dirs, strict=True):
        wr = el + 0.25 * (np.cos(b) * np.array([0, 0, -1.0]) + np.sin(b) * d)
        _, _, n = limb_frames(sh, el, wr, n)
        normals.append(n)
    steps = [np.degrees(np.arccos(np.clip(a @ b, -1, 1))) for a, b in zip(normals, normals[1:], strict=False)]
    assert max(steps) < 20.0, max(steps)
    np.testing.assert_allclose(np.abs(normals[-1]), [1.0, 0, 0], atol=0.05)  # the new plane's normal: ±x


def test_a_palm_target_by_the_chest_keeps_the_forearm_out_of_the_torso(drawer_env):
    """The right palm asked to a pose in front of the chest, fingers forward (where Bagging's carry ended
    and the forearm struck the torso): without the torso barrier the IK meets it with the forearm's centre
    inside the torso's bounding sphere; with it the forearm's centre stays beyond that sphere plus
    ``TORSO_CLEARANCE_M`` (to 2 mm) and the palm still comes within 3 cm (it gives up orientation first)."""
    from okami_expert.arm_ik import TORSO_CLEARANCE_M

    kin = ArmKinematics.from_mujoco(drawer_env.unwrapped.model)
    ik = ArmIK(kin)
    q_ready = np.asarray(gr1.READY_ARM_QPOS_RAD, dtype=np.float64)
    T = np.eye(4)
    c, s = np.cos(np.deg2rad(16.0)), np.sin(np.deg2rad(16.0))
    T[:3, :3] = [[c, s, 0.0], [s, -c, 0.0], [0.0, 0.0, -1.0]]  # fingers forward-left, palm down
    T[:3, 3] = kin.fk(q_ready, "torso")[:3, 3] + [0.13, 0.05, 0.015]
    targets = ArmTargets({"right": T}, {}, {})
    d_min = kin.torso_radius_m + TORSO_CLEARANCE_M

    def forearm_to_torso(q):
        kin.forward(q)
        return float(np.linalg.norm(kin.pose("right_forearm_centre")[:3, 3] - kin.pose("torso")[:3, 3]))

    free = ArmIK(ArmKinematics.from_mujoco(drawer_env.unwrapped.model), torso_barrier=False)
    q = q_ready
    q_free = q_ready
    for _ in range(60):  # the expert's loop: a few iterations per control step, from the last command
        q = ik.solve(q, targets, ("right",), q_posture=q_ready, iters=2)
        q_free = free.solve(q_free, targets, ("right",), q_posture=q_ready, iters=2)
    assert forearm_to_torso(q_free) < d_min - 0.02, "the target drives the forearm into the torso"
    assert forearm_to_torso(q) > d_min - 0.002
    assert np.linalg.norm(kin.fk(q, "right_palm")[:3, 3] - T[:3, 3]) < 0.03
