import mujoco
import numpy as np
import pytest

from okami_envs.human import body_model, skeleton


def _compiled(shape):
    spec = mujoco.MjSpec()
    body_model.add_human(spec, shape, pos_m=(0.5, 0.2, 0.0))
    m = spec.compile()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    return m, d


def _joint_positions(m, d):
    return np.array([d.xpos[m.body("human_" + j).id] for j in skeleton.SMPLH_JOINTS])


@pytest.mark.parametrize("height", [1.5, 1.75, 1.95])
def test_height_and_symmetry(height):
    m, d = _compiled(body_model.BodyShape(height_m=height))
    p = _joint_positions(m, d)
    assert m.nbody == 1 + 52
    head_top = p[skeleton.SMPLH_JOINTS.index("head"), 2] + body_model.HEAD_TOP_ABOVE_HEAD_M * height / 1.75
    feet = p[[skeleton.SMPLH_JOINTS.index("left_foot"), skeleton.SMPLH_JOINTS.index("right_foot")], 2].min()
    assert head_top == pytest.approx(height, abs=0.01)
    assert feet == pytest.approx(0.01 * height / 1.75, abs=0.005)
    for j in skeleton.SMPLH_JOINTS:
        if j.startswith("left_"):
            a, b = p[skeleton.SMPLH_JOINTS.index(j)], p[skeleton.SMPLH_JOINTS.index("right_" + j[5:])]
            np.testing.assert_allclose([a[0], a[1] - 0.2, a[2]], [b[0], -(b[1] - 0.2), b[2]], atol=1e-9)


def test_limb_scales_change_reach_but_not_height():
    m0, d0 = _compiled(body_model.BodyShape(height_m=1.75))
    m1, d1 = _compiled(body_model.BodyShape(height_m=1.75, arm_scale=1.1, leg_scale=1.1))
    i_s, i_w, i_h = (skeleton.SMPLH_JOINTS.index(j) for j in ("right_shoulder", "right_wrist", "head"))
    p0, p1 = _joint_positions(m0, d0), _joint_positions(m1, d1)
    assert np.linalg.norm(p1[i_w] - p1[i_s]) == pytest.approx(1.1 * np.linalg.norm(p0[i_w] - p0[i_s]), rel=1e-6)
    assert p1[i_h, 2] == pytest.approx(p0[i_h, 2], abs=1e-6)


def test_hand_has_15_joints_per_side_in_smplh_order():
    m, d = _compiled(body_model.BodyShape())
    p = _joint_positions(m, d)
    wrist = p[skeleton.SMPLH_JOINTS.index("left_wrist")]
    tips = [p[skeleton.SMPLH_JOINTS.index(f"left_{f}3")] for f in ("index", "middle", "ring", "pinky")]
    assert all(t[1] > wrist[1] + 0.1 for t in tips)  # T-pose: fingers point out along +y for the left hand
    assert body_model.rest_offsets(body_model.BodyShape())["right_index1"][0] == "right_wrist"


def test_flesh_never_collides_and_bad_shapes_are_rejected():
    m, _ = _compiled(body_model.BodyShape())
    assert np.all(m.geom_contype == 0) and np.all(m.geom_conaffinity == 0)
    with pytest.raises(ValueError, match="height_m=2.1 outside"):
        body_model.BodyShape(height_m=2.1)
    with pytest.raises(ValueError, match="arm_scale=1.3 outside"):
        body_model.BodyShape(arm_scale=1.3)
