"""Temporal segmentation of a demo: speed signals → PELT changepoints (ruptures) → keyframes.

PELT proposes changepoints on the normalised speed signals (hands from the motion track, objects from
tracked keypoints). A changepoint of a piecewise-constant fit lands somewhere on the flank of a
speed bump, so each is then *snapped* to the nearest rest point of the hand speed within a window:
the onset of a movement after a rest (the new step starts when the hand starts moving, the pause
belongs to the step before), or else a speed valley inside a movement (where one stroke ends and the
next begins). Frames are 0-based; a keyframe ``k`` is the first frame of a new segment.
"""

from __future__ import annotations

import numpy as np
import ruptures as rpt
from scipy.ndimage import median_filter
from scipy.signal import find_peaks, savgol_filter

REST_M_S: float = 0.03
"""Below this a hand counts as at rest."""


def smooth_signal(x: np.ndarray, fps: float, window_s: float = 0.2) -> np.ndarray:
    """A 3-frame median (spikes) then Savitzky–Golay (order 2) along time of a (T,) or (T, D) signal, clipped at 0."""
    T = x.shape[0]
    x = median_filter(x, size=(3,) + (1,) * (x.ndim - 1), mode="nearest")
    w = min(int(round(window_s * fps)) | 1, T if T % 2 else T - 1)
    if w > 2:
        x = savgol_filter(x, w, 2, axis=0, mode="interp")
    return np.maximum(x, 0.0)


def pelt_changepoints(signal: np.ndarray, min_size: int, penalty: float) -> list[int]:
    """PELT (ruptures, l2 cost) changepoints of a (T, D) signal: the first frame of each new segment."""
    if signal.ndim == 1:
        signal = signal[:, None]
    T = signal.shape[0]
    if T < 2 * min_size:
        return []
    bkps = rpt.Pelt(model="l2", min_size=min_size, jump=1).fit(signal).predict(pen=penalty)
    return [int(b) for b in bkps if 0 < b < T]


def normalise(signals: np.ndarray, floor: float) -> np.ndarray:
    """Scale each column of a (T, D) signal by its 98th percentile (at least ``floor``), so PELT weighs hands
    and objects alike."""
    scale = np.maximum(np.percentile(signals, 98, axis=0), floor)
    return signals / scale


def movement_onsets(speed: np.ndarray, rest_m_s: float = REST_M_S, min_rest: int = 1) -> list[int]:
    """Frames where a movement starts after at least ``min_rest`` frames below ``rest_m_s`` (one: a pause
    between two strokes that touches rest for a single frame is still a pause; with two it was neither
    an onset nor, being below rest, a valley, and the boundary was lost): the first
    frame of the rise that crosses it (found by walking back from the crossing while the speed still
    falls, down to a tenth of ``rest_m_s``), so a smooth human start is not detected late."""
    moving = speed > rest_m_s
    out = []
    run = 0
    for t in range(len(speed)):
        if not moving[t]:
            run += 1
            continue
        if run >= min_rest and t > 0:
            k = t
            while k - 1 > t - run and speed[k - 1] < speed[k] and speed[k - 1] > 0.1 * rest_m_s:
                k -= 1
            out.append(k)
        run = 0
    return out


def speed_valleys(speed: np.ndarray, rest_m_s: float = REST_M_S, prominence_m_s: float = 0.05) -> list[int]:
    """Local minima of ``speed`` inside movements (above ``rest_m_s``: a dip to rest is an onset): one stroke
    ends, the next begins."""
    idx, _ = find_peaks(-speed, prominence=prominence_m_s)
    return [int(t) for t in idx if rest_m_s <= speed[t] < 0.5 * speed[max(0, t - 15) : t + 16].max()]


def snap(candidates: list[int], onsets: list[int], valleys: list[int], window: int) -> list[int]:
    """Move each candidate to the nearest onset within ``window`` frames, else the nearest valley; drop
    it when there is neither (a changepoint in mid-stroke, where a hand speeds up or an object starts
    moving under a moving hand, is no boundary between two strokes)."""
    out = set()
    for c in candidates:
        near_on = [o for o in onsets if abs(o - c) <= window]
        near_va = [v for v in valleys if abs(v - c) <= window]
        if near_on:
            out.add(min(near_on, key=lambda o: abs(o - c)))
        elif near_va:
            out.add(min(near_va, key=lambda v: abs(v - c)))
    return sorted(out)
