"""Localisation: registration recovers a known translation + yaw; an axisymmetric object seen from two
viewpoints is found by its axis, unturned; the ground-truth localiser returns the identity on the demo's
own layout and the layout change on another, also for an object turned far from the demo's pose."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from okami_envs.geometry import yaw_matrix
from okami_expert.localization import GroundTruthLocaliser
from okami_expert.planner import Planner
from okami_expert.registration import (
    crest_centre,
    face_yaw,
    footprint_centre,
    footprint_register,
    least_turn_across,
    least_turn_order,
    long_axis,
    pick_least_turn,
    register,
    register_yaw,
    vertical_axis,
)


def test_register_yaw_recovers_a_rigid_motion():
    rng = np.random.default_rng(0)
    # an L-shaped object (no symmetry): two boxes of points
    a = rng.uniform([0, 0, 0], [0.12, 0.03, 0.05], (600, 3))
    b = rng.uniform([0, 0.03, 0], [0.03, 0.10, 0.05], (400, 3))
    src = np.vstack([a, b]) + [0.1, -0.2, 1.0]
    R, t = yaw_matrix(np.deg2rad(25.0)), np.array([0.04, 0.03, 0.0])
    tgt = src @ R.T + t
    T, fit = register_yaw(src, tgt)
    assert fit > 0.95
    np.testing.assert_allclose(src @ T[:3, :3].T + T[:3, 3], tgt, atol=0.004)


def test_a_large_cloud_ranks_its_yaw_hypotheses_on_a_subsample_and_refits_only_the_best(monkeypatch):
    """A source of more than ``HYPOTHESIS_MAX_POINTS`` points: all 12 hypotheses are fitted on a subsample of
    ``HYPOTHESIS_RANK_POINTS``, only ``HYPOTHESES_REFINED`` on the whole cloud (from their own starts), and
    the pose is the full search's; a smaller cloud, or a search near a previous estimate, has every
    hypothesis fitted on all its points."""
    from okami_expert import registration

    rng = np.random.default_rng(1)
    a = rng.uniform([0, 0, 0], [0.12, 0.03, 0.05], (1200, 3))
    b = rng.uniform([0, 0.03, 0], [0.03, 0.10, 0.05], (800, 3))
    src = np.vstack([a, b]) + [0.1, -0.2, 1.0]
    R, t = yaw_matrix(np.deg2rad(-140.0)), np.array([0.04, 0.03, 0.0])
    tgt = src @ R.T + t
    sizes: list[int] = []
    icp = registration.icp_yaw

    def counted(source_m, *args, **kwargs):
        sizes.append(len(source_m))
        return icp(source_m, *args, **kwargs)

    monkeypatch.setattr(registration, "icp_yaw", counted)
    T, fit = register_yaw(src, tgt)
    assert fit > 0.95
    np.testing.assert_allclose(src @ T[:3, :3].T + T[:3, 3], tgt, atol=0.004)
    assert sizes.count(registration.HYPOTHESIS_RANK_POINTS) == 12
    assert sizes.count(len(src)) == registration.HYPOTHESES_REFINED
    with monkeypatch.context() as m:  # the full search, every hypothesis on every point, picks the same pose
        m.setattr(registration, "HYPOTHESIS_MAX_POINTS", 10**9)
        T_full, fit_full = register_yaw(src, tgt)
    np.testing.assert_array_equal(T, T_full)
    assert fit == fit_full
    sizes.clear()
    register_yaw(src[:900], tgt[:900])
    assert sizes == [900] * 12
    sizes.clear()  # near a previous estimate: its 5 close hypotheses, each on every point
    register_yaw(src, tgt, around_yaw=float(np.deg2rad(-135.0)))
    assert sizes == [len(src)] * 5


def test_open3d_runs_on_one_thread_inside_single_threaded_and_as_before_after():
    """``single_threaded`` sets every loaded OpenMP runtime (open3d's among them) to one thread while
    inside, and gives back the thread counts it found."""
    from threadpoolctl import threadpool_info, threadpool_limits

    from okami_expert.registration import single_threaded

    with threadpool_limits(limits=2, user_api="openmp"):
        before = [i["num_threads"] for i in threadpool_info() if i["user_api"] == "openmp"]
        assert before and set(before) == {2}
        with single_threaded():
            assert {i["num_threads"] for i in threadpool_info() if i["user_api"] == "openmp"} == {1}
        assert [i["num_threads"] for i in threadpool_info() if i["user_api"] == "openmp"] == before


def test_the_ranking_puts_first_the_candidate_the_least_turn_rule_picks():
    """``least_turn_order`` lists each candidate once, best first by the rule written out here (the score
    less ``YAW_PENALTY`` per half-turn from the preferred yaw; within ``SCORE_TIE`` of the best, the least
    turn first; then the rest by that score), and ``pick_least_turn`` picks its first, on random candidate
    sets with near-ties."""
    from okami_expert.registration import SCORE_TIE, YAW_PENALTY

    rng = np.random.default_rng(2)
    for _ in range(200):
        n = int(rng.integers(1, 12))
        cands = [
            (float(rng.choice([0.9, 0.91, 0.5]) + rng.normal(0, 0.01)), _yaw_T(float(rng.uniform(-np.pi, np.pi))))
            for _ in range(n)
        ]
        prefer = float(rng.uniform(-np.pi, np.pi))
        turn = [abs(np.angle(np.exp(1j * (np.arctan2(T[1, 0], T[0, 0]) - prefer)))) for _, T in cands]
        adj = [sc - YAW_PENALTY * tn / np.pi for (sc, _), tn in zip(cands, turn, strict=True)]
        tied = [i for i in range(n) if adj[i] >= max(adj) - SCORE_TIE]
        order = least_turn_order(cands, prefer)
        assert sorted(order) == list(range(n))
        assert order[: len(tied)] == sorted(tied, key=lambda i: turn[i])
        rest = order[len(tied) :]
        assert all(adj[a] >= adj[b] for a, b in zip(rest, rest[1:], strict=False))
        T, score = pick_least_turn(cands, prefer)
        assert cands[order[0]][1] is T and cands[order[0]][0] == score


def _yaw_T(yaw_rad: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = yaw_matrix(yaw_rad)
    return T


def _seen_from(points: np.ndarray, normals: np.ndarray, eye: np.ndarray) -> np.ndarray:
    return points[np.sum(normals * (eye - points), axis=1) > 0]


def _cylinder(centre_xy, radius_m: float, height_m: float, eye: np.ndarray, step_m: float = 0.004) -> np.ndarray:
    """The surface points of an upright cylinder on the table (z = 1) that face ``eye``."""
    a = np.arange(0.0, 2 * np.pi, step_m / radius_m)
    z = np.arange(1.0, 1.0 + height_m, step_m)
    A, Z = np.meshgrid(a, z)
    n = np.stack([np.cos(A.ravel()), np.sin(A.ravel()), np.zeros(A.size)], axis=1)
    side = np.column_stack([centre_xy[0] + radius_m * n[:, 0], centre_xy[1] + radius_m * n[:, 1], Z.ravel()])
    return _seen_from(side, n, eye)


def _box(centre_xy, size_m, yaw_rad: float, eye: np.ndarray, step_m: float = 0.006, top: bool = False) -> np.ndarray:
    """The points of a box's four side faces (on the table, z = 1) — and its top, with ``top`` — that face ``eye``."""
    sx, sy, sz = size_m
    pts, nrm = [], []
    if top:
        X, Y = np.meshgrid(np.arange(-sx / 2, sx / 2, step_m), np.arange(-sy / 2, sy / 2, step_m))
        pts.append(np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, 1.0 + sz)]))
        nrm.append(np.tile([0.0, 0.0, 1.0], (X.size, 1)))
    for axis, sign in ((0, 1), (0, -1), (1, 1), (1, -1)):
        u = np.arange(-(sy if axis == 0 else sx) / 2, (sy if axis == 0 else sx) / 2, step_m)
        z = np.arange(0.0, sz, step_m)
        U, Z = np.meshgrid(u, z)
        p = np.zeros((U.size, 3))
        p[:, axis] = sign * (sx if axis == 0 else sy) / 2
        p[:, 1 - axis] = U.ravel()
        p[:, 2] = 1.0 + Z.ravel()
        n = np.zeros_like(p)
        n[:, axis] = sign
        pts.append(p)
        nrm.append(n)
    R = yaw_matrix(yaw_rad)
    P, N = np.vstack(pts) @ R.T, np.vstack(nrm) @ R.T
    P[:, :2] += centre_xy
    return _seen_from(P, N, eye)


