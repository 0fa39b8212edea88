"""The OKAMI expert end to end (one short episode per case), the mirror-image plan, clean stops."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from okami_envs.rollout import Outcome, Status, rollout
from okami_expert.expert import OkamiExpert, check_across_skew_deg, check_release_open_per_step
from okami_expert.plan import mirror_plan
from okami_expert.planner import Planner


@pytest.fixture(scope="module")
def drawer_plan(record_demo):
    return Planner().plan_file(record_demo("drawer", 1, 0))


def _episode(env, expert, seed):
    def check(t, obs, a, info):
        assert a.shape == (26,) and np.all(np.isfinite(a))

    return rollout(env, expert, seed, on_step=check)


def test_okami_without_vision_closes_the_drawer(drawer_env, drawer_plan):
    expert = OkamiExpert(drawer_plan, drawer_env, localisation="ground-truth")
    e = _episode(drawer_env, expert, seed=0)
    assert e.outcome is Outcome.SUCCESS, (e.final_info["drawer_open_m"], e.reason)
    assert expert.ik_calls > 0 and expert.ik_time_s / expert.ik_calls < 0.02


def test_a_layout_on_the_other_side_uses_the_mirrored_plan(drawer_env, drawer_plan):
    """Seed 1 puts the cabinet on the robot's left; the demo used the right hand."""
    expert = OkamiExpert(drawer_plan, drawer_env, localisation="ground-truth")
    drawer_env.reset(seed=1)
    side = "left" if drawer_env.unwrapped.object_pose("cabinet")[1, 3] > 0 else "right"
    e = _episode(drawer_env, expert, seed=1)
    assert expert.plan.steps[0].moving_arm == side
    assert e.outcome in (Outcome.SUCCESS, Outcome.POLICY_FAILED) and e.reason, "ends with success or a stated reason"


def test_without_mirroring_the_demos_arm_serves_every_layout(drawer_env, drawer_plan):
    """``mirror=False`` (the paper's protocol): the cabinet on the left still gets the demo's right arm."""
    expert = OkamiExpert(drawer_plan, drawer_env, localisation="ground-truth", mirror=False)
    obs, _ = drawer_env.reset(seed=1)
    expert.reset(1)
    expert.act(obs)
    assert len(expert.plans) == 1 and expert.plan is drawer_plan
    assert expert.plan.steps[0].moving_arm == drawer_plan.steps[0].moving_arm


def test_mirroring_twice_is_the_identity(drawer_plan):
    back = mirror_plan(mirror_plan(drawer_plan))
    for a, b in zip(drawer_plan.steps, back.steps, strict=True):
        assert a.moving_arm == b.moving_arm
        for k in a.arrays:
            np.testing.assert_allclose(a.arrays[k], b.arrays[k], atol=1e-6)
    m = mirror_plan(drawer_plan)
    assert m.steps[0].moving_arm != drawer_plan.steps[0].moving_arm
    np.testing.assert_allclose(
        m.steps[0].arrays["target_cloud_start"][:, 1],
        -drawer_plan.steps[0].arrays["target_cloud_start"][:, 1],
        atol=1e-6,
    )


def test_an_object_out_of_sight_ends_the_episode_cleanly(drawer_env, drawer_plan):
    expert = OkamiExpert(drawer_plan, drawer_env, localisation="vision")
    obs, _ = drawer_env.reset(seed=0)
    expert.reset(0)
    e = drawer_env.unwrapped
    e.set_object_pose("cabinet", np.array([3.0, 3.0, 0.0]), 0.0)  # far outside the head camera's view
    mujoco.mj_forward(e.model, e.data)
    a = expert.act(obs)
    assert expert.status is Status.FAILED and "not visible" in expert.reason, expert.reason
    assert a.shape == (26,)


