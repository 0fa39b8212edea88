"""Human hand → Inspire hand: the 21 MANO keypoints of one hand mapped onto the Inspire hand's 6 DoF
(closures in [0, 1], 0 open: pinky, ring, middle, index, thumb_bend, thumb_rot), frame by frame, so the
human's grasp timing carries over.

Finger flexion is read from keypoint angles: for each finger the sum of the bends at its three joints
(successive bone vectors, wrist → base → … → tip, compared in the hand's flexion plane so that the
splay of an open hand does not count), scaled so that a wrapping power grasp (≈ 2.5 rad) reads 1.
The constants are calibrated on the demonstrator's hand model (open, flat, power, pinch, fist). The thumb's bend is
the sum of its two distal bends;
its rotation is the opposition angle of the thumb's metacarpal out of the palm plane, towards the
palm. Also: the hand frame (fingers, palm normal, lateral) and palm centre from the keypoints, in the
convention of :mod:`okami_expert.kinematics` (the robot's ``{side}_palm`` frame).
"""

from __future__ import annotations

import numpy as np

from okami_envs import geometry
from okami_envs.human import skeleton

K = {n: i for i, n in enumerate(skeleton.MANO_KEYPOINTS)}
FINGERS_INSPIRE_ORDER: tuple[str, ...] = ("pinky", "ring", "middle", "index")
FLEX_CLOSED_RAD: float = 2.5
"""Summed in-plane finger bend read as fully closed (a power grasp around a 4–5 cm bottle reads ≈ 2.5 rad)."""
THUMB_FLEX_CLOSED_RAD: float = 1.2
"""Summed distal thumb bend read as 1; a power grasp's thumb (≈ 0.6 rad) reads 0.5, the bend the Inspire
thumb has when it wraps a bottle."""
THUMB_OPPOSITION_OPEN_RAD, THUMB_OPPOSITION_CLOSED_RAD = 0.05, 0.45
"""Opposition of the thumb's metacarpal out of the palm plane: flat hand ≈ 0.1 rad, power grasp ≈ 0.47."""