def _pillow(centre_xy, yaw_rad: float, eye: np.ndarray, half_m=(0.065, 0.028, 0.0225), step_m: float = 0.004):
    """The points facing ``eye`` of the upper half of a flat ellipsoid (a snack bag) lying on the table (z = 1)."""
    a, b, c = half_m
    U, V = np.meshgrid(np.arange(0, 2 * np.pi, step_m / b), np.arange(0, np.pi / 2, step_m / c))
    u, v = U.ravel(), V.ravel()
    p = np.column_stack([a * np.cos(u) * np.cos(v), b * np.sin(u) * np.cos(v), c * np.sin(v)])
    R = yaw_matrix(yaw_rad)
    P, N = p @ R.T + [centre_xy[0], centre_xy[1], 1.0 + c], (p / np.array(half_m) ** 2) @ R.T
    return _seen_from(P, N, eye)


def test_a_flat_object_seen_from_two_viewpoints_is_not_tilted_off_its_cloud():
    """A low, flat object seen obliquely in the demo and from above now: a 6-DoF fit tilts it, and dropping
    that tilt about the world origin used to carry the cloud 20–30 cm off with no point matched; the
    translation + yaw fit lands on it."""
    demo_eye, head_eye = np.array([0.35, -0.9, 1.35]), np.array([0.1, 0.0, 1.6])
    demo = _pillow((-0.25, -0.28), 1.2, demo_eye)
    centre = np.array([-0.25, -0.28, 1.0225])
    for turn_rad, shift in ((-0.4, (-0.05, 0.04)), (0.0, (0.0, 0.0))):
        test = _pillow((-0.25 + shift[0], -0.28 + shift[1]), 1.2 + turn_rad, head_eye)
        T, fit, symmetric = register(demo, test, source_eye_m=demo_eye, target_eye_m=head_eye)
        assert not symmetric
        assert fit > 0.9
        np.testing.assert_allclose(T[:3, :3] @ centre + T[:3, 3], centre + [shift[0], shift[1], 0.0], atol=0.01)