def test_an_object_half_hidden_at_a_later_step_keeps_its_fuller_views_pose(drawer_env, drawer_plan):
    """Localised again with under ``OCCLUDED_SHARE`` of the points it showed (the robot's hand between it
    and the camera), an object keeps the ``T_Δ`` and the view it had; seen whole again, it takes the new
    fit and view. What the localiser finds is stubbed: this is the expert's rule, not a registration."""
    from okami_expert.expert import OCCLUDED_SHARE

    class Stub:
        def __init__(self) -> None:
            self.last_cloud: dict[str, np.ndarray] = {}
            self.next: tuple[np.ndarray, np.ndarray] | None = None

        def delta(self, name: str, demo_cloud_m: np.ndarray) -> np.ndarray:
            assert self.next is not None
            T, self.last_cloud[name] = self.next
            return T

    expert = OkamiExpert(drawer_plan, drawer_env, localisation="ground-truth")
    drawer_env.reset(seed=0)
    expert.reset(0)
    stub = Stub()
    expert.localiser = stub
    rng = np.random.default_rng(0)
    full, T1, T2, T3 = rng.normal(size=(200, 3)), np.eye(4), np.eye(4), np.eye(4)
    T1[:3, 3], T2[:3, 3], T3[:3, 3] = [0.1, 0, 0], [0.3, 0, 0], [0.12, 0, 0]
    demo = rng.normal(size=(50, 3))
    stub.next = (T1, full)
    assert expert._delta("bowl", demo) is T1
    stub.next = (T2, full[: int(OCCLUDED_SHARE * 200) - 1])  # the hand hides a third of it
    assert expert._delta("bowl", demo) is T1 and expert._views["bowl"] is not stub.last_cloud["bowl"]
    assert len(expert._views["bowl"]) == 200
    stub.next = (T3, full[:190])  # in sight again
    assert expert._delta("bowl", demo) is T3 and len(expert._views["bowl"]) == 190


def test_replay_keeps_the_human_timing_unless_the_joints_would_outrun_their_limits():
    from okami_expert.expert import control_samples

    at = control_samples(31, fps=30.0, control_hz=20.0)
    np.testing.assert_allclose(at, np.linspace(0, 30, 21))  # 31 frames at 30 fps: 21 control steps, the human's timing
    q = np.zeros((31, 14))
    q[:, 0] = np.linspace(0.0, 3.0, 31)  # 3 rad in one second: three times a 1 rad/s joint's limit
    cap = np.full(14, 1.0)
    slow = control_samples(31, 30.0, 20.0, q, cap)
    per_step = np.abs(np.diff(np.interp(slow, np.arange(31), q[:, 0])))
    assert len(slow) >= 61 and per_step.max() <= 1.0 / 20.0 + 1e-9
    assert slow[0] == 0.0 and slow[-1] == 30.0


def _step_profile(close_at: int, travel_after_m: float, rise: float = 0.7, n: int = 40):
    """Palm poses (right hand) and (n, 12) closures: the fingers close over 5 samples ending at
    ``close_at``, then the palm moves ``travel_after_m`` in a straight line."""
    palm = np.tile(np.eye(4), (n, 1, 1))
    s = np.clip((np.arange(n) - close_at) / max(n - 1 - close_at, 1), 0.0, 1.0)
    palm[:, 0, 3] = travel_after_m * s
    c = np.clip((np.arange(n) - (close_at - 5)) / 5.0, 0.0, 1.0) * rise
    closures = np.zeros((n, 12))
    closures[:, :4] = c[:, None]
    return {"right": palm}, closures


def test_fingers_close_where_the_demo_closed_them_when_the_hand_then_moves_closed():
    from okami_expert.expert import closing_sample

    # a hook: closed at sample 15, then the palm pulls 12 cm → the fingers may close at sample 15
    assert closing_sample(*_step_profile(15, 0.12), ("right",)) == 15
    # a grasp: closed at the end of the reach, the palm still → the last sample, as before
    assert closing_sample(*_step_profile(39, 0.0), ("right",)) == 39
    # closed early but the hand barely moves afterwards (settling) → the last sample
    assert closing_sample(*_step_profile(15, 0.02), ("right",)) == 39
    # a flat hand that hardly closes (a push) → the last sample
    assert closing_sample(*_step_profile(15, 0.12, rise=0.2), ("right",)) == 39
    # the left hand's closures are columns 6–9
    palm, closures = _step_profile(15, 0.12)
    closures[:, 6:10], closures[:, :4] = closures[:, :4].copy(), 0.0
    assert closing_sample({"left": palm["right"]}, closures, ("left",)) == 15