def _bend(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle (rad) between bone vectors a and b, (..., 3)."""
    na, nb = np.linalg.norm(a, axis=-1), np.linalg.norm(b, axis=-1)
    c = np.sum(a * b, axis=-1) / np.maximum(na * nb, 1e-12)
    return np.arccos(np.clip(c, -1.0, 1.0))


def hand_frame(kp: np.ndarray, side: str) -> tuple[np.ndarray, np.ndarray]:
    """(…, 3, 3) ``R_world_hand`` (columns: fingers, palm normal, lateral) and (…, 3) palm centre (the
    mean of the wrist and the four finger bases) from (…, 21, 3) keypoints of the ``side`` hand."""
    w = kp[..., K["wrist"], :]
    bases = kp[..., [K["index_1"], K["middle_1"], K["ring_1"], K["pinky_1"]], :]
    f = kp[..., K["middle_1"], :] - w
    f = f / np.linalg.norm(f, axis=-1, keepdims=True)
    R = geometry.hand_frame(f, geometry.palm_normal(f, kp[..., K["index_1"], :] - kp[..., K["pinky_1"], :], side))
    centre = (w + bases.sum(axis=-2)) / 5.0
    return R, centre


OPEN_PERCENTILE: float = 5.0
"""A demo's open hand: each closure's 5th percentile over the demo (its most open frames)."""

MAX_OPEN_CLOSURE: float = 0.6
"""The most a demo's open hand may read and be taken as open: a hand that never opens (it holds something
all along, ≥ 0.8) must not be calibrated to read open."""


def open_hand_closures(kp: np.ndarray, side: str) -> np.ndarray:
    """(6,) what the ``side`` hand reads when open in a demo, from all its (T, 21, 3) keypoints: each
    closure's :data:`OPEN_PERCENTILE` percentile, capped at :data:`MAX_OPEN_CLOSURE`. Reconstructed
    hands rarely read 0 when open: a relaxed SMPL-H hand reads 0.51 on average (a T-pose), which would
    look like a hand holding something."""
    c = inspire_closures(kp.reshape(-1, 21, 3), side)
    return np.minimum(np.percentile(c, OPEN_PERCENTILE, axis=0), MAX_OPEN_CLOSURE)


def inspire_closures(kp: np.ndarray, side: str, open_closures: np.ndarray | None = None) -> np.ndarray:
    """(…, 6) Inspire closures in [0, 1] from (…, 21, 3) keypoints of the ``side`` hand; with
    ``open_closures`` (6,) (:func:`open_hand_closures`) rescaled so that the demo's open hand reads 0."""
    if open_closures is not None:
        o = np.asarray(open_closures, dtype=np.float64)
        return np.clip((inspire_closures(kp, side) - o) / (1.0 - o), 0.0, 1.0)
    w = kp[..., K["wrist"], :]
    R, _ = hand_frame(kp, side)
    f_ax, n_ax = R[..., 0], R[..., 1]
    out = []
    for finger in FINGERS_INSPIRE_ORDER:
        p = [w] + [kp[..., K[f"{finger}_{k}"], :] for k in ("1", "2", "3", "tip")]
        # each bone's angle in the flexion plane (fingers axis, palm normal): the splay of an open hand drops out
        phi = [
            np.arctan2(np.sum((p[i + 1] - p[i]) * n_ax, axis=-1), np.sum((p[i + 1] - p[i]) * f_ax, axis=-1))
            for i in range(4)
        ]
        flex = sum(np.angle(np.exp(1j * (phi[i + 1] - phi[i]))) for i in range(3))
        out.append(np.clip(flex / FLEX_CLOSED_RAD, 0.0, 1.0))
    t = [kp[..., K[f"thumb_{k}"], :] for k in ("1", "2", "3", "tip")]
    tb = [t[1] - t[0], t[2] - t[1], t[3] - t[2]]
    out.append(np.clip((_bend(tb[0], tb[1]) + _bend(tb[1], tb[2])) / THUMB_FLEX_CLOSED_RAD, 0.0, 1.0))
    n = n_ax
    meta = tb[0] / np.linalg.norm(tb[0], axis=-1, keepdims=True)
    opposition = np.arcsin(
        np.clip(np.sum(meta * n, axis=-1), -1.0, 1.0)
    )  # out of the palm plane, towards the palm side
    out.append(
        np.clip(
            (opposition - THUMB_OPPOSITION_OPEN_RAD) / (THUMB_OPPOSITION_CLOSED_RAD - THUMB_OPPOSITION_OPEN_RAD),
            0.0,
            1.0,
        )
    )
    return np.stack(out, axis=-1)


THUMB_WRAP_BEND_MAX: float = 0.5
"""The furthest the Inspire thumb bends while its fingers wrap (:func:`opposed_thumb`): the power grasp's
bend (:data:`THUMB_FLEX_CLOSED_RAD`)."""


THUMB_BEND_RULES: tuple[str, ...] = ("held", "swing", "read")
"""How :func:`opposed_thumb` sets the thumb's bend while the fingers wrap: ``"held"`` (the default) r · the
median reading over the wrapped frames, capped at the most (the grip's own bend, not one frame's);
``"swing"`` r · the most (:data:`THUMB_WRAP_BEND_MAX`); ``"read"`` the demo's reading, capped at the most."""