def test_an_axisymmetric_object_is_found_by_its_axis_without_a_turn():
    demo_eye, head_eye = np.array([-0.45, 0.0, 1.05]), np.array([0.0, 0.0, 1.6])
    demo = _cylinder((-0.25, -0.2), 0.022, 0.12, demo_eye)
    test = _cylinder((-0.2, -0.1), 0.022, 0.12, head_eye)  # moved 5 cm and 10 cm, seen from another side
    np.testing.assert_allclose(vertical_axis(demo), (-0.25, -0.2), atol=0.002)
    T, fit, symmetric = register(demo, test)
    assert symmetric
    np.testing.assert_allclose(T[:3, :3], np.eye(3))
    np.testing.assert_allclose(T[:2, 3], (0.05, 0.1), atol=0.003)
    # a box has faces, not an axis: registered with its yaw
    assert vertical_axis(_box((-0.2, 0.0), (0.3, 0.22, 0.18), 0.2, demo_eye)) is None
    assert vertical_axis(_box((-0.2, 0.0), (0.06, 0.04, 0.1), 0.5, head_eye)) is None


def test_a_box_seen_on_different_faces_gets_its_yaw_from_its_faces():
    """Two cameras that share only the top and one side of a box: the yaw comes from the faces' directions (every
    visible face tells it modulo 90°), the translation from fitting the faces' planes."""
    demo_eye, head_eye = np.array([-0.5, -1.3, 1.5]), np.array([-0.9, 0.1, 1.6])
    size = (0.22, 0.30, 0.18)
    demo = _box((-0.1, -0.05), size, np.pi + 0.10, demo_eye, top=True)
    assert abs(np.angle(np.exp(4j * (face_yaw(demo) - (np.pi + 0.10))))) < np.deg2rad(2.0)
    assert face_yaw(_cylinder((-0.25, -0.2), 0.04, 0.12, demo_eye)) is None
    for turn_deg, shift in ((12.0, (0.03, 0.08)), (-17.0, (-0.04, -0.06))):
        test = _box((-0.1 + shift[0], -0.05 + shift[1]), size, np.pi + 0.10 + np.deg2rad(turn_deg), head_eye, top=True)
        T, _, symmetric = register(demo, test, source_eye_m=demo_eye, target_eye_m=head_eye)
        assert not symmetric
        err = np.arctan2(T[1, 0], T[0, 0]) - np.deg2rad(turn_deg)
        assert abs(np.angle(np.exp(2j * err))) / 2 < np.deg2rad(1.5)  # a plain box looks the same turned by 180°
        centre = np.array([-0.1, -0.05, 1.09])
        np.testing.assert_allclose(
            T[:3, :3] @ centre + T[:3, 3], centre + [shift[0], shift[1], 0.0], atol=0.012
        )  # ~1 cm: the shared faces leave it