def test_the_laptops_lid_is_found_hinged_where_it_is(plans, performed):
    """The plan's hand hooks the lid and swings it shut: the hinge fitted to its bearing point's arc lies
    on the laptop's true hinge axis; nothing in the salt and drawer demos is hinged."""
    from okami_expert.expert import demo_open_closures, plan_hinges

    plan = plans("laptop")
    hinges = plan_hinges(plan, demo_open_closures(plan))
    assert list(hinges) == ["laptop"]
    h = hinges["laptop"]
    scene = performed("laptop", 1, 0).scene
    pivot, axis = scene.task.hinge(scene.data)
    d = h.pivot_m - pivot
    assert np.linalg.norm(d - (d @ axis) * axis) < 0.03, d
    assert np.degrees(np.arccos(abs(h.axis @ axis))) < 5.0
    assert 80.0 < np.degrees(h.sweep_rad) < 125.0
    for task in ("salt", "drawer"):
        p = plans(task)
        assert plan_hinges(p, demo_open_closures(p)) == {}


@pytest.mark.slow
def test_okami_closes_the_laptop_from_the_lids_found_turn(plans):
    """Ground truth, a layout whose lid starts 5° further open than the demo's: OKAMI hooks it and swings it
    shut."""
    import okami_envs

    env = okami_envs.make_env("laptop", obs_type="state")
    expert = OkamiExpert(plans("laptop"), env, localisation="ground-truth")
    e = _episode(env, expert, seed=5003)
    env.close()
    assert e.outcome is Outcome.SUCCESS, (e.final_info["lid_angle_deg"], e.reason)


@pytest.mark.slow
def test_okami_puts_the_toy_in_the_basket_with_vision(plans):
    """Vision, the noise-0 toy demo: OKAMI takes the lying toy across its middle from its head camera's
    view of it, keeps hold of it while carrying it (the person's fingers loosen in the track), and drops it
    in the basket."""
    import okami_envs

    env = okami_envs.make_env("toy", obs_type="state")
    expert = OkamiExpert(plans("toy"), env, localisation="vision")
    e = _episode(env, expert, seed=5000)
    env.close()
    assert e.outcome is Outcome.SUCCESS, (e.final_info["toy_in_basket_share"], e.reason)


@pytest.mark.slow
def test_okami_puts_the_toy_in_the_basket_with_ground_truth(plans):
    """Ground truth, the noise-0 toy demo: the toy, turned from the demo's layout, is registered from where
    the demo camera stood relative to it, and the expert carries it as it does with vision (no check that
    a toy rolling in the closing hand stays upright)."""
    import okami_envs

    env = okami_envs.make_env("toy", obs_type="state")
    expert = OkamiExpert(plans("toy"), env, localisation="ground-truth")
    e = _episode(env, expert, seed=5001)
    env.close()
    assert e.outcome is Outcome.SUCCESS, (e.final_info["toy_in_basket_share"], e.reason)


def _toy_expert_at_first_step(plans, toy_env, **options) -> OkamiExpert:
    """An OKAMI expert (ground truth, the demo's arm only, ``options``) on the toy's layout 5000, ready to
    begin its first plan step (``_begin(0)``)."""
    expert = OkamiExpert(plans("toy"), toy_env, localisation="ground-truth", mirror=False, **options)
    toy_env.reset(seed=5000)
    expert.reset(5000)
    expert.q_cmd = expert._measured_q()
    return expert