def opposed_thumb(closures: np.ndarray, bend: str = "held") -> np.ndarray:
    """(…, 6) Inspire closures with the thumb opposing the fingers as they wrap: its rotation at least r = 2·m − 0.5
    (m: the four fingers' mean closure, so fully opposed from m = 0.75) and, once the fingers close past a
    quarter, its bend set by the rule ``bend`` (:data:`THUMB_BEND_RULES`; the default r · the wrapped stretch's
    median reading, at most :data:`THUMB_WRAP_BEND_MAX`). The thumb's rotation is read from its metacarpal's
    short rise out of the palm plane, which a reconstruction's finger noise and a demo's own open-hand scale
    shrink (a person's grasp of a lying toy read 0.6 with the fingers at 0.9): an Inspire thumb that bends
    before it has swung round curls under the palm and squeezes a light object out of the grasp instead of
    holding it against the fingers. A noisy track's thumb bend jumps frame to frame (a grasp of the toy read 0
    at the frame the hand closed on, then 0.69, 0.54, 1.0), and a straight thumb let the toy drop mid-carry:
    ``"held"`` reads it over the whole wrapped stretch (the frames of ``closures``' leading axis), ``"swing"``
    not at all. For a hand that wraps an object whole: a hand hooking a lid's edge with the thumb swung round
    closed 44 laptops of 50, 48 without."""
    if bend not in THUMB_BEND_RULES:
        raise ValueError(f"bend must be one of {THUMB_BEND_RULES}, got {bend!r}")
    c = np.array(closures, dtype=np.float64, copy=True)
    m = c[..., :4].mean(axis=-1)
    want_rot = np.clip(2.0 * m - 0.5, 0.0, 1.0)
    wrapped = want_rot > 0.0
    if bend == "swing":
        c[..., 4] = np.where(wrapped, THUMB_WRAP_BEND_MAX * want_rot, c[..., 4])
    elif bend == "read":
        c[..., 4] = np.where(wrapped, np.minimum(c[..., 4], THUMB_WRAP_BEND_MAX), c[..., 4])
    elif np.any(wrapped):  # held: one level for the stretch, as the grip is one grip
        level = min(float(np.median(c[..., 4][wrapped])), THUMB_WRAP_BEND_MAX)
        c[..., 4] = np.where(wrapped, level * want_rot, c[..., 4])
    c[..., 5] = np.maximum(c[..., 5], want_rot)
    return c


GRIP_LEVEL_AT: float = 0.5
"""A finger of a hand wrapping an object whole that is closed this far (0–1) is part of the grip
(:func:`level_grip`)."""


def level_grip(closures: np.ndarray, at: float = GRIP_LEVEL_AT) -> np.ndarray:
    """(…, 6) Inspire closures of a hand wrapping an object whole, each of the four fingers closed at least
    ``at`` raised to the most closed finger of that frame: one grip. A person's fingers stop where the object
    stops them, and a reconstruction reads one of them further open than the others (demonstrator 3's index
    at 0.74 with the other three at 1.0 around a toy); the Inspire's position-controlled fingers squeeze by
    how far short of their command the object holds them, so that index pinched the toy against the thumb
    too lightly to carry it. Fingers less closed than ``at`` (not in the grip) and the thumb are kept."""
    c = np.array(closures, dtype=np.float64, copy=True)
    fingers = c[..., :4]
    top = fingers.max(axis=-1, keepdims=True)
    c[..., :4] = np.where(fingers >= at, top, fingers)
    return c


def in_step_closing(step: np.ndarray, cmd: np.ndarray, want: np.ndarray, max_close: float) -> np.ndarray:
    """(k,) one control step's change of a hand's closures (``step``, each joint rate-limited on its own to
    ``max_close``), with the joints still closing towards ``want`` from the command ``cmd`` moved in step
    instead: each the same share of its remaining way, the farthest at ``max_close``, so that the fingers
    and the thumb reach the grip together. Limited joint by joint, a hand keeps the uneven half-closed shape
    the person's hand came in with until the nearest joints arrive: a reach over a lying bag that came in
    with the little finger at 0.26 and the thumb's rotation at 0 closed little finger first and thumb last,
    and the bag stayed at the fingertips and slipped out as the carry began. Joints already there or
    opening keep ``step``."""
    step = np.asarray(step, dtype=np.float64)
    gap = np.maximum(np.asarray(want, dtype=np.float64) - np.asarray(cmd, dtype=np.float64), 0.0)
    far = float(gap.max(initial=0.0))
    if far <= max_close:
        return step
    return np.where(gap > 0.0, max_close * gap / far, step)


def only_opening(closures: np.ndarray, start: np.ndarray) -> np.ndarray:
    """(n, k) closures of a hand letting go, from the hand's command ``start`` (k,): each joint's running
    minimum, so none closes again on the way. A person's thumb bend rises as their hand opens (a track's
    toy release read it 0.29, then 0.51); copied, the Inspire thumb pushed the pinched toy and flung it
    off the basket."""
    c = np.asarray(closures, dtype=np.float64)
    return np.minimum.accumulate(np.vstack([np.asarray(start, dtype=np.float64)[None], c]), axis=0)[1:]
