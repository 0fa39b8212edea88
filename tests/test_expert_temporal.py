"""Speed signals → keyframes: PELT finds regime changes, onsets are found at the start of a smooth
rise (not at the threshold crossing), valleys between strokes, and snapping drops mid-stroke cuts."""

from __future__ import annotations

import numpy as np

from okami_envs.geometry import min_jerk
from okami_expert import temporal


def _strokes(*spec):
    """Speed profile of min-jerk strokes and rests: ('rest', n) or ('move', n, distance_m)."""
    out = []
    for s in spec:
        if s[0] == "rest":
            out += [0.0] * s[1]
        else:
            n, dist = s[1], s[2]
            pos = np.array([min_jerk(k / n) for k in range(n + 1)]) * dist
            out += list(np.diff(pos) * 30.0)
    return np.array(out)


def test_pelt_finds_a_step_change():
    x = np.r_[np.zeros(40), np.ones(40), np.zeros(40)][:, None] + np.random.default_rng(0).normal(0, 0.05, (120, 1))
    cps = temporal.pelt_changepoints(x, min_size=5, penalty=1.0)
    assert len(cps) == 2 and abs(cps[0] - 40) <= 1 and abs(cps[1] - 80) <= 1


def test_onset_is_the_start_of_the_rise():
    v = _strokes(("rest", 20), ("move", 30, 0.2), ("rest", 20))
    onsets = temporal.movement_onsets(v, rest_m_s=0.03)
    assert len(onsets) == 1 and 19 <= onsets[0] <= 21, onsets


def test_valley_between_two_strokes_and_snap_drops_mid_stroke_cuts():
    v = _strokes(("rest", 10), ("move", 30, 0.25), ("move", 30, 0.25), ("rest", 10))
    v = np.maximum(v, 0.04)  # the hand never quite stops between the strokes
    valleys = temporal.speed_valleys(v, rest_m_s=0.03)
    assert len(valleys) == 1 and abs(valleys[0] - 40) <= 1
    onsets = temporal.movement_onsets(v, rest_m_s=0.03)
    cuts = temporal.snap([36, 55, 68], onsets, valleys, window=8)
    assert cuts == [valleys[0]]  # 36 snaps to the valley; 55 and 68 are mid-stroke and dropped


def test_normalise_weighs_columns_alike():
    x = np.stack([np.linspace(0, 10, 50), np.linspace(0, 0.1, 50)], axis=1)
    n = temporal.normalise(x, floor=0.01)
    assert np.allclose(n.max(axis=0), n.max(axis=0)[0], rtol=0.05)