def test_a_wrapping_reach_out_of_reach_turned_the_least_way_goes_the_other_way_across(plans, toy_env):
    """The toy's reach closes across its middle (square across it: ``across_skew_deg=0``). Where the arm
    cannot reach the end turned the least way (its miss stubbed), the step begins turned half a turn
    further (the fingers point the opposite way, still across the toy) and that is the toy's ``T_Δ`` from
    then on; where neither is in reach the episode's reason gives both misses."""
    from okami_expert.expert import UNREACHABLE_M, _Unreachable

    def begin(misses):
        expert = _toy_expert_at_first_step(plans, toy_env, across_skew_deg=0.0)
        if misses is not None:
            it = iter(misses)
            expert._end_miss = lambda ends, sides, q_starts: next(it)
        return expert, expert._begin(0)

    least, run = begin(None)
    (side,) = run.sides
    f_least = run.palm[side][-1][:3, 0]
    other, run_other = begin([UNREACHABLE_M + 0.05, 0.0])
    f_other = run_other.palm[side][-1][:3, 0]
    assert f_least[:2] @ f_other[:2] < -0.5 * np.linalg.norm(f_least[:2]) * np.linalg.norm(f_other[:2])
    R_least, R_other = least._deltas["toy"][:3, :3], other._deltas["toy"][:3, :3]
    assert abs(np.degrees(np.arccos(np.clip((np.trace(R_least.T @ R_other) - 1) / 2, -1, 1))) - 180.0) < 1.0
    with pytest.raises(_Unreachable, match=r"by 0\.150 m \(turned the other way across it: 0\.160 m\)"):
        begin([0.15, 0.16])


def test_orion_lets_go_of_what_it_holds_where_its_hand_is(plans):
    """ORION tracks nothing in the hand: a release whose hand starts closed is the demo's motion from where
    the hand is, not a registration of the plan's cloud of the held toy (the hand hides it: the episode
    used to stop there, "not visible")."""
    import okami_envs

    env = okami_envs.make_env("toy", obs_type="state")
    expert = OkamiExpert(plans("toy"), env, localisation="vision", method="orion")
    e = _episode(env, expert, seed=5000)
    env.close()
    assert e.outcome is not Outcome.POLICY_FAILED, e.reason
    assert expert.step_i == len(expert.plan.steps), e.reason  # every step ran


def test_a_hand_letting_go_of_the_toy_opens_gently_and_only_opens(plans):
    """While the hand lets go of the carried toy, its commanded closures fall by at most
    ``release_open_per_step`` a control step and no joint closes again (the demo's thumb bend rises as
    the person's hand opens); every other step is unchanged by the option."""
    import okami_envs
    from okami_envs import robot as gr1

    env = okami_envs.make_env("toy", obs_type="state")
    expert = OkamiExpert(
        plans("toy"), env, localisation="ground-truth", release_open_per_step=0.05, release_only_opens=True
    )
    hands: list[np.ndarray] = []

    def record(t, obs, a, info):
        if expert.run is not None and expert.run.open_per_step < 1.0:
            hands.append((expert.run.index, a[14:].copy()))

    rollout(env, expert, 5001, on_step=record)
    env.close()
    assert len(hands) > 5, "the hand let go of the toy"
    for (i0, h0), (i1, h1) in zip(hands, hands[1:], strict=False):
        if i0 == i1:
            step = h1 - h0
            assert np.all(step >= -0.05 - 1e-5) and np.all(step <= 1e-5), step
    right = gr1.HAND_CLOSURE_SLICES["right"]
    assert hands[0][1][right].mean() - hands[-1][1][right].mean() > 0.2, "it opened"