def test_a_closed_box_seen_on_no_common_face_takes_its_pose_from_its_footprint():
    """A closed box (a shopping bag, 26 × 20 × 15 cm) seen from the side shows two walls; seen from above, its
    top and one wall: no face in common, and ICP superposed the walls on the top a quarter-turn off. Both
    views show the whole footprint, which gives the yaw (modulo a half-turn: the least turn) and the
    translation; the height from the tops both cameras see."""
    demo_eye, head_eye = np.array([0.2, -1.3, 1.0]), np.array([-0.75, 0.0, 1.6])
    size = (0.20, 0.26, 0.15)
    demo = _box((-0.22, 0.04), size, np.pi + 0.05, demo_eye)  # walls only: the camera is below the top's plane
    for turn_deg, shift in ((10.0, (0.04, 0.05)), (-20.0, (-0.05, -0.03))):
        test = _box((-0.22 + shift[0], 0.04 + shift[1]), size, np.pi + 0.05 + np.deg2rad(turn_deg), head_eye, top=True)
        T, _, symmetric = register(demo, test, source_eye_m=demo_eye, target_eye_m=head_eye)
        assert not symmetric
        err = np.angle(np.exp(1j * (np.arctan2(T[1, 0], T[0, 0]) - np.deg2rad(turn_deg))))
        assert abs(err) < np.deg2rad(1.5)
        centre = np.array([-0.22, 0.04, 1.075])
        np.testing.assert_allclose(T[:3, :3] @ centre + T[:3, 3], centre + [shift[0], shift[1], 0.0], atol=0.008)
    # no footprint pose for a square footprint (a quarter-turn looks the same) or for two different outlines
    square = _box((-0.2, 0.0), (0.2, 0.2, 0.1), 0.0, head_eye, top=True)
    assert footprint_register(square, _box((-0.2, 0.0), (0.2, 0.2, 0.1), 0.3, head_eye, top=True)) is None
    assert footprint_register(demo, _box((-0.22, 0.04), (0.20, 0.30, 0.15), np.pi, head_eye, top=True)) is None


def test_a_cloud_whose_top_overhangs_its_arc_has_no_vertical_axis():
    """A chip bag's curved flank fits an arc of a wide circle; its top reaches centimetres past that circle,
    which no surface of revolution's top does (a bottle's cap, a bowl's rim lie within its radius)."""
    eye = np.array([0.2, -1.3, 1.3])
    side = _cylinder((-0.25, -0.2), 0.09, 0.04, eye)
    assert vertical_axis(side) is not None
    rng = np.random.default_rng(0)
    r, a = 0.09 * np.sqrt(rng.uniform(0, 1, 800)), rng.uniform(0, 2 * np.pi, 800)
    lid = np.column_stack([-0.25 + r * np.cos(a), -0.2 + r * np.sin(a), np.full(800, 1.04)])
    assert vertical_axis(np.vstack([side, lid])) is not None  # a lid within the radius: still an axis
    beyond = lid.copy()
    beyond[:, :2] = (-0.25, -0.2) + (lid[:, :2] - (-0.25, -0.2)) * 1.35  # a top reaching 3 cm past the flank's arc
    assert vertical_axis(np.vstack([side, beyond])) is None


