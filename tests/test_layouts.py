"""Layout randomisation: over 200 seeded layouts per task (50 in the fast tier) every task object is seen
by the head camera and every point a hand must reach (grasp, pour or push point) is reachable by IK for
the hand that reaches it (the salt pour by the arm carrying the bottle)."""

from __future__ import annotations

import numpy as np
import pytest

from okami_envs import ik
from okami_envs.tasks import TASKS

N_LAYOUTS = 200
FAST_LAYOUTS = 50
"""The fast tier's layouts per task; all :data:`N_LAYOUTS` run with ``-m slow``."""
MIN_PIXELS = 150  # at 224×224


@pytest.mark.parametrize(
    ("task", "n_layouts"),
    [(t, FAST_LAYOUTS) for t in TASKS] + [pytest.param(t, N_LAYOUTS, marks=pytest.mark.slow) for t in TASKS],
)
def test_layouts_visible_and_reachable(envs, task, n_layouts):
    env = envs[task]
    min_pixels = {n: np.inf for n in env.task.object_names}
    worst_ik = 0.0
    xy = {n: [] for n in env.task.object_names}
    for seed in range(n_layouts):
        env.reset(seed=seed)
        seg = env.render_camera(rgb=False, segmentation=True)["segmentation"]
        for n in env.task.object_names:
            px = int(np.count_nonzero(seg == env.instance_names.index(n)))
            min_pixels[n] = min(min_pixels[n], px)
            xy[n].append(env.object_pose(n)[:2, 3])
        points = env.task.interaction_points(env.model, env.data)
        sides = env.task.interaction_sides(points)
        for name, p in points.items():
            side = sides[name]
            res = ik.solve_points_ik(env.model, env.data, side, {ik.KNUCKLE_SITES[side]: p}, iters=100)
            worst_ik = max(worst_ik, res.err_m)
            assert res.err_m < 0.01, f"seed {seed}: {name} at {p.round(3)} unreachable ({res.err_m:.3f} m)"
    for n, px in min_pixels.items():
        assert px > MIN_PIXELS, f"{n}: only {px} pixels in some layout"
    # the layouts really are spread out: ≥ 8 cm in x and ≥ 12 cm in y for every object
    for n, pts in xy.items():
        pts = np.array(pts)
        assert np.ptp(pts[:, 0]) > 0.08 and np.ptp(pts[:, 1]) > 0.12, (n, np.ptp(pts, axis=0))


class _Cornered:
    """Two objects: the first anywhere in a 30 cm strip, the second in a 10 cm square at one end of it, so
    that the first often stands where the second has no room."""

    def placements(self):
        from okami_envs.tasks.base import Placement

        return {
            "first": Placement((0.0, 0.3), (0.0, 0.0), (0.0, 0.0), 0.05),
            "second": Placement((0.0, 0.1), (0.0, 0.0), (0.0, 0.0), 0.05),
        }


def test_a_layout_with_no_room_for_a_later_object_is_drawn_afresh():
    from okami_envs import layout

    stuck = 0
    for seed in range(40):
        rng = np.random.default_rng(seed)
        (_, p1, _), (_, p2, _) = layout.sample_layout(_Cornered(), [], rng, 0.8)
        assert abs(p1[0] - p2[0]) > 0.1 + layout.CLEARANCE_M and p1[2] == p2[2] == 0.8
        # the same draws, one layout only: where the first stood with room to spare it is the same layout
        ref = np.random.default_rng(seed)
        first_xy, _ = _Cornered().placements()["first"].sample(ref)
        if first_xy[0] > 0.1 + 0.1 + layout.CLEARANCE_M:
            assert np.allclose(p1[:2], first_xy)
        else:
            stuck += not np.allclose(p1[:2], first_xy)
    assert stuck > 0  # some seeds did need a fresh layout


def test_toy_seed_588_has_a_layout(envs):
    env = envs["toy"]
    env.reset(seed=588)  # raised before: the toy took the basket's room
    xy = {n: env.data.xpos[env.model.body(n).id][:2] for n in ("toy", "basket")}
    p = env.task.placements()
    assert np.linalg.norm(xy["toy"] - xy["basket"]) > p["toy"].radius_m + p["basket"].radius_m
