"""Human hand keypoints → Inspire closures and the hand frame, on the demonstrator's own hand shapes."""

from __future__ import annotations

import numpy as np
import pytest

from okami_envs.human import body_model, skeleton
from okami_envs.human.demo_scene import DemoScene
from okami_envs.human.demonstrator import REST_HAND, REST_WRIST_M
from okami_envs.human.okami_release import hand_keypoints_from_joints
from okami_envs.human.pose import HumanPoser
from okami_envs.tasks import TASKS
from okami_expert.hand_retarget import hand_frame, inspire_closures


@pytest.fixture(scope="module")
def shapes():
    s = DemoScene(TASKS["salt"], body_model.BodyShape(1.72))
    s.reset(0)
    p = HumanPoser(s.human_model, s.human_data)
    for side in ("left", "right"):
        p.set_arm(side, REST_WRIST_M[side], REST_HAND[side])
    out = {}
    for shape in ("open", "flat", "power", "fist"):
        for side in ("left", "right"):
            p.set_hand_shape(side, "open")
            p.set_hand_shape(side, shape)
        out[shape] = hand_keypoints_from_joints(s.human_joint_poses()[None])[0]
    s.close()
    return out


@pytest.mark.parametrize("side", ["left", "right"])
def test_closures_of_named_shapes(shapes, side):
    c = {k: inspire_closures(v[skeleton.HANDS.index(side)], side) for k, v in shapes.items()}
    np.testing.assert_allclose(c["open"], 0.0, atol=0.05)
    assert np.all(c["flat"][:4] < 0.1)
    assert np.all(c["power"][:4] > 0.9) and 0.3 < c["power"][4] < 0.7 and c["power"][5] > 0.8
    assert np.all(c["fist"][:4] >= c["power"][:4])


def test_hand_frame_matches_the_demonstrators_convention(shapes):
    for side in ("left", "right"):
        R, centre = hand_frame(shapes["open"][skeleton.HANDS.index(side)], side)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-9)
        assert np.linalg.det(R) > 0.999
        # the poser put this hand at REST_HAND: fingers and palm normal agree to a few degrees
        assert R[:, 0] @ REST_HAND[side][:, 0] > 0.97 and R[:, 1] @ REST_HAND[side][:, 1] > 0.97


def test_closures_calibrated_to_a_demos_half_closed_open_hand(shapes):
    """A reconstructed relaxed hand reads half closed; calibrated to the demo's most open frames it reads
    open, and a grasp still reads closed. A hand that never opens is not calibrated away."""
    from okami_expert.hand_retarget import MAX_OPEN_CLOSURE, open_hand_closures

    side = "right"
    i = skeleton.HANDS.index(side)
    relaxed = 0.55 * shapes["open"][i] + 0.45 * shapes["power"][i]  # between open and a power grasp
    demo = np.stack([relaxed] * 20 + [shapes["power"][i]] * 10)
    raw = inspire_closures(relaxed, side)
    assert raw[:4].mean() > 0.3, raw
    o = open_hand_closures(demo, side)
    np.testing.assert_allclose(inspire_closures(relaxed, side, o), 0.0, atol=1e-6)
    assert inspire_closures(shapes["power"][i], side, o)[:4].mean() > 0.8
    holding = open_hand_closures(np.stack([shapes["power"][i]] * 10), side)
    assert np.all(holding <= MAX_OPEN_CLOSURE)
    assert inspire_closures(shapes["power"][i], side, holding)[:4].mean() > 0.5, "still holding"


def test_the_thumb_opposes_as_the_fingers_wrap():
    """Fingers closing on a lying toy with the thumb read short of opposition (rotation 0.6, bend 0.9): the
    thumb swings fully round and, under the "swing" rule, bends halfway, its bend following the swing,
    whatever the bend read; an open hand is kept."""
    from okami_expert.hand_retarget import THUMB_WRAP_BEND_MAX, opposed_thumb

    c = np.array(
        [
            [0.9, 0.9, 0.9, 0.9, 0.9, 0.6],  # wrapping, thumb under-read
            [0.0, 0.0, 0.0, 0.0, 0.3, 0.1],  # open: untouched
            [0.5, 0.5, 0.5, 0.5, 0.2, 0.1],  # half closed: rotation at least 0.5
            [1.0, 1.0, 1.0, 1.0, 0.4, 1.0],  # already opposed
            [0.9, 0.9, 0.9, 0.9, 0.0, 1.0],  # wrapping, the thumb's bend read 0 (a noisy frame)
        ]
    )
    out = opposed_thumb(c, bend="swing")
    np.testing.assert_allclose(out[:, :4], c[:, :4])  # the fingers are the person's
    np.testing.assert_allclose(out[0, 4:], [THUMB_WRAP_BEND_MAX, 1.0])
    np.testing.assert_allclose(out[1], c[1])
    np.testing.assert_allclose(out[2, 4:], [0.5 * THUMB_WRAP_BEND_MAX, 0.5])  # the bend follows the swing
    np.testing.assert_allclose(out[3, 4:], [THUMB_WRAP_BEND_MAX, 1.0])  # a fist's bend is the power grasp's
    np.testing.assert_allclose(out[4, 4:], [THUMB_WRAP_BEND_MAX, 1.0])  # a thumb read straight still bends
    np.testing.assert_allclose(c[0, 4:], [0.9, 0.6])  # the input is not modified