def test_ground_truth_localiser_on_the_demo_layout_and_another(record_demo, drawer_env):
    plan = Planner().plan_file(record_demo("drawer", 1, 0))
    e = drawer_env.unwrapped
    loc = GroundTruthLocaliser(e, plan.demo["K"], plan.demo["T_world_camera"], plan.demo["image_size_px"])
    cloud = (
        plan.steps[0].arrays["target_static_start"].astype(np.float64)
    )  # the cabinet without its drawer, as the expert uses it
    assert (
        0.5 * len(plan.steps[0].arrays["target_cloud_start"])
        < len(cloud)
        < len(plan.steps[0].arrays["target_cloud_start"])
    )
    drawer_env.reset(seed=0)  # the demo was recorded on seed 0's layout
    D = loc.delta("cabinet", cloud)
    assert np.linalg.norm(D[:3, 3]) < 0.01 and abs(np.arctan2(D[1, 0], D[0, 0])) < np.deg2rad(3)
    T0 = e.object_pose("cabinet")
    drawer_env.reset(seed=5)
    D = loc.delta("cabinet", cloud)
    truth = e.object_pose("cabinet") @ np.linalg.inv(T0)
    p = T0[:3, 3]
    assert np.linalg.norm((D[:3, :3] @ p + D[:3, 3]) - (truth[:3, :3] @ p + truth[:3, 3])) < 0.015


def test_ground_truth_localiser_with_a_drawer_opened_differently(record_demo, drawer_env):
    """The static part of the cabinet registered to a view whose drawer stands at another opening: the
    true pose fits the whole view less well than a cabinet turned 90° fits its mutually seen half, so
    the localiser must judge whole clouds (these layouts' pushes were once lost to a 76° turn)."""
    plan = Planner().plan_file(record_demo("drawer", 1, 0))
    e = drawer_env.unwrapped
    loc = GroundTruthLocaliser(e, plan.demo["K"], plan.demo["T_world_camera"], plan.demo["image_size_px"])
    cloud = plan.steps[1].arrays["target_static_start"].astype(np.float64)
    drawer_env.reset(seed=0)
    T0 = e.object_pose("cabinet")
    p = T0[:3, 3]
    for seed in (8, 11, 24, 34):
        drawer_env.reset(seed=seed)
        for open_m in (e.task.drawer_open_m(e.data), 0.09):
            e.task.set_drawer_open_m(e.data, open_m)
            mujoco.mj_forward(e.model, e.data)
            D = loc.delta("cabinet", cloud)
            truth = e.object_pose("cabinet") @ np.linalg.inv(T0)
            miss = np.linalg.norm((D[:3, :3] @ p + D[:3, 3]) - (truth[:3, :3] @ p + truth[:3, 3]))
            yaw_err = abs(np.angle(np.exp(1j * (np.arctan2(D[1, 0], D[0, 0]) - np.arctan2(truth[1, 0], truth[0, 0])))))
            assert miss < 0.015 and yaw_err < np.deg2rad(8), (seed, open_m, miss, np.degrees(yaw_err))


def test_ground_truth_localiser_finds_a_lying_toy_turned_far_from_the_demo(plans, toy_env):
    """A toy lying on its belly, turned 40–85° from the demo's layout: seen from the demo camera's own
    pose it shows its other flank, which its end-for-end flip fits better than its true pose (the old
    localiser's yaw was 150° off on these layouts); seen from where the demo camera stood relative to it
    under each hypothesis, the true motion fits."""
    from okami_expert.expert import localisation_cloud

    plan = plans("toy")
    e = toy_env.unwrapped
    step = next(s for s in plan.steps if s.target_object == "toy")
    cloud = localisation_cloud(step, "target")
    toy_env.reset(seed=0)
    T0 = e.object_pose("toy")
    p = T0[:3, 3]
    turned = 0
    for seed in (2, 3, 4, 5):
        toy_env.reset(seed=seed)
        truth = e.object_pose("toy") @ np.linalg.inv(T0)
        true_yaw = np.arctan2(truth[1, 0], truth[0, 0])
        turned += abs(true_yaw) > np.deg2rad(40)
        loc = GroundTruthLocaliser(e, plan.demo["K"], plan.demo["T_world_camera"], plan.demo["image_size_px"])
        D = loc.delta("toy", cloud)
        miss = np.linalg.norm((D[:3, :3] @ p + D[:3, 3]) - (truth[:3, :3] @ p + truth[:3, 3]))
        yaw_err = abs(np.angle(np.exp(1j * (np.arctan2(D[1, 0], D[0, 0]) - true_yaw))))
        assert miss < 0.01 and yaw_err < np.deg2rad(5), (seed, miss, np.degrees(yaw_err))
    assert turned == 4  # the layouts do turn it far


