"""Where the robot's palm goes relative to the human's: the offset between a human palm and the
Inspire's for a wrapping hand, and grasp placement — the object's centre where the Inspire holds it
firmly, wherever the person held it. Hand frames are (fingers, palm normal, lateral), metres."""

from __future__ import annotations

import numpy as np

from okami_envs.geometry import horizontal_unit
from okami_expert.hand_retarget import FINGERS_INSPIRE_ORDER, K, hand_frame, inspire_closures
from okami_expert.kinematics import CLOSURE_GRID
from okami_expert.registration import vertical_axis

HUMAN_TO_ROBOT_PALM_M = np.array([-0.019, 0.002, 0.0])
"""Where the robot's palm centre goes for a closed (wrapping) hand, in the human's hand frame (fingers,
normal, lateral) from the human's palm centre. The person holds a bottle ≈ 2 cm along the fingers from
the palm centre and ≈ r + 1.3 cm out of it; the Inspire hand holds it firmly only close to its palm
(tuned by placing the bottle on a grid around the palm frame, closing the hand and lifting: it holds
the bottle at ≈ 0.5 cm along the fingers and r + 0.8 cm out, and tips it over from further out). The
offset scales with the human's finger closure (:func:`robot_palm_offset`): for an open or flat hand
(a push) the palms themselves coincide."""


def robot_palm_offset(kp: np.ndarray, side: str, open_closures: np.ndarray | None = None) -> np.ndarray:
    """(3,) the hand-frame offset from the human's palm centre to the robot's, for (21, 3) keypoints of
    a closed hand, or for the (n, 21, 3) keypoints of a whole step: one offset for the step, from the
    closest the hand gets to closed at either end (a reach that ends in a grasp approaches already
    offset, a release leaves so; a push with a flat hand has none), so the palm does not slide along
    the object while the fingers close. ``open_closures`` (6,): the demo's open hand
    (:func:`~okami_expert.hand_retarget.open_hand_closures`), so a relaxed reconstructed hand, which
    reads half closed, is not offset as if it held something."""
    kp = np.asarray(kp)
    if kp.ndim == 2:
        return HUMAN_TO_ROBOT_PALM_M * float(np.mean(inspire_closures(kp, side, open_closures)[:4]))
    ends = inspire_closures(kp[[0, -1]], side, open_closures)[:, :4].mean(axis=1)
    return HUMAN_TO_ROBOT_PALM_M * float(ends.max())


INSPIRE_GRASP_ALONG_M: float = 0.012
"""Where the Inspire hand, palm facing sideways, holds a wrapped object firmly: its centre (a standing
bottle's axis) this far along the fingers from the robot's palm centre (m): between where the palm offset
``HUMAN_TO_ROBOT_PALM_M`` put the bottle for demonstrators 1 and 2, whose grasps both hold; demonstrator
3's big hand put it 1–2 cm nearer the wrist, where the fingertips met it first and tipped it."""
INSPIRE_TOP_GRASP_ALONG_M: float = 0.08
"""The same for the palm facing down onto an object lying on its support (a toy on its belly): under the
proximal finger joints, so that the fingers curl round its far side and the opposed thumb meets its near
side; nearer the palm the thumb lands on top of it and the closing fingers push it away (the scripted toy
grasp closes with the body's middle 6.5–7.5 cm along the robot palm frame's finger axis, whose fingers
pitch up ≈ 15°: 8 cm horizontally)."""


def grasp_along_m(palm_normal: np.ndarray) -> float:
    """Where along the fingers (m from the palm centre) the Inspire holds a wrapped object, for a palm
    normal (world, unit): ``INSPIRE_GRASP_ALONG_M`` facing sideways, ``INSPIRE_TOP_GRASP_ALONG_M`` facing
    down (normal's z ≤ -0.9), blended linearly from z = -0.5."""
    w = float(np.clip((-float(palm_normal[2]) - 0.5) / 0.4, 0.0, 1.0))
    return (1.0 - w) * INSPIRE_GRASP_ALONG_M + w * INSPIRE_TOP_GRASP_ALONG_M


def object_centre_along(cloud_m: np.ndarray, origin_m: np.ndarray, axis: np.ndarray) -> float:
    """The centre of an object along a direction (m from ``origin_m`` along unit ``axis``), from its
    partial cloud (N, 3): for a surface of revolution about a vertical axis, that axis (a camera sees
    one side of a bottle, whose points lie a radius off its centre); else the middle of the cloud's
    extent along ``axis`` (5th–95th percentile; a convex object's extremes across the view are on
    its silhouette, which the camera sees)."""
    axis_xy = vertical_axis(cloud_m)
    if axis_xy is not None:
        centre = np.array([axis_xy[0], axis_xy[1], origin_m[2]])  # the axis's point nearest the origin
        return float(axis @ (centre - origin_m))
    s = (np.asarray(cloud_m) - origin_m) @ axis
    lo, hi = np.percentile(s, [5, 95])
    return float(0.5 * (lo + hi))