def test_a_hand_letting_go_first_opens_then_moves_on_with_release_opens_first(plans):
    """With ``release_opens_first``, the palm of a hand letting go of the carried toy holds its target while
    its fingers lag the demo's opening by more than ``RELEASE_LAG``; without it, the palm moves on while
    they still lag (the person's fingers open faster than the robot's gentle rate)."""
    import okami_envs
    from okami_expert.expert import RELEASE_LAG

    def lagging_moves(opens_first: bool) -> tuple[int, int]:
        env = okami_envs.make_env("toy", obs_type="state")
        expert = OkamiExpert(plans("toy"), env, localisation="ground-truth", release_opens_first=opens_first)
        last: dict[str, object] = {}
        counts = [0, 0]  # control steps lagging: the palm target held, the palm target moved

        def record(t, obs, a, info):
            r = expert.run
            if r is None or r.open_per_step >= 1.0:
                last.clear()
                return
            (side,) = r.sides
            k = min(r.k, len(r.q_posture) - 1)
            target = r.palm[side][k][:3, 3].copy()
            if last.get("run") is r and r.k < len(r.q_posture) - 1:
                lag = float(np.max(expert.hand_cmd - r.closures[last["k"]]))
                if lag > RELEASE_LAG:
                    counts[int(not np.allclose(target, last["target"]))] += 1
            last.update(run=r, k=k, target=target)

        rollout(env, expert, 5005, on_step=record)  # a layout whose grip lags the demo's opening for 5-6 steps
        env.close()
        return counts[0], counts[1]

    held, moved = lagging_moves(True)
    assert held > 3 and moved == 0, (held, moved)
    _, moved_without = lagging_moves(False)
    assert moved_without > 3, moved_without


def test_a_two_hand_step_moves_both_arms_at_once_each_with_its_own_object(plans, bagging_env):
    """Bagging: in the step where the person's left hand lifts the bag's handle while the right reaches over
    the chips, the robot's two palms move at once, each warped with its own object; in the right hand's
    steps after it the left hand stays closed on the handle (holding the mouth open)."""
    from okami_envs import robot as gr1

    plan = plans("bagging")
    both = next(i for i, s in enumerate(plan.steps) if s.arm_roles)
    expert = OkamiExpert(plan, bagging_env, localisation="ground-truth")
    palms: list[dict[str, np.ndarray]] = []
    anchors: set[str] = set()
    held: list[float] = []

    def record(t, obs, a, info):
        r = expert.run
        if r is None:
            return
        if r.index == both:
            palms.append({s: expert.kin.pose(f"{s}_palm")[:3, 3].copy() for s in ("left", "right")})
            anchors.add(r.anchor)
        elif both < r.index <= both + 2:
            held.append(float(a[14:][gr1.HAND_CLOSURE_SLICES["left"]][:4].mean()))

    rollout(bagging_env, expert, 12, on_step=record)
    assert anchors and all("bag" in x and "chips" in x for x in anchors), anchors
    for s in ("left", "right"):
        assert np.linalg.norm(palms[-1][s] - palms[0][s]) > 0.05, f"the {s} palm moves in the two-hand step"
    assert len(held) > 20 and min(held) > 0.4, "the left hand keeps holding while the right works"


def test_a_part_turns_about_the_localised_hinge_by_the_demos_turn_less_the_found_one(plans, bagging_env):
    """``_with_part``: the motion of Bagging's flap over its hold step, for a bag localised turned and moved
    (``T_Δ``) with its flap found turned 0.1 rad from the demo's: it starts at the identity, each pose fixes
    the localised hinge axis, a point's distance from that axis stays, and by the step's end it has turned
    the demo's remaining turn less the 0.1 rad it started ahead."""
    from okami_envs.geometry import rotation_about, yaw_matrix

    plan = plans("bagging")
    expert = OkamiExpert(plan, bagging_env, localisation="ground-truth", hinge_follows="part")
    h = expert.hinges["bag"]
    i = max(h.progress)  # the step that ends the swing
    n = len(h.progress[i])
    p0 = float(h.progress[i][0])
    T_delta = np.eye(4)
    T_delta[:3, :3], T_delta[:3, 3] = yaw_matrix(0.4), [0.05, -0.1, 0.0]
    expert._turns["bag"] = (0.1, 0.9, p0)
    M = expert._with_part(i, "bag", n, T_delta)
    assert M.shape == (n, 4, 4)
    np.testing.assert_allclose(M[0], np.eye(4), atol=1e-12)
    pivot = T_delta[:3, :3] @ h.pivot_m + T_delta[:3, 3]
    axis = T_delta[:3, :3] @ h.axis
    for on_axis in (pivot, pivot + 0.3 * axis):
        np.testing.assert_allclose(M[:, :3, :3] @ on_axis + M[:, :3, 3], np.tile(on_axis, (n, 1)), atol=1e-12)
    x = pivot + np.array([0.0, 0.0, 0.15])
    moved = M[:, :3, :3] @ x + M[:, :3, 3]
    r = np.linalg.norm(np.cross(moved - pivot, axis), axis=1)
    np.testing.assert_allclose(r, r[0], atol=1e-12)
    turn = h.sweep_rad * (1.0 - p0) - 0.1
    np.testing.assert_allclose(M[-1, :3, :3], rotation_about(axis, turn), atol=1e-12)