def test_vision_localises_among_clutter_within_two_centimetres(cluttered_envs, plans):
    """Vision (RGB-D + the robot's model) against the simulator's truth, on a layout with 4 distractors."""
    from okami_expert.expert import localisation_cloud
    from okami_expert.localization import make_localiser

    env = cluttered_envs["salt"]
    plan = plans("salt")
    step = plan.steps[0]
    cloud = localisation_cloud(step, "target").astype(np.float64)
    env.reset(seed=0)
    T_demo = env.object_pose(step.target_object)
    loc = make_localiser("vision", env, plan)
    for seed in (21, 22):
        env.reset(seed=seed)
        D = loc.delta(step.target_object, cloud)
        loc._last.clear()
        truth = env.object_pose(step.target_object) @ np.linalg.inv(T_demo)
        o = T_demo[:3, 3]
        assert np.linalg.norm(D[:3, :3] @ o + D[:3, 3] - (truth[:3, :3] @ o + truth[:3, 3])) < 0.02, seed


def test_a_plan_without_appearances_cannot_localise_by_vision(plans, drawer_env):
    import copy

    from okami_expert.localization import make_localiser
    from okami_expert.plan import PlanError

    plan = copy.deepcopy(plans("drawer"))
    for o in plan.objects.values():
        o.pop("appearance", None)
    with pytest.raises(PlanError, match="appearance"):
        make_localiser("vision", drawer_env.unwrapped, plan)
    make_localiser("oracle-masks", drawer_env.unwrapped, plan)  # the other modes need none
    with pytest.raises(ValueError, match="localisation must be one of"):
        make_localiser("camera", drawer_env.unwrapped, plan)


def test_a_hand_wrapping_a_bar_turns_the_least_that_puts_its_fingers_across_it():
    """A bar along x turned 160° and moved: fingers pointing along y (across it in the demo) need no turn
    (a half-turn of the bar changes nothing for them), fingers at 50° need −40°, and the bar's footprint
    middle goes onto the turned bar's. A round blob has no long axis."""
    rng = np.random.default_rng(4)
    bar = rng.uniform([-0.07, -0.025, 0.0], [0.07, 0.025, 0.05], (600, 3)) + [-0.25, -0.2, 1.0]
    c = bar.mean(axis=0)
    turned = (bar - c) @ yaw_matrix(np.deg2rad(160.0)).T + c + [0.02, 0.04, 0.0]
    yaw_axis, length = long_axis(bar)
    assert abs(np.sin(yaw_axis)) < 0.05 and 0.11 < length < 0.14
    T, turn = least_turn_across(bar, turned, np.deg2rad(90.0))
    assert abs(np.degrees(turn) + 20.0) < 3.0  # the bar's axis is at −20° (mod 180°): fingers to 70°
    _, turn50 = least_turn_across(bar, turned, np.deg2rad(50.0))
    assert abs(np.degrees(turn50) - 20.0) < 3.0  # 50° + 20° = 70°, across the axis
    mid = footprint_centre(bar, yaw_axis)
    np.testing.assert_allclose(mid[:2], [-0.25, -0.2], atol=0.005)
    np.testing.assert_allclose(T[:3, :3] @ mid + T[:3, 3], footprint_centre(turned, long_axis(turned)[0]), atol=1e-9)
    blob = rng.uniform([-0.03, -0.03, 0.0], [0.03, 0.03, 0.05], (400, 3))
    assert long_axis(blob) is None and least_turn_across(bar, blob, 0.0) is None


