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