def test_a_palm_pulls_when_it_moves_against_the_way_it_faces():
    """``pulls``: a palm facing down that rises draws what it holds after it; one that descends pushes, and so
    does one sliding sideways a little more down than up."""
    from okami_expert.expert import pulls

    def path(dz_m: np.ndarray, dx_m: float = 0.0) -> np.ndarray:
        P = np.tile(np.eye(4), (len(dz_m), 1, 1))
        P[:, :3, 1] = [0.0, 0.0, -1.0]  # the palm normal, facing down
        P[:, 2, 3] = dz_m
        P[:, 0, 3] = np.linspace(0.0, dx_m, len(dz_m))
        return P

    assert pulls(path(np.linspace(0.0, 0.15, 20)))
    assert not pulls(path(np.linspace(0.15, 0.0, 20)))
    assert not pulls(path(np.array([0.0, 0.01, 0.0, -0.002]), dx_m=0.3))


def _hold_step_path_radii(plan, env, follows: str) -> tuple[np.ndarray, float]:
    """Bagging, ground truth, layout 12: the distance (m) of the left palm's planned path, over the step that
    swings the flap open, from the flap's hinge as localised, and the flap's widest angle then (degrees)."""
    expert = OkamiExpert(plan, env, localisation="ground-truth", hinge_follows=follows)
    h = expert.hinges["bag"]
    hold = max(h.progress)
    radii: list[np.ndarray] = []
    angles: list[float] = []

    def record(t, obs, a, info):
        r = expert.run
        if r is None or r.index != hold:
            return
        if not radii:
            T = expert._deltas["bag"]
            pivot, axis = T[:3, :3] @ h.pivot_m + T[:3, 3], T[:3, :3] @ h.axis
            v = r.palm["left"][:, :3, 3] - pivot
            radii.append(np.linalg.norm(v - np.outer(v @ axis, axis), axis=1))
        angles.append(float(info["flap_angle_deg"]))

    rollout(env, expert, 12, max_steps=200, on_step=record)
    assert radii and len(angles) > 20, "the hold step ran"
    return radii[0], max(angles)


def test_a_hand_holding_the_flap_goes_round_its_hinge_with_it(plans, bagging_env):
    """``hinge_follows="part"``: the left palm holding the flap's handle is sent round the localised hinge at
    the distance it holds the handle at (to 1 mm), and the flap swings open past 55°; the demo palm's
    path (``"demo"``, the person's hand, not the robot's, warped in from where the robot's is) strays
    from that circle by more than 1 cm (1.7 cm here)."""
    plan = plans("bagging")
    radii, widest = _hold_step_path_radii(plan, bagging_env, "part")
    assert np.ptp(radii) < 0.001 and widest > 55.0, (np.ptp(radii), widest)
    radii_demo, _ = _hold_step_path_radii(plan, bagging_env, "demo")
    assert np.ptp(radii_demo) > 0.01, np.ptp(radii_demo)
    with pytest.raises(ValueError, match="hinge_follows must be one of"):
        OkamiExpert(plan, bagging_env, localisation="ground-truth", hinge_follows="palm")