def test_a_skew_keeps_the_persons_angle_within_it_of_square_and_turns_only_to_it_beyond():
    """With ``skew_rad``, the hand turns only as far as brings its fingers within that angle of square
    across the bar: fingers 20° short of square turn 5° with a 15° skew and not at all with 25°; the other
    way round turns 145°, not 160°; a negative skew is refused, whatever the clouds."""
    rng = np.random.default_rng(4)
    bar = rng.uniform([-0.07, -0.025, 0.0], [0.07, 0.025, 0.05], (600, 3)) + [-0.25, -0.2, 1.0]
    c = bar.mean(axis=0)
    turned = (bar - c) @ yaw_matrix(np.deg2rad(160.0)).T + c + [0.02, 0.04, 0.0]
    fingers = np.deg2rad(90.0)
    for skew_deg, want_deg in ((15.0, -5.0), (25.0, 0.0)):
        T, turn = least_turn_across(bar, turned, fingers, skew_rad=np.deg2rad(skew_deg))
        assert abs(np.degrees(turn) - want_deg) < 3.0
        np.testing.assert_allclose(T[:3, :3], yaw_matrix(turn), atol=1e-12)
        mid = footprint_centre(bar, long_axis(bar)[0])
        np.testing.assert_allclose(
            T[:3, :3] @ mid + T[:3, 3], footprint_centre(turned, long_axis(turned)[0]), atol=1e-9
        )  # the bar's middle still goes onto the turned bar's
    _, other = least_turn_across(bar, turned, fingers, half_turn=True, skew_rad=np.deg2rad(15.0))
    assert abs(np.degrees(other) - 145.0) < 3.0
    with pytest.raises(ValueError, match="skew_rad must be >= 0"):
        least_turn_across(bar, turned, fingers, skew_rad=-0.1)
    blob = rng.uniform([-0.03, -0.03, 0.0], [0.03, 0.03, 0.05], (400, 3))
    with pytest.raises(ValueError, match="skew_rad must be >= 0"):  # refused before the clouds are looked at
        least_turn_across(bar, blob, fingers, skew_rad=-0.1)


def test_the_other_turn_across_a_bar_is_half_a_turn_further_the_other_way_and_keeps_its_middle():
    """The half-turn alternative (tried where the least turn is out of reach): −20° becomes +160°, +20°
    becomes −160°, so the fingers point the opposite way, still across the bar, and the footprint middle
    still goes onto the turned bar's."""
    rng = np.random.default_rng(4)
    bar = rng.uniform([-0.07, -0.025, 0.0], [0.07, 0.025, 0.05], (600, 3)) + [-0.25, -0.2, 1.0]
    c = bar.mean(axis=0)
    turned = (bar - c) @ yaw_matrix(np.deg2rad(160.0)).T + c + [0.02, 0.04, 0.0]
    for fingers_deg, least_deg in ((90.0, -20.0), (50.0, 20.0)):
        T, turn = least_turn_across(bar, turned, np.deg2rad(fingers_deg), half_turn=True)
        assert abs(np.degrees(turn) - (least_deg - np.copysign(180.0, least_deg))) < 3.0
        np.testing.assert_allclose(T[:3, :3], yaw_matrix(turn), atol=1e-12)
        fingers_now = np.deg2rad(fingers_deg) + turn
        axis_now = long_axis(turned)[0]
        assert abs(np.cos(fingers_now - axis_now)) < 0.05  # across the bar's axis
        mid = footprint_centre(bar, long_axis(bar)[0])
        np.testing.assert_allclose(T[:3, :3] @ mid + T[:3, 3], footprint_centre(turned, axis_now), atol=1e-9)


def test_footprint_centre_of_a_one_sided_view_is_its_extents_middle_not_its_centroid():
    """A 5 cm wide box's top seen whole plus its near side face seen three times as densely: the centroid
    leans 1.9 cm towards the near side, the footprint's middle under 7 mm."""
    rng = np.random.default_rng(7)
    top = np.c_[rng.uniform(-0.06, 0.06, 300), rng.uniform(-0.025, 0.025, 300), np.full(300, 0.05)]
    side = np.c_[rng.uniform(-0.06, 0.06, 900), np.full(900, -0.025), rng.uniform(0.0, 0.05, 900)]
    cloud = np.vstack([top, side]) + [0.3, -0.1, 1.0]
    assert abs(cloud.mean(axis=0)[1] + 0.1) > 0.015
    np.testing.assert_allclose(footprint_centre(cloud, 0.0)[:2], [0.3, -0.1], atol=0.007)


def test_footprint_centre_stands_at_the_top_whichever_flank_the_camera_sees():
    """A 5 cm tall box lying on a table seen with its top whole and a little or a lot of one flank: the
    mean heights of the two views are 1.3 cm apart, the footprint centre's height is the top in both
    (a camera above sees an object's top from anywhere, so the height change between two views of it
    is not the camera's move)."""
    rng = np.random.default_rng(8)
    top = np.c_[rng.uniform(-0.06, 0.06, 300), rng.uniform(-0.025, 0.025, 300), np.full(300, 0.05)]

    def flank(n: int, y: float) -> np.ndarray:
        return np.c_[rng.uniform(-0.06, 0.06, n), np.full(n, y), rng.uniform(0.0, 0.05, n)]

    near = np.vstack([top, flank(900, -0.025)]) + [0.3, -0.1, 1.0]
    far = np.vstack([top, flank(60, 0.025)]) + [0.3, -0.1, 1.0]
    assert abs(near[:, 2].mean() - far[:, 2].mean()) > 0.01
    for cloud in (near, far):
        assert abs(footprint_centre(cloud, 0.0)[2] - 1.05) < 0.001


