import mujoco
import numpy as np
import pytest

from okami_envs.human import body_model, skeleton
from okami_envs.human.pose import HAND_SHAPES, HumanPoser


@pytest.fixture()
def poser():
    spec = mujoco.MjSpec()
    body_model.add_human(spec, body_model.BodyShape(1.7), pos_m=(-0.6, 0.0, 0.0))
    m = spec.compile()
    return HumanPoser(m, mujoco.MjData(m))


def _hand(fingers, normal):
    f = np.asarray(fingers, float) / np.linalg.norm(fingers)
    n = np.asarray(normal, float) - f * (np.asarray(normal, float) @ f)
    n /= np.linalg.norm(n)
    return np.stack([f, n, np.cross(f, n)], axis=1)


@pytest.mark.parametrize("side", ["left", "right"])
def test_wrist_reaches_the_target_with_the_elbow_below(poser, side):
    sign = 1 if side == "left" else -1
    rng = np.random.default_rng(0)
    for _ in range(20):
        target = np.array([rng.uniform(-0.45, -0.15), sign * rng.uniform(0.0, 0.3), rng.uniform(1.0, 1.3)])
        R = _hand([1.0, 0.0, -0.3], [0.0, -sign, 0.0])
        reach = poser.upper_arm_m[side] + poser.forearm_m[side]
        if np.linalg.norm(target - poser.joint_pos(f"{side}_shoulder")) > 0.95 * reach:
            continue
        err = poser.set_arm(side, target, R)
        assert err < 1e-6
        np.testing.assert_allclose(poser.joint_pos(f"{side}_wrist"), target, atol=1e-6)
        np.testing.assert_allclose(poser.hand_frame(side), R, atol=1e-6)
        elbow, shoulder = poser.joint_pos(f"{side}_elbow"), poser.joint_pos(f"{side}_shoulder")
        assert elbow[2] < (target[2] + shoulder[2]) / 2, "the elbow bends downwards, not up"
        # bone lengths preserved
        assert np.linalg.norm(elbow - shoulder) == pytest.approx(poser.upper_arm_m[side], abs=1e-9)


def test_out_of_reach_reports_the_error(poser):
    err = poser.set_arm("right", np.array([0.5, -0.2, 1.2]), _hand([1, 0, 0], [0, 1, 0]))
    assert err > 0.2


def test_hand_shapes_curl_the_fingers_towards_the_palm(poser):
    R = _hand([1.0, 0.0, 0.0], [0.0, 0.0, -1.0])  # palm down, fingers forward
    poser.set_arm("right", np.array([-0.2, -0.2, 1.15]), R)
    wrist = poser.joint_pos("right_wrist")

    def tip_below_palm():
        tip = poser.joint_pos("right_index3")
        return (wrist - tip) @ np.array([0, 0, 1.0]), np.linalg.norm(tip - wrist)

    poser.set_hand_shape("right", "open")
    open_drop, open_reach = tip_below_palm()
    poser.set_hand_shape("right", "power")
    power_drop, power_reach = tip_below_palm()
    assert power_drop > open_drop + 0.02  # fingertips curl towards the palm side (down)
    assert power_reach < open_reach - 0.02
    with pytest.raises(ValueError, match="unknown hand shape 'claw'"):
        poser.set_hand_shape("right", "claw")
    assert set(HAND_SHAPES) >= {"open", "power", "pinch", "flat"}
    assert skeleton.SMPLH_JOINTS.index("right_index3") == 39