def test_the_thumb_bend_rules_read_the_demo_differently():
    """A wrapped stretch whose bend reads 0 at the closing frame, then 0.3, 0.2, 0.4 (a noisy track): "read"
    keeps each frame's reading (capped), "held" one level for the stretch (the median, 0.25) following the
    swing, "swing" the most; all three leave an open frame and the rotation alone."""
    from okami_expert.hand_retarget import THUMB_WRAP_BEND_MAX, opposed_thumb

    c = np.array(
        [
            [0.0, 0.0, 0.0, 0.0, 0.3, 0.1],  # open
            [0.5, 0.5, 0.5, 0.5, 0.0, 0.1],  # closing, r = 0.5
            [0.9, 0.9, 0.9, 0.9, 0.3, 0.6],
            [0.9, 0.9, 0.9, 0.9, 0.2, 0.6],
            [0.9, 0.9, 0.9, 0.9, 0.9, 0.6],  # read past the most
        ]
    )
    swing, read, held = (opposed_thumb(c, bend=b) for b in ("swing", "read", "held"))
    for out in (swing, read, held):
        np.testing.assert_allclose(out[0], c[0])
        np.testing.assert_allclose(out[:, 5], [0.1, 0.5, 1.0, 1.0, 1.0])
    np.testing.assert_allclose(swing[1:, 4], THUMB_WRAP_BEND_MAX * np.array([0.5, 1.0, 1.0, 1.0]))
    np.testing.assert_allclose(read[1:, 4], [0.0, 0.3, 0.2, THUMB_WRAP_BEND_MAX])
    level = min(float(np.median([0.0, 0.3, 0.2, 0.9])), THUMB_WRAP_BEND_MAX)
    np.testing.assert_allclose(held[1:, 4], level * np.array([0.5, 1.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match="bend must be one of"):
        opposed_thumb(c, bend="straight")


def test_a_hand_letting_go_only_opens():
    """Each joint keeps its running minimum from the hand's command: the demo's thumb bend rising as the
    fingers open is not copied, and a joint already more open than the demo's first frame stays so."""
    from okami_expert.hand_retarget import only_opening

    demo = np.array([[0.9, 0.5], [0.6, 0.3], [0.4, 0.5], [0.1, 0.2]])
    out = only_opening(demo, np.array([0.95, 0.4]))
    np.testing.assert_allclose(out, [[0.9, 0.4], [0.6, 0.3], [0.4, 0.3], [0.1, 0.2]])
    assert np.all(np.diff(out, axis=0) <= 0)


def test_a_grip_closes_its_fingers_together():
    """Demonstrator 3's toy grip (index read 0.74, the other fingers 1.0): the index closes to 1.0. A finger
    short of ``GRIP_LEVEL_AT`` (a pinch's curled-away pinky) and the thumb are kept; an open hand is
    untouched; frames are levelled each on its own; the input is not modified; any leading shape works."""
    from okami_expert.hand_retarget import GRIP_LEVEL_AT, level_grip

    c = np.array(
        [
            [1.0, 1.0, 1.0, 0.74, 0.5, 1.0],  # one grip, its index read open
            [0.2, 0.8, 0.9, 0.6, 0.3, 0.7],  # the pinky not in the grip
            [0.1, 0.0, 0.2, 0.1, 0.4, 0.2],  # open
            [GRIP_LEVEL_AT, 0.7, GRIP_LEVEL_AT - 0.01, 0.7, 0.0, 0.0],  # at the level, and just short of it
        ]
    )
    out = level_grip(c)
    np.testing.assert_allclose(out[0], [1.0, 1.0, 1.0, 1.0, 0.5, 1.0])
    np.testing.assert_allclose(out[1], [0.2, 0.9, 0.9, 0.9, 0.3, 0.7])
    np.testing.assert_allclose(out[2], c[2])
    np.testing.assert_allclose(out[3], [0.7, 0.7, GRIP_LEVEL_AT - 0.01, 0.7, 0.0, 0.0])
    assert c[0, 3] == 0.74
    np.testing.assert_allclose(level_grip(c.reshape(2, 2, 6)).reshape(4, 6), out)


def test_a_closing_hand_moves_its_joints_in_step():
    """A hand coming in half closed unevenly (the little finger at 0.26, the thumb's rotation at 0), closing
    on a grip: in step, every joint arrives on the same control step and none moves faster than the
    rate; joint by joint, the thumb's bend arrives first and the rotation last. A joint opening, or one
    already there, keeps its own change; a gap all within one step is left as it is."""
    from okami_expert.hand_retarget import in_step_closing

    rate = 0.04
    want = np.array([1.0, 1.0, 1.0, 1.0, 0.5, 1.0])

    def arrivals(in_step):
        cmd = np.array([0.26, 0.0, 0.08, 0.06, 0.36, 0.0])
        at = np.full(6, -1)
        for t in range(60):
            step = np.clip(want - cmd, -1.0, rate)
            if in_step:
                step = in_step_closing(step, cmd, want, rate)
            assert np.all(step <= rate + 1e-12)
            cmd = cmd + step
            at[(at < 0) & (np.abs(want - cmd) < 1e-9)] = t
        return at

    together, alone = arrivals(True), arrivals(False)
    assert np.all(together == together[5]), together
    assert alone[4] < alone[0] < alone[5] and len(set(alone.tolist())) > 2, alone
    opening = in_step_closing(np.array([0.04, -0.2, 0.0]), np.array([0.2, 0.9, 0.5]), np.array([1.0, 0.3, 0.5]), 0.04)
    np.testing.assert_allclose(opening, [0.04, -0.2, 0.0])
    step = np.array([0.01, 0.03, 0.0])
    np.testing.assert_allclose(in_step_closing(step, np.zeros(3), step, 0.04), step)