def _pillow_seen_from(cam_m: np.ndarray, yaw_rad: float, n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """A 11 × 6.2 × 4.5 cm pillow (an ellipsoid's upper half) lying on a table at yaw ``yaw_rad``, as a
    camera at ``cam_m`` sees it: the points facing the camera, denser where the surface faces it squarely
    (as pixels are). Returns the cloud and the pillow's centre (world, m)."""
    rng = np.random.default_rng(11)
    u = rng.normal(size=(60000, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    u = u[u[:, 2] > 0]
    semi = np.array([0.055, 0.031, 0.0225])
    normal = u / semi
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    R = yaw_matrix(yaw_rad)
    centre = np.array([0.3, -0.1, 1.0])
    P = (u * semi) @ R.T + centre
    view = cam_m - P
    facing = np.einsum("ij,ij->i", normal @ R.T, view / np.linalg.norm(view, axis=1, keepdims=True))
    seen = rng.uniform(size=len(P)) < facing  # back faces (facing < 0) never
    return P[seen][:n], centre


@pytest.mark.parametrize("yaw_deg", [0.0, 35.0, -60.0])
def test_crest_centre_is_a_pillows_middle_however_one_sidedly_it_is_seen(yaw_deg: float):
    """A lying pillow seen from above one flank and towards one end: its footprint's extent leans 7 mm
    towards the camera across the pillow and 4.5 mm along it, its crest's vertex under 1.5 mm from the
    middle both ways, at the same height."""
    yaw = np.deg2rad(yaw_deg)
    cloud, centre = _pillow_seen_from(np.array([0.3, -0.1, 1.0]) + yaw_matrix(yaw) @ [0.25, -0.4, 0.45], yaw)
    across = np.array([-np.sin(yaw), np.cos(yaw), 0.0])
    along = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    extent, crest = footprint_centre(cloud, yaw), crest_centre(cloud, yaw)
    assert abs((extent - centre) @ across) > 0.005 and abs((extent - centre) @ along) > 0.003
    assert abs((crest - centre) @ across) < 0.0015 and abs((crest - centre) @ along) < 0.0015
    assert crest[2] == extent[2]


def test_crest_centre_of_a_lying_bar_moves_only_across_it():
    """A lying cylinder's top is straight along its axis (no crest there; its fit's u² coefficient is
    near 0): along the bar the footprint's extent stands, however unevenly its length is seen; across
    it, the crest is its axis."""
    rng = np.random.default_rng(5)
    t = rng.uniform(-0.3 * np.pi, np.pi, 600)
    x = np.concatenate([rng.uniform(-0.06, 0.0, 450), rng.uniform(0.0, 0.06, 150)])  # one end seen more
    bar = np.c_[x, 0.02 * np.cos(t), 0.02 + 0.02 * np.sin(t)] + [0.3, -0.1, 1.0]
    extent, crest = footprint_centre(bar, 0.0), crest_centre(bar, 0.0)
    assert crest[0] == extent[0] and abs(crest[1] + 0.1) < 0.0015


def test_crest_centre_of_a_flat_top_or_a_lumpy_one_is_the_footprints_middle():
    """A box's flat top and its flank fit no rounded crest (2.8 mm RMS and more): the footprint's middle
    stays, as it does for too few points and for a top that is not rounded at all."""
    rng = np.random.default_rng(7)
    top = np.c_[rng.uniform(-0.06, 0.06, 300), rng.uniform(-0.025, 0.025, 300), np.full(300, 0.05)]
    side = np.c_[rng.uniform(-0.06, 0.06, 900), np.full(900, -0.025), rng.uniform(0.0, 0.05, 900)]
    for cloud in (np.vstack([top, side]), np.vstack([top, side[:60]]), top, top[:5]):
        cloud = cloud + [0.3, -0.1, 1.0]
        np.testing.assert_array_equal(crest_centre(cloud, 0.0), footprint_centre(cloud, 0.0))