def grasp_palm_offset(
    kp: np.ndarray, side: str, object_cloud_m: np.ndarray, open_closures: np.ndarray | None = None
) -> np.ndarray:
    """(3,) the hand-frame offset from the human's palm centre to the robot's for a hand that closes on
    an object: along the fingers' horizontal direction, so that the object's centre (from its demo cloud,
    world frame, m) lands where the Inspire holds it (:func:`grasp_along_m`) along the robot's fingers,
    wherever the person held it (a big hand
    holds a bottle near its heel, a small one near the finger bases); out of the palm and sideways,
    ``HUMAN_TO_ROBOT_PALM_M``; all scaled by the hand's closure, as in :func:`robot_palm_offset`.
    ``kp``: (21, 3) keypoints of the ``side`` hand at the grasp; ``open_closures`` as there."""
    R, c = hand_frame(np.asarray(kp, dtype=np.float64), side)
    off = HUMAN_TO_ROBOT_PALM_M.copy()
    # the slide along the fingers goes along their horizontal direction: the object rests on a horizontal
    # support, and sliding a palm-down hand along fingers pitched up by 10° pushed it 1.5 cm into the object
    f = horizontal_unit(R[:, 0], fallback=R[:, 0])
    slide_m = object_centre_along(np.asarray(object_cloud_m, dtype=np.float64), c, f) - grasp_along_m(R[:, 1])
    off[0] = 0.0
    off = off + R.T @ (slide_m * f)
    return off * float(np.mean(inspire_closures(kp, side, open_closures)[:4]))


HAND_WRAP_SPAN_M: float = 0.15
"""The widest an object may be across (horizontally) for a hand to wrap it whole: the Inspire's curled
fingers enclose ≈ 10 cm. A hand closing on anything wider (a laptop's lid, a cabinet, a bag's handle)
holds a part of it (:func:`hook_palm_offset`)."""


def fits_in_hand(cloud_m: np.ndarray) -> bool:
    """Whether an object, from its (N, 3) world cloud (m), is narrow enough to be wrapped whole
    (:data:`HAND_WRAP_SPAN_M`): its horizontal extent along its widest direction (5th–95th percentile,
    so a stray point does not count)."""
    xy = np.asarray(cloud_m, dtype=np.float64)[:, :2]
    xy = xy - xy.mean(axis=0)
    _, _, Vt = np.linalg.svd(xy, full_matrices=False)
    s = xy @ Vt[0]
    lo, hi = np.percentile(s, [5, 95])
    return bool(hi - lo <= HAND_WRAP_SPAN_M)


def bearing_point(kp: np.ndarray) -> np.ndarray:
    """(…, 3) where a hooked hand bears on an edge, from (…, 21, 3) keypoints: the centroid of the four
    fingers' distal joints."""
    return np.asarray(kp)[..., [K[f"{f}_3"] for f in FINGERS_INSPIRE_ORDER], :].mean(axis=-2)


def hook_palm_offset(
    kp: np.ndarray, side: str, distal_in_palm_m: np.ndarray, open_closures: np.ndarray | None = None
) -> np.ndarray:
    """(3,) the hand-frame offset from the human's palm centre to the robot's for a hand curled round a
    part of an object too wide to wrap (an edge it hooks, a handle): the robot's distal finger joints, at
    the hand's closure, land on the human's, which bear on the edge. (The wrap offset,
    :data:`HUMAN_TO_ROBOT_PALM_M`, is a bottle's and puts the Inspire's longer fingers short of an edge.)
    ``kp``: (21, 3) keypoints of the ``side`` hand; ``distal_in_palm_m`` (len(CLOSURE_GRID), 3): the
    Inspire's distal-joint centroid in its palm frame per closure
    (:func:`~okami_expert.kinematics.distal_in_palm`); ``open_closures`` as in :func:`robot_palm_offset`."""
    kp = np.asarray(kp, dtype=np.float64)
    R, c = hand_frame(kp, side)
    human = R.T @ (bearing_point(kp) - c)
    closure = float(np.mean(inspire_closures(kp, side, open_closures)[:4]))
    robot = np.array([np.interp(closure, CLOSURE_GRID, distal_in_palm_m[:, k]) for k in range(3)])
    return human - robot
