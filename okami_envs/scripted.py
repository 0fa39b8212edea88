"""Ground-truth scripted policies: Cartesian waypoints for points on the hand, followed with IK.

They read object poses from the simulator, so they are for tests, the demo job and sanity checks of the
tasks' physics, not a method. The OKAMI expert, which reads only a human demo, lives in ``okami_expert``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from okami_envs import ik, robot as gr1

KNUCKLE_TO_WRIST_M: float = 0.106
FIST: np.ndarray = np.array([1.0, 1.0, 1.0, 1.0, 1.0, 0.0])
"""Hand closure for a fist (four fingers and thumb bend closed, thumb not rotated across the palm)."""
OPEN: np.ndarray = np.zeros(6)


def min_jerk(s: np.ndarray | float) -> np.ndarray | float:
    """Minimum-jerk time scaling of s ∈ [0, 1]."""
    s = np.clip(s, 0.0, 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5


@dataclass
class Segment:
    """Move hand sites from where they are to ``targets_m`` in ``steps`` control steps, with the hand
    closure ramped to ``closure``."""

    targets_m: dict[str, np.ndarray]
    steps: int
    closure: np.ndarray = field(default_factory=lambda: OPEN.copy())


class WaypointScript:
    """Plays a list of :class:`Segment` for one arm; the other arm holds its ready posture.

    ``act(env)`` returns the next 26-D action; ``done`` is True after the last segment.
    """

    def __init__(self, side: str, segments: list[Segment]) -> None:
        self.side = side
        self.segments = segments
        self._seg = 0
        self._t = 0
        self._start: dict[str, np.ndarray] = {}
        self._start_closure = OPEN.copy()
        self._q = None
        self._scratch = None
        self.max_ik_err_m = 0.0

    @property
    def done(self) -> bool:
        return self._seg >= len(self.segments)

    def act(self, env) -> np.ndarray:
        m, d = env.model, env.data
        if self._q is None:
            self._q = env.agent_pos()[:14].astype(np.float64)
            self._closure = env.agent_pos()[14:].astype(np.float64)
            self._scratch = mujoco.MjData(m)
        arm = slice(0, 7) if self.side == "right" else slice(7, 14)
        hand = slice(0, 6) if self.side == "right" else slice(6, 12)
        if not self.done:
            seg = self.segments[self._seg]
            if self._t == 0:
                self._start = {n: d.site_xpos[m.site(n).id].copy() for n in seg.targets_m}
                self._start_closure = self._closure[hand].copy()
            self._t += 1
            s = min_jerk(self._t / seg.steps)
            targets = {n: (1 - s) * self._start[n] + s * seg.targets_m[n] for n in seg.targets_m}
            res = ik.solve_points_ik(m, d, self.side, targets, q_init_rad=self._q[arm], iters=30, scratch=self._scratch)
            self.max_ik_err_m = max(self.max_ik_err_m, res.err_m)
            self._q[arm] = res.qpos_arm_rad
            self._closure[hand] = (1 - s) * self._start_closure + s * seg.closure
            if self._t >= seg.steps:
                self._seg += 1
                self._t = 0
        return np.concatenate([self._q, self._closure]).astype(np.float32)


def drawer_script(env, approach_deg: float = 35.0) -> WaypointScript:
    """Close the drawer with a fist: come down 6 cm in front of the open drawer, push its front 2.5 cm
    past the closed position, back off 4 cm, lift. The hand on the cabinet's side does it, the forearm
    angled ``approach_deg`` outwards from the push direction so the hand stays clear of the torso."""
    pts = env.task.interaction_points(env.model, env.data)
    p_start, p_end = pts["cabinet/push_start"], pts["cabinet/push_end"]
    push_dir = p_end - p_start
    push_dir[2] = 0.0
    push_dir /= np.linalg.norm(push_dir)
    side = "right" if p_start[1] < 0 else "left"
    knuckle, wrist = ik.KNUCKLE_SITES[side], ik.WRIST_SITES[side]
    outward = np.array([0.0, -1.0 if side == "right" else 1.0, 0.0])
    outward -= push_dir * (outward @ push_dir)
    outward /= np.linalg.norm(outward)
    a = np.deg2rad(approach_deg)
    forearm_dir = np.cos(a) * push_dir - np.sin(a) * outward  # from wrist towards knuckle

    def pose(p: np.ndarray) -> dict[str, np.ndarray]:
        return {knuckle: p, wrist: p - KNUCKLE_TO_WRIST_M * forearm_dir}

    up = np.array([0.0, 0.0, 1.0])
    pre = p_start - 0.06 * push_dir
    end = p_end + 0.025 * push_dir
    back = p_end - 0.04 * push_dir
    return WaypointScript(
        side,
        [
            Segment(pose(pre + 0.18 * up), 30, FIST),
            Segment(pose(pre), 20, FIST),
            Segment(pose(end), 40, FIST),
            Segment(pose(end), 6, FIST),
            Segment(pose(back), 10, FIST),
            Segment(pose(back + 0.08 * up), 15, FIST),
        ],
    )


def run_script(env, script: WaypointScript, video: bool = False, max_steps: int = 1000) -> tuple[bool, dict, list[np.ndarray]]:
    """Step ``env`` (already reset) with ``script`` until it is done or the task succeeds and the script
    finished. Returns (success at the end, last info, frames if ``video``)."""
    frames = [env.render()] if video else []
    info: dict = {}
    for _ in range(max_steps):
        if script.done:
            break
        _, _, _, _, info = env.step(script.act(env))
        if video:
            frames.append(env.render())
    return bool(info.get("is_success", False)), info, frames
