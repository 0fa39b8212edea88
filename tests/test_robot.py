import numpy as np

from okami_envs import robot as gr1


def test_action_layout_names_and_slices():
    assert gr1.ACTION_DIM == 26 == len(set(gr1.ACTION_NAMES))
    assert gr1.ACTION_NAMES[0] == "right_arm/shoulder_pitch"
    assert gr1.ACTION_NAMES[7] == "left_arm/shoulder_pitch"
    assert gr1.ACTION_NAMES[14:20] == tuple(f"right_hand/{d}" for d in gr1.HAND_DOFS)
    assert gr1.ACTION_NAMES[20:] == tuple(f"left_hand/{d}" for d in gr1.HAND_DOFS)
    assert gr1.HAND_DOFS == ("pinky", "ring", "middle", "index", "thumb_bend", "thumb_rot")


def test_ready_posture_is_mirror_symmetric_and_open_handed():
    r, left = gr1.READY_ARM_QPOS_RAD[:7], gr1.READY_ARM_QPOS_RAD[7:]
    mirror = np.array([1, -1, -1, 1, -1, -1, 1])  # roll/yaw joints flip sign between the arms
    np.testing.assert_allclose(left, r * mirror)
    assert np.all(gr1.READY_ACTION[14:] == 0.0)


def test_hand_actuator_dof_map_covers_every_dof():
    assert len(gr1.HAND_ACTUATOR_DOF) == 12
    assert set(gr1.HAND_ACTUATOR_DOF.tolist()) == set(range(6))


def test_side_of_a_point_is_the_robots_hand_on_that_side():
    assert gr1.side_of(np.array([-0.2, -0.01, 1.0])) == "right"
    assert gr1.side_of(np.array([-0.2, 0.01, 1.0])) == "left"
