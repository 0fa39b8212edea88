"""Trajectory warping (OKAMI appendix): a step's demonstrated hand trajectory, bent so that it starts
where the robot's hand is and ends where the test-time objects say.

For a demo trajectory of poses ``X_t`` (t = 0 … N-1, ``T_world_hand``), the robot's current pose ``S``
and the object transform ``T_Δ = T_world_object(test) · T_world_object(demo)⁻¹``, the warped pose is

    p'_t = p_t + (1 − α_t) · (p_S − p_0) + α_t · (T_Δ · p_{N-1} − p_{N-1})
    R'_t = slerp(R_S · R_0ᵀ, R_Δ, α_t) · R_t

with ``α_t`` rising from 0 to 1 over the step (normalised time through a minimum-jerk profile by
default). So ``X'_0 = S`` and ``X'_{N-1} = T_Δ · X_{N-1}``: the hand ends in the same pose relative
to the object as the person's did. Which object gives ``T_Δ`` is the step's choice:

* **target-only warp** — the relation of target to reference does not change in the step (a reach, a
  push, a release, carrying back): ``T_Δ`` of the target object, localised at the step's start;
* **reference-based warp** — the step brings the target into a new relation with a reference (the
  bottle over the bowl): ``T_Δ`` of the reference object.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from okami_envs.geometry import min_jerk

WARP_BY: tuple[str, ...] = ("time", "path")
"""What a step's warp advances with: its share of the step's time (the paper's, :func:`warp_weights`), or of
the demo palm path's horizontal length (:func:`path_warp_weights`)."""
HINGE_FOLLOWS: tuple[str, ...] = ("demo", "part")
"""What a hand holding a hinged part and drawing it after it (a flap lifted by its handle; a hand pushing a
part, a lid pressed shut, follows the demo's path either way) follows while it swings it: ``demo``, the demo
palm's path turned about the hinge by the part's turn from the demo and warped in from where the palm is
(the warp of any other step); ``part``, the part itself: the palm keeps the place it holds the part at,
from the step's start, and goes round the hinge with it as the demo's part turned
(:meth:`okami_expert.expert.OkamiExpert._with_part`), its orientation turning as the person's palm did."""


def object_delta(T_world_object_test: np.ndarray, T_world_object_demo: np.ndarray) -> np.ndarray:
    """``T_Δ`` (4, 4): the rigid motion taking the object from its demo pose to its test pose."""
    return T_world_object_test @ np.linalg.inv(T_world_object_demo)


def warp_weights(n: int, profile: str = "min_jerk", settle_fraction: float = 0.0) -> np.ndarray:
    """(n,) ``α_t`` from 0 to 1: 'linear' in normalised time, or 'min_jerk' (flat at both ends).
    With ``settle_fraction`` > 0, α reaches 1 that share of the step before its end: the last part
    (a grasp's final approach) then keeps the demo's motion relative to the object exactly."""
    if n == 1:
        return np.ones(1)
    s = np.clip(np.linspace(0.0, 1.0, n) / max(1e-9, 1.0 - settle_fraction), 0.0, 1.0)
    if profile == "linear":
        return s
    if profile == "min_jerk":
        return np.array([min_jerk(x) for x in s])
    raise ValueError(f"unknown profile {profile!r}; valid: 'linear', 'min_jerk'")


def path_warp_weights(positions_m: np.ndarray, settle_fraction: float = 0.0, min_path_m: float = 0.01) -> np.ndarray:
    """(n,) ``α_t`` from 0 to 1 by the share of the path's horizontal length travelled by sample t (positions
    (n, 3), world, m), through the minimum-jerk profile, reaching 1 at ``1 - settle_fraction`` of it: a lift or
    a descent (no horizontal travel) keeps the warp where it is, so the hand rises straight from where it
    is and comes down as the demo did onto the object. A path with under ``min_path_m`` of horizontal
    travel is weighted by its whole length, and one with under 1 mm by time (:func:`warp_weights`)."""
    p = np.asarray(positions_m, dtype=np.float64)
    n = len(p)
    if n == 1:
        return np.ones(1)
    for dims, least in ((slice(0, 2), min_path_m), (slice(0, 3), 0.001)):
        step = np.linalg.norm(np.diff(p[:, dims], axis=0), axis=1)
        if step.sum() >= least:
            share = np.concatenate([[0.0], np.cumsum(step)]) / step.sum()
            s = np.clip(share / max(1e-9, 1.0 - settle_fraction), 0.0, 1.0)
            return np.array([min_jerk(x) for x in s])
    return warp_weights(n, settle_fraction=settle_fraction)


def warp_trajectory(
    X: np.ndarray,
    T_world_start: np.ndarray,
    T_delta: np.ndarray,
    alpha: np.ndarray | None = None,
    T_world_end: np.ndarray | None = None,
) -> np.ndarray:
    """Warp a (N, 4, 4) trajectory so it starts at ``T_world_start`` and ends at ``T_delta @ X[-1]``, or
    at ``T_world_end`` when given (OKAMI warps the *retargeted* path, scaled to the robot's arms, onto
    the end pose the *human's* hand had relative to the object: ``T_delta @ H[-1]``).
    ``alpha`` (N,) overrides the default minimum-jerk weights."""
    X = np.asarray(X, dtype=np.float64)
    N = X.shape[0]
    a = warp_weights(N) if alpha is None else np.asarray(alpha, dtype=np.float64)
    if a.shape != (N,):
        raise ValueError(f"alpha must have shape ({N},), got {a.shape}")
    p, R = X[:, :3, 3], X[:, :3, :3]
    dp_start = T_world_start[:3, 3] - p[0]
    E = T_delta @ X[-1] if T_world_end is None else np.asarray(T_world_end, dtype=np.float64)
    dp_end = E[:3, 3] - p[-1]
    dR = Rotation.from_matrix(np.stack([T_world_start[:3, :3] @ R[0].T, E[:3, :3] @ R[-1].T]))
    slerp = Slerp([0.0, 1.0], dR)
    out = np.tile(np.eye(4), (N, 1, 1))
    out[:, :3, 3] = p + (1 - a)[:, None] * dp_start + a[:, None] * dp_end
    out[:, :3, :3] = slerp(np.clip(a, 0.0, 1.0)).as_matrix() @ R
    return out
