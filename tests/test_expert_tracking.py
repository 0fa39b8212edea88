"""Lucas–Kanade keypoint tracking: speeds of a moving textured patch, static objects stay still,
points beside a moving occluder are dropped, re-seeded slots do not count as motion."""

from __future__ import annotations

import numpy as np

from okami_expert.tracking import LucasKanadeTracker, keypoint_speeds_m_s

H, W, T = 120, 160, 12
FX = 100.0
K = np.array([[FX, 0, (W - 1) / 2], [0, FX, (H - 1) / 2], [0, 0, 1.0]])


def _scene(patch_speed_px: float, occluder: bool = False):
    """A textured background with a static textured block (id 2), a textured patch (id 1) moving right
    by ``patch_speed_px`` per frame and, optionally, a dark 'person' bar (id 9) sweeping over the block."""
    rng = np.random.default_rng(0)
    bg = (rng.uniform(60, 200, (H, W, 3))).astype(np.uint8)
    bg = np.repeat(np.repeat(bg[::4, ::4], 4, 0), 4, 1)[:H, :W]
    tex = np.repeat(np.repeat(rng.uniform(0, 255, (8, 8, 3)), 4, 0), 4, 1).astype(np.uint8)  # 32×32 patch
    block = np.repeat(np.repeat(rng.uniform(0, 255, (6, 6, 3)), 4, 0), 4, 1).astype(np.uint8)  # 24×24
    rgb = np.zeros((T, H, W, 3), np.uint8)
    ids = np.zeros((T, H, W), np.int32)
    depth = np.full((T, H, W), 2.0, np.float32)
    for t in range(T):
        rgb[t] = bg
        rgb[t, 70:94, 110:134] = block
        ids[t, 70:94, 110:134] = 2
        depth[t, 70:94, 110:134] = 1.5
        x0 = int(round(20 + patch_speed_px * t))
        rgb[t, 30:62, x0 : x0 + 32] = tex
        ids[t, 30:62, x0 : x0 + 32] = 1
        depth[t, 30:62, x0 : x0 + 32] = 1.0
        if occluder:  # a bar sweeping down over the block's left half, in front of it
            y = 60 + 3 * t
            rgb[t, y : y + 10, 100:122] = (30 + 10 * (np.arange(22) % 3))[None, :, None]
            ids[t, y : y + 10, 100:122] = 9
            depth[t, y : y + 10, 100:122] = 0.8
    return rgb, ids, depth


def test_moving_patch_speed_and_static_block():
    rgb, ids, depth = _scene(patch_speed_px=2.0)
    objs = {"patch": 1, "block": 2}
    tr = LucasKanadeTracker(win_px=9).track(rgb, ids, objs, depth_m=depth)
    assert tr.valid()[:, tr.obj == 0].mean() > 0.8
    sp = keypoint_speeds_m_s(tr, depth, ids, objs, K, fps=30.0)
    expected = 2.0 * 1.0 / FX * 30.0  # px/frame · z / f · fps = 0.6 m/s
    np.testing.assert_allclose(np.median(sp[1:, 0]), expected, rtol=0.1)
    assert sp[1:, 1].max() < 0.05


def test_points_beside_a_moving_person_are_dropped_and_reseeding_is_not_motion():
    rgb, ids, depth = _scene(patch_speed_px=0.0, occluder=True)
    objs = {"patch": 1, "block": 2}
    # a person margin of half the LK window: no window straddles the bar, the block stands still
    tr = LucasKanadeTracker(win_px=9, reseed_below=0.9, occluder_px=5).track(rgb, ids, objs, depth_m=depth, movers=(9,))
    sp = keypoint_speeds_m_s(tr, depth, ids, objs, K, fps=30.0)
    assert sp[:, 1].max() < 0.05, sp[:, 1]
    # without the margin, LK windows straddling the bar are dragged along with it
    tr0 = LucasKanadeTracker(win_px=9, reseed_below=0.9, occluder_px=0).track(rgb, ids, objs, depth_m=depth)
    assert keypoint_speeds_m_s(tr0, depth, ids, objs, K, fps=30.0)[:, 1].max() > 0.1
    assert tr.born[1:, tr.obj == 1].any(), "the occluded block must have been re-seeded"
    # without the person margin LK drags points along with the bar
    u, v = tr.uv[..., 0], tr.uv[..., 1]
    ok = np.isfinite(u)
    on_bar = ok & (
        ids[
            np.arange(T)[:, None],
            np.clip(np.nan_to_num(v).round().astype(int), 0, H - 1),
            np.clip(np.nan_to_num(u).round().astype(int), 0, W - 1),
        ]
        == 9
    )
    assert not on_bar.any()