def test_role_steps_and_runs_played_together():
    from okami_expert.expert import _StepRun, _together, role_step
    from okami_expert.plan import ArmRole, PlanStep

    n = 4
    step = PlanStep(
        0,
        n - 1,
        "manipulation",
        "both",
        "bag",
        arm_roles={"left": ArmRole("manipulation", "bag"), "right": ArmRole("reach", "chips")},
    )
    cloud = {side: np.full((5, 3), k, dtype=np.float32) for k, side in enumerate(("left", "right"))}
    step.arrays = {"joints_T_world": np.zeros((n, 52, 4, 4)), "hand_keypoints": np.zeros((n, 2, 21, 3))}
    for side in ("left", "right"):
        step.arrays[f"{side}_target_cloud_start"] = step.arrays[f"{side}_target_cloud_end"] = cloud[side]
    view = role_step(step, "right")
    assert (view.segment_type, view.moving_arm, view.target_object, view.arm_roles) == ("reach", "right", "chips", {})
    np.testing.assert_array_equal(view.arrays["target_cloud_start"], cloud["right"])
    assert role_step(PlanStep(0, 1, "reach", "left", "bag"), "right").moving_arm == "left"

    def run(side, m, value):
        palm = {side: np.tile(np.eye(4), (m, 1, 1))}
        palm[side][:, 0, 3] = np.linspace(0, 1, m)
        return _StepRun(3, (side,), palm, np.full((m, 14), value), np.full((m, 12), value), side, "target")

    r = _together([run("right", 3, 1.0), run("left", 5, 2.0)])
    assert r.sides == ("right", "left") and len(r.q_posture) == 5 and r.index == 3
    np.testing.assert_allclose(r.palm["right"][:, 0, 3], np.linspace(0, 1, 5))  # stretched to the longer run
    assert np.all(r.q_posture[:, :7] == 1.0) and np.all(r.q_posture[:, 7:] == 2.0)
    assert np.all(r.closures[:, :6] == 1.0) and np.all(r.closures[:, 6:] == 2.0)


def test_a_hand_wrapping_a_bar_keeps_the_persons_angle_within_the_skew_of_square(plans, toy_env):
    """The toy's reach with ``across_skew_deg`` 0 and 15 on one layout: the fingers' end direction differs
    by the square turn less the skew (or by the whole turn where that is under 15°); a skew of 90° or a
    negative one is refused."""

    def fingers_deg(skew_deg):
        run = _toy_expert_at_first_step(plans, toy_env, across_skew_deg=skew_deg)._begin(0)
        (side,) = run.sides
        f = run.palm[side][-1][:3, 0]
        return float(np.degrees(np.arctan2(f[1], f[0])))

    square, skewed, kept = fingers_deg(0.0), fingers_deg(15.0), fingers_deg(89.0)
    turn = (square - kept + 180.0) % 360.0 - 180.0  # the demo's fingers turned square across the toy
    assert abs(turn) > 16.0, "this layout's toy needs a turn of more than the skew"
    assert abs(((square - skewed + 180.0) % 360.0 - 180.0) - np.copysign(15.0, turn)) < 0.5
    for bad in (90.0, -1.0):
        with pytest.raises(ValueError, match="across_skew_deg must be in"):
            OkamiExpert(plans("toy"), toy_env, localisation="ground-truth", across_skew_deg=bad)


