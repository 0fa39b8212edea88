"""Hinged parts: the hinge from a held hand's arc, and registering an object over its part's turn."""

from __future__ import annotations

import numpy as np

from okami_envs.geometry import rotation_about, yaw_matrix
from okami_expert.articulation import Hinge, fit_circle, fit_hinge, register_hinged

PIVOT_M = np.array([-0.15, 0.05, 1.02])
AXIS = np.array([0.0, 1.0, 0.0])


def _arc(start_deg: float, end_deg: float, n: int, radius_m: float = 0.2, noise_m: float = 0.0) -> np.ndarray:
    """(n, 3) points on a circle about the y axis through ``PIVOT_M`` (x–z plane), optionally jittered."""
    a = np.deg2rad(np.linspace(start_deg, end_deg, n))
    p = PIVOT_M + radius_m * np.stack([np.cos(a), np.zeros(n), np.sin(a)], axis=1)
    return p + np.random.default_rng(0).normal(0.0, noise_m, p.shape)


def test_fit_circle_recovers_an_exact_arc():
    centre, normal, radius, rms = fit_circle(_arc(10.0, 80.0, 30))
    np.testing.assert_allclose(centre, PIVOT_M, atol=1e-9)
    np.testing.assert_allclose(abs(normal @ AXIS), 1.0, atol=1e-9)
    assert abs(radius - 0.2) < 1e-9 and rms < 1e-9


def test_a_held_arc_is_a_hinge_and_a_straight_pull_is_not():
    pts = np.vstack([_arc(100.0, 100.0, 10), _arc(100.0, -3.0, 60, noise_m=0.003), _arc(-3.0, -3.0, 10)])
    held = np.r_[np.zeros(10, bool), np.ones(60, bool), np.zeros(10, bool)]
    h = fit_hinge(pts, held, [(1, 30), (2, 50)])  # a hold the planner cut into two steps
    assert h is not None and sorted(h.progress) == [1, 2]
    d = h.pivot_m - PIVOT_M
    assert np.linalg.norm(d - (d @ h.axis) * h.axis) < 0.01  # the pivot lies on the true axis
    assert np.degrees(np.arccos(abs(h.axis @ AXIS))) < 3.0
    assert abs(np.degrees(h.sweep_rad) - 103.0) < 4.0
    # the sweep is positive about the signed axis; progress is 0 until the hand holds, 1 at the end
    M = h.rotation(h.sweep_rad)
    np.testing.assert_allclose(M[:3, :3] @ (pts[10] - h.pivot_m) + h.pivot_m, pts[69], atol=0.02)
    prog = np.concatenate([h.progress[1], h.progress[2]])
    assert len(h.progress[1]) == 30 and np.all(prog[:10] == 0.0) and np.all(np.diff(prog) >= 0.0)
    assert prog[-1] == 1.0 and 0.0 < prog[29] < 1.0
    np.testing.assert_array_equal(h.step_progress(0, 5), 0.0)
    np.testing.assert_array_equal(h.step_progress(3, 5), 1.0)
    line = PIVOT_M + np.linspace(0.0, 0.2, 40)[:, None] * np.array([1.0, 0.0, 0.0])
    assert fit_hinge(line, np.ones(40, bool), [(0, 40)]) is None  # a drawer's pull
    assert fit_hinge(_arc(40.0, 50.0, 40), np.ones(40, bool), [(0, 40)]) is None  # too small a turn
    assert fit_hinge(pts, np.zeros(len(pts), bool), [(0, len(pts))]) is None  # never held


