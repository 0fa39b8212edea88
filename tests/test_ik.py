import numpy as np

from okami_envs import ik


def test_reaches_a_reachable_point_and_flags_an_unreachable_one(drawer_env):
    env = drawer_env
    env.reset(seed=0)
    q_before = env.data.qpos.copy()
    target = np.array([-0.25, -0.2, 1.1])
    res = ik.solve_points_ik(env.model, env.data, "right", {ik.KNUCKLE_SITES["right"]: target})
    assert res.converged and res.err_m < 3e-3
    np.testing.assert_array_equal(env.data.qpos, q_before)  # data untouched
    far = ik.solve_points_ik(env.model, env.data, "right", {ik.KNUCKLE_SITES["right"]: np.array([0.6, -0.2, 1.1])})
    assert not far.converged and far.err_m > 0.3
    lo, hi = env.index.arm_limits_rad[:7].T
    assert np.all(far.qpos_arm_rad >= lo - 1e-9) and np.all(far.qpos_arm_rad <= hi + 1e-9)


def test_two_points_fix_the_hand_direction(drawer_env):
    env = drawer_env
    env.reset(seed=0)
    k = np.array([-0.22, -0.18, 1.1])
    w = k - 0.106 * np.array([1.0, 0.0, 0.0])
    res = ik.solve_points_ik(env.model, env.data, "right", {ik.KNUCKLE_SITES["right"]: k, ik.WRIST_SITES["right"]: w})
    assert res.converged