def test_a_hand_wrapping_the_toy_closes_its_grips_fingers_together(plans, toy_env, monkeypatch):
    """The toy's reach with its index read at 0.74 of the person's (as demonstrator 3's track reads it), with
    ``level_grip`` off and on: off, the index stays short; on, the closed hand's four fingers close as far as
    the most closed one, no finger is ever less closed, and the frames before any finger is in a grip (closed
    at least ``GRIP_LEVEL_AT``) are the same."""
    import okami_expert.expert as expert_module
    from okami_envs import robot as gr1
    from okami_expert.hand_retarget import GRIP_LEVEL_AT, inspire_closures

    def index_short(kp, side, open_closures=None):
        c = inspire_closures(kp, side, open_closures)
        c[..., 3] *= 0.74
        return c

    monkeypatch.setattr(expert_module, "inspire_closures", index_short)

    def reach_closures(level):
        run = _toy_expert_at_first_step(plans, toy_env, level_grip=level)._begin(0)
        return run.closures[:, gr1.HAND_CLOSURE_SLICES[run.sides[0]]]

    off, on = reach_closures(False), reach_closures(True)
    assert off[-1, 3] < 0.8 and off[-1, :3].min() > 0.9, "the grip's index is short of its other fingers"
    np.testing.assert_allclose(on[-1, :4], off[-1, :4].max(), atol=1e-9)  # closed: one grip
    assert np.all(on[:, :4] >= off[:, :4] - 1e-9)  # a finger only ever closes further
    still_open = off[:, :4].max(axis=1) < GRIP_LEVEL_AT  # the hand on its way, no finger in a grip yet
    assert still_open.sum() > 10
    np.testing.assert_allclose(on[still_open], off[still_open], atol=1e-9)


def test_a_hand_closing_on_the_toy_brings_its_joints_onto_the_grip_together(plans, toy_env, monkeypatch):
    """The toy's reach (a hand wrapping it whole) played through the physics, the person's hand read as
    coming in half closed unevenly (demonstrator 2's over the chips: the little finger at 0.26, the thumb's
    rotation at 0), ``close_in_step`` on and off: on, every joint of the hand closing at the step's end
    reaches its grip on the same control step; off, each at the rate on its own, not together. The reach
    is marked as the moving hand's wrap."""
    import okami_expert.expert as expert_module
    from okami_envs import robot as gr1
    from okami_expert.hand_retarget import inspire_closures

    def uneven(kp, side, open_closures=None):
        return np.maximum(inspire_closures(kp, side, open_closures), [0.26, 0.0, 0.08, 0.06, 0.36, 0.0])

    monkeypatch.setattr(expert_module, "inspire_closures", uneven)

    def closing(in_step):
        expert = _toy_expert_at_first_step(plans, toy_env, close_in_step=in_step)
        obs, cmds = None, []
        while expert.step_i == 0:
            action = expert.act(obs)
            run = expert.run
            assert run is not None and run.wraps == run.sides
            cmds.append(action[14:][gr1.HAND_CLOSURE_SLICES[run.sides[0]]].astype(np.float64))
            obs, *_ = toy_env.step(action)
        c = np.array(cmds)
        moving = np.abs(c[-1] - c[-15]) > 0.05  # the joints still closing as the step ends
        arrive = np.array([int(np.argmax(np.abs(c[:, j] - c[-1, j]) < 1e-6)) for j in range(6)])
        return moving, arrive

    moving, arrive = closing(True)
    assert moving.sum() >= 3 and len(set(arrive[moving].tolist())) == 1, (moving, arrive)
    moving, arrive = closing(False)
    assert len(set(arrive[moving].tolist())) > 1, (moving, arrive)


def test_the_warp_advances_by_time_or_by_path_and_nothing_else(drawer_env, drawer_plan):
    assert OkamiExpert(drawer_plan, drawer_env, localisation="ground-truth", warp_by="path").warp_by == "path"
    with pytest.raises(ValueError, match="warp_by must be one of"):
        OkamiExpert(drawer_plan, drawer_env, localisation="ground-truth", warp_by="distance")


def test_the_option_checks_pass_values_in_range_and_name_the_field_otherwise():
    """The bounds that both ``OkamiExpert`` and ``okami-imitate`` apply: [0, 90) degrees of skew, (0, 1]
    closure per step; a value outside raises naming the field."""
    assert check_across_skew_deg(0) == 0.0 and check_across_skew_deg(89.9) == 89.9
    assert check_release_open_per_step(1) == 1.0 and check_release_open_per_step(0.04) == 0.04
    for bad in (-0.1, 90.0):
        with pytest.raises(ValueError, match="across_skew_deg must be in"):
            check_across_skew_deg(bad)
    for bad in (0.0, 1.01):
        with pytest.raises(ValueError, match="release_open_per_step must be in"):
            check_release_open_per_step(bad)