def _laptop(lid_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """A laptop-like cloud (base slab's top and front, lid plate at ``lid_deg`` from closed, hinge at
    ``PIVOT_M`` along y): (static, moving) points, 1 cm spacing."""
    u, v = np.meshgrid(np.arange(0.0, 0.18, 0.01), np.arange(-0.14, 0.14, 0.01))
    top = np.stack([PIVOT_M[0] + u.ravel(), PIVOT_M[1] + v.ravel(), np.full(u.size, PIVOT_M[2])], axis=1)
    h, w = np.meshgrid(np.arange(-0.02, 0.0, 0.005), np.arange(-0.14, 0.14, 0.01))
    front = np.stack([np.full(h.size, PIVOT_M[0] + 0.18), PIVOT_M[1] + w.ravel(), PIVOT_M[2] + h.ravel()], axis=1)
    lid_closed = top + np.array([0.0, 0.0, 0.01])
    R = rotation_about(-AXIS, np.deg2rad(lid_deg))  # opening turns the lid up about the hinge
    lid = (lid_closed - PIVOT_M) @ R.T + PIVOT_M
    return np.vstack([top[u.ravel() > 0.1], front]), lid


def test_register_hinged_finds_the_pose_and_the_lids_turn():
    static, moving = _laptop(100.0)
    hinge = Hinge(PIVOT_M, AXIS, np.deg2rad(100.0), {1: np.linspace(0.0, 1.0, 5)})  # closing turns +
    T_true = np.eye(4)
    T_true[:3, :3] = yaw_matrix(np.deg2rad(15.0))
    T_true[:3, 3] = [0.08, -0.05, 0.0]
    T_true[:3, 3] += PIVOT_M - T_true[:3, :3] @ PIVOT_M
    s_test, m_test = _laptop(110.0)  # opened 10° further: turned by -10° about the closing axis
    test = np.vstack([s_test, m_test]) @ T_true[:3, :3].T + T_true[:3, 3]
    T, turn, fit = register_hinged(static, moving, test, hinge)
    assert abs(np.degrees(turn) + 10.0) <= 2.5, np.degrees(turn)
    corner = PIVOT_M + np.array([0.18, 0.14, 0.0])
    assert np.linalg.norm(T[:3, :3] @ corner + T[:3, 3] - (T_true[:3, :3] @ corner + T_true[:3, 3])) < 0.015
    assert fit > 0.9


def _grid(origin, u, v, nu: int, nv: int, step_m: float = 0.008) -> np.ndarray:
    """Points on the rectangle ``origin + a·u + b·v`` (a, b in [0, n·step)), ``step_m`` apart."""
    a, b = np.meshgrid(np.arange(nu) * step_m, np.arange(nv) * step_m)
    return np.asarray(origin) + a.ravel()[:, None] * np.asarray(u) + b.ravel()[:, None] * np.asarray(v)


def test_register_hinged_takes_a_closed_box_seen_on_no_common_face_by_its_footprint():
    """A shopping bag (20 × 26 × 15 cm on the table, z = 1) whose flap is hinged along its back wall's top
    edge: the demo camera saw two walls and a strip of the flap, the head camera the flap and the front
    wall. ICP laid one view's walls over the other's faces degrees to a quarter-turn off; the footprints
    agree, and the pose is theirs."""
    ex, ey, ez = np.eye(3)
    back, front, left = 0.10, -0.10, -0.13
    walls = np.vstack(
        [
            _grid([back, left, 1.0], ey, ez, 33, 19),  # the back wall (x = +0.10)
            _grid([front, left, 1.0], ex, ez, 25, 19),  # the right wall (y = -0.13)
        ]
    )
    flap = _grid([front, left, 1.15], ex, ey, 25, 33)
    hinge = Hinge(np.array([back, 0.0, 1.15]), ey, np.deg2rad(80.0), {1: np.linspace(0.0, 1.0, 5)})
    static, moving = walls, flap[flap[:, 1] < left + 0.03]  # the demo camera sees the flap's near strip only
    T_true = np.eye(4)
    T_true[:3, :3] = yaw_matrix(np.deg2rad(10.0))
    T_true[:3, 3] = [0.04, 0.05, 0.0]
    handle = np.vstack(
        [_grid([-0.03, y, 1.15], ex, ez, 2, 9) for y in (-0.06, 0.05)] + [_grid([-0.03, -0.06, 1.22], ex, ey, 2, 15)]
    )
    head_view = np.vstack([flap, _grid([front, left, 1.0], ey, ez, 33, 19), handle])  # flap, front wall, handle
    test = head_view @ T_true[:3, :3].T + T_true[:3, 3]
    T, turn, _ = register_hinged(static, moving, test, hinge, around_yaw=np.deg2rad(22.0))  # a last fit 12° off
    # modulo a half-turn: an oblong footprint cannot tell one (ICP's choice of the two stands)
    yaw_err = np.angle(np.exp(2j * (np.arctan2(T[1, 0], T[0, 0]) - np.deg2rad(10.0)))) / 2
    assert abs(yaw_err) < np.deg2rad(1.0), np.degrees(yaw_err)
    assert abs(turn) < np.deg2rad(5.0)
    centre = np.array([0.0, 0.0, 1.15])  # the middle of the mouth, which a half-turn leaves in place
    assert np.linalg.norm(T[:3, :3] @ centre + T[:3, 3] - (T_true[:3, :3] @ centre + T_true[:3, 3])) < 0.01
