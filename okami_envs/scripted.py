"""Ground-truth scripted policies: Cartesian waypoints for points on the hand, followed with IK.

They read object poses from the simulator, so they are for tests, the demo job and sanity checks of the
tasks' physics, not a method. The OKAMI expert, which reads only a human demo, lives in ``okami_expert``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from okami_envs import ik
from okami_envs import robot as gr1
from okami_envs.geometry import across_body, hand_frame, min_jerk, palm_normal, rotation_about
from okami_envs.rollout import Status

KNUCKLE_TO_WRIST_M: float = 0.106
FIST: np.ndarray = np.array([1.0, 1.0, 1.0, 1.0, 1.0, 0.0])
"""Hand closure for a fist (four fingers and thumb bend closed, thumb not rotated across the palm)."""
OPEN: np.ndarray = np.zeros(6)


@dataclass
class Segment:
    """Move hand sites from where they are to ``targets_m`` in ``steps`` control steps, with the hand
    closure ramped to ``closure``. With ``path`` (progress s ∈ [0, 1] → site targets) the sites follow
    that path instead of a straight line (e.g. a rotation about a fixed point). With neither targets nor a
    path the arm holds still (its commanded joints unchanged) while the closure ramps: a hand waiting for
    the other."""

    targets_m: dict[str, np.ndarray]
    steps: int
    closure: np.ndarray = field(default_factory=lambda: OPEN.copy())
    path: Callable[[float], dict[str, np.ndarray]] | None = None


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
        self._q = np.zeros(14)  # commanded arm angles, from the measured ones at the first act()
        self._closure = np.zeros(12)
        self._scratch: mujoco.MjData | None = None
        self.max_ik_err_m = 0.0

    @property
    def done(self) -> bool:
        return self._seg >= len(self.segments)

    def act(self, env) -> np.ndarray:
        m, d = env.model, env.data
        if self._scratch is None:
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
            if seg.path is not None:
                targets = seg.path(float(s))
            else:
                targets = {n: (1 - s) * self._start[n] + s * seg.targets_m[n] for n in seg.targets_m}
            if targets:
                res = ik.solve_points_ik(
                    m, d, self.side, targets, q_init_rad=self._q[arm], iters=30, scratch=self._scratch
                )
                self.max_ik_err_m = max(self.max_ik_err_m, res.err_m)
                self._q[arm] = res.qpos_arm_rad
            self._closure[hand] = (1 - s) * self._start_closure + s * seg.closure
            if self._t >= seg.steps:
                self._seg += 1
                self._t = 0
        return np.concatenate([self._q, self._closure]).astype(np.float32)


class HandFrame:
    """A hand's pose as three site targets (wrist, knuckle, pinky base), so that point IK fixes the full
    6-DoF pose. Directions are world-frame unit vectors: ``fingers`` (wrist → knuckle), ``normal`` (out of
    the palm, the side the fingers close towards); the index finger sits on the ``fingers × normal``
    side of a right hand and the ``normal × fingers`` side of a left hand (read off the model).

    Site offsets are read from the model in the wrist site's frame with the hand open."""

    def __init__(self, env, side: str) -> None:
        m, d = env.model, env.data
        s = side[0]
        self.side = side
        self.sites = (ik.WRIST_SITES[side], ik.KNUCKLE_SITES[side], ik.PINKY_SITES[side])
        w = m.site(self.sites[0]).id
        R = d.site_xmat[w].reshape(3, 3)
        local = {
            n: R.T @ (d.site_xpos[m.site(n).id] - d.site_xpos[w])
            for n in self.sites[1:] + (f"gripper0_{side}_site_{s}_index_proximal",)
        }
        f = local[self.sites[1]]
        across = local[f"gripper0_{side}_site_{s}_index_proximal"] - local[self.sites[2]]  # pinky → index
        self._H_local = hand_frame(f, palm_normal(f, across, side))  # columns: fingers, normal, f×n
        self._offsets = {name: local[name] for name in self.sites[1:]}

    def targets(
        self, point_m: np.ndarray, fingers: np.ndarray, normal: np.ndarray, at_fn_m: tuple[float, float] = (0.06, 0.0)
    ) -> dict[str, np.ndarray]:
        """Site targets that put the hand point ``at_fn_m`` = (along the fingers from the wrist, out of the
        palm plane) at ``point_m``, with the hand's fingers and palm normal along the given directions.
        (0.115, 0.048) is where the axis of a 4–5 cm cylinder sits in a power grasp."""
        R = hand_frame(fingers, normal) @ self._H_local.T  # world ← wrist-site frame
        p_wrist = point_m - R @ (self._H_local @ np.array([at_fn_m[0], at_fn_m[1], 0.0]))
        out = {self.sites[0]: p_wrist}
        out.update({name: p_wrist + R @ off for name, off in self._offsets.items()})
        return out


def drawer_script(env, approach_deg: float = 35.0) -> WaypointScript:
    """Close the drawer with a fist: come down 6 cm in front of the open drawer, push its front 2.5 cm
    past the closed position, back off 4 cm, lift. The hand on the cabinet's side does it, the forearm
    angled ``approach_deg`` outwards from the push direction so the hand stays clear of the torso."""
    pts = env.task.interaction_points(env.model, env.data)
    p_start, p_end = pts["cabinet/push_start"], pts["cabinet/push_end"]
    push_dir = p_end - p_start
    push_dir[2] = 0.0
    push_dir /= np.linalg.norm(push_dir)
    side = gr1.side_of(p_start)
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


HOOK: np.ndarray = np.array([0.8, 0.8, 0.8, 0.8, 0.0, 0.0])
"""Hand closure for a hook: four fingers curled (down over an edge), thumb open and not rotated."""
HOOK_TIPS_AT_FN_M: tuple[float, float] = (0.115, 0.035)
"""Where the curled fingers of a hooked hand (``HOOK``) touch an edge: 11.5 cm along the fingers from the
wrist, 3.5 cm out of the palm plane (the distal finger sites' place at that closure)."""


def laptop_script(env) -> WaypointScript:
    """Close the laptop: the hand level and palm down above the lid's top edge, fingers pointing over it
    and curled down behind it; the fingertips then follow the edge about the hinge (pulling the lid past
    upright, then pressing it down) to 3° past closed, and the hand lifts away. The hand on the laptop's
    side does it."""
    task = env.task
    d = env.data
    centre, _ = task.hinge(d)
    side = gr1.side_of(centre)
    hand = HandFrame(env, side)
    th0 = task.lid_angle_rad(d)
    back = task.towards_hinge(d)
    down = np.array([0.0, 0.0, -1.0])
    fingers = _unit(back + 0.2 * down)

    def tips(th: float, clear_m: float = 0.0, lift_m: float = 0.0) -> dict[str, np.ndarray]:
        p = task.hook_point(d, th) + clear_m * task.lid_frame(d, th)[1] - lift_m * down
        return hand.targets(p, fingers, down, HOOK_TIPS_AT_FN_M)

    def arc(s: float) -> dict[str, np.ndarray]:
        return tips((1 - s) * th0 + s * np.deg2rad(-3.0))

    return WaypointScript(
        side,
        [
            Segment(tips(th0, 0.02, 0.08), 35, OPEN),
            Segment(tips(th0, 0.02, 0.02), 12, HOOK),
            Segment(tips(th0), 10, HOOK),
            Segment({}, 45, HOOK, path=arc),
            Segment(tips(np.deg2rad(-3.0)), 6, HOOK),
            Segment(tips(0.0, 0.0, 0.08), 15, OPEN),
        ],
    )


POWER_GRASP_AT_FN_M: tuple[float, float] = (0.105, 0.05)
"""Where a 4–5 cm bottle's axis sits in the hand for the power grasp: 10.5 cm along the fingers from
the wrist, 5 cm out of the palm plane (tuned: lifts the bottle in every tried layout)."""
POWER_PRESHAPE: np.ndarray = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
"""Open fingers, thumb rotated to oppose them."""
POWER_GRASP: np.ndarray = np.array([1.0, 1.0, 1.0, 1.0, 0.5, 1.0])


class SaltScript(WaypointScript):
    """Pick the bottle up with a power grasp (right hand), carry the lid over the bowl, tilt the bottle
    to ``pour_deg`` from upright about the lid and hold it there. The pour is planned once the bottle is
    lifted, from its measured pose in the hand (the grasp leaves it 20–35° tilted)."""

    def __init__(self, env, pour_deg: float = 130.0, lift_m: float = 0.15) -> None:
        m, d = env.model, env.data
        self.hand = HandFrame(env, "right")
        self.pour_rad = np.deg2rad(pour_deg)
        grasp = env.task.interaction_points(m, d)["bottle/grasp"]
        shoulder = d.xpos[m.body("robot0_r_upper_arm_pitch").id]
        a = grasp - shoulder
        a[2] = 0.0
        self.approach = a / np.linalg.norm(a)  # palm normal: from the shoulder towards the bottle
        up = np.array([0.0, 0.0, 1.0])
        self.fingers = np.cross(up, self.approach)
        self.lift_point = grasp + lift_m * up
        T = lambda p: self.hand.targets(p, self.fingers, self.approach, POWER_GRASP_AT_FN_M)  # noqa: E731
        super().__init__(
            "right",
            [
                Segment(T(grasp - 0.12 * self.approach + 0.12 * up), 30, POWER_PRESHAPE),
                Segment(T(grasp - 0.12 * self.approach), 15, POWER_PRESHAPE),
                Segment(T(grasp), 20, POWER_PRESHAPE),
                Segment(T(grasp), 25, POWER_GRASP),
                Segment(T(self.lift_point), 25, POWER_GRASP),
                Segment(T(self.lift_point), 5, POWER_GRASP),
            ],
        )
        self._planned_pour = False
        self._env = env

    @property
    def done(self) -> bool:
        return self._planned_pour and super().done

    def act(self, env) -> np.ndarray:
        if not self._planned_pour and self._seg >= len(self.segments):
            self._plan_pour(env)
        return super().act(env)

    def _plan_pour(self, env) -> None:
        """Choose the pour pose (where over the bowl the lid goes, which way the bottle tips) whose IK
        solution lands closest, then rotate the bottle about its lid into it."""
        m, d = env.model, env.data
        self._planned_pour = True
        bottle = m.body("bottle").id
        lid0 = d.site_xpos[m.site("bottle_lid").id].copy()
        u0 = d.xmat[bottle].reshape(3, 3)[:, 2].copy()
        bowl = env.task.params.bowl
        bowl_c = d.xpos[m.body("bowl").id].copy()
        shoulder = d.xpos[m.body("robot0_r_upper_arm_pitch").id]
        to_bowl = bowl_c - shoulder
        to_bowl[2] = 0.0
        to_bowl /= np.linalg.norm(to_bowl)
        up = np.array([0.0, 0.0, 1.0])
        lever = lid0 - self.lift_point  # hand point → lid, world frame, at the lift pose
        best: tuple[float, np.ndarray, float, np.ndarray] | None = None
        for tip in (self.approach, to_bowl, _unit(self.approach + to_bowl), _unit(to_bowl - 0.5 * self.approach)):
            u_goal = np.cos(self.pour_rad) * up + np.sin(self.pour_rad) * tip
            axis = np.cross(u0, u_goal)
            angle = float(np.arccos(np.clip(u0 @ u_goal, -1, 1)))
            for shift in (0.0, 0.4):
                lid_goal = (
                    bowl_c
                    - shift * (bowl.radius_m - bowl.wall_m) * to_bowl
                    + np.array([0.0, 0.0, bowl.height_m + 0.04])
                )
                R = rotation_about(axis, angle)
                t = self.hand.targets(lid_goal - R @ lever, R @ self.fingers, R @ self.approach, POWER_GRASP_AT_FN_M)
                err = ik.solve_points_ik(m, d, "right", t, iters=200).err_m
                if best is None or err < best[0]:
                    best = (err, axis, angle, lid_goal)
        assert best is not None
        _, axis, angle, lid_goal = best

        def pose(lid: np.ndarray, s: float) -> dict[str, np.ndarray]:
            R = rotation_about(axis, s * angle)
            return self.hand.targets(lid - R @ lever, R @ self.fingers, R @ self.approach, POWER_GRASP_AT_FN_M)

        above = lid_goal + np.array([0.0, 0.0, 0.06])
        self.segments += [
            Segment(pose(above, 0.0), 30, POWER_GRASP),
            Segment({}, 40, POWER_GRASP, path=lambda s: pose(above + s * (lid_goal - above), s)),
            Segment(pose(lid_goal, 1.0), 40, POWER_GRASP),
        ]


TOP_GRASP_AT_FN_M: tuple[float, float] = (0.145, 0.045)
"""Where a lying toy's body axis sits in the hand for the power grasp from above: 14.5 cm along the fingers
from the wrist (under the proximal finger joints, so the fingers curl round its far side and the opposed
thumb meets its near side instead of landing on top), 4.5 cm out of the palm plane."""


def _from_above(
    env,
    side: str,
    fingers: np.ndarray,
    grasp: np.ndarray,
    put: np.ndarray,
    lift_m: float,
    min_carry_above_m: float,
    lower_steps: int,
) -> WaypointScript:
    """Take an object lying on the table from above (palm down, ``fingers`` horizontal, a power grasp round
    ``grasp``), lift it ``lift_m``, carry it at least ``min_carry_above_m`` above ``put`` (world, m), lower
    it there in ``lower_steps``, open the hand and take it up."""
    hand = HandFrame(env, side)
    up = np.array([0.0, 0.0, 1.0])
    T = lambda p: hand.targets(p, fingers, -up, TOP_GRASP_AT_FN_M)  # noqa: E731
    lift = grasp + lift_m * up
    carry = put + np.array([0.0, 0.0, max(lift[2] - put[2], min_carry_above_m)])
    return WaypointScript(
        side,
        [
            Segment(T(grasp + 0.12 * up), 30, POWER_PRESHAPE),
            Segment(T(grasp + 0.03 * up), 15, POWER_PRESHAPE),
            Segment(T(grasp), 15, POWER_PRESHAPE),
            Segment(T(grasp), 25, POWER_GRASP),
            Segment(T(lift), 25, POWER_GRASP),
            Segment(T(carry), 30, POWER_GRASP),
            Segment(T(put), lower_steps, POWER_GRASP),
            Segment(T(put), 15, POWER_PRESHAPE),
            Segment(T(put + 0.08 * up), 20, OPEN),
        ],
    )


def toy_script(env, lift_m: float = 0.14) -> WaypointScript:
    """Put the toy in the basket: from above, palm down, fingers across the toy's body (forward and inward),
    a power grasp round its middle; lift it ``lift_m``, carry it over the basket's drop point,
    open the hand there and take it up. The hand on the toy's side does it."""
    m, d = env.model, env.data
    pts = env.task.interaction_points(m, d)
    side = env.task.interaction_sides(pts)["toy/grasp"]
    fingers = across_body(d.xmat[m.body("toy").id].reshape(3, 3), side)
    return _from_above(env, side, fingers, pts["toy/grasp"], pts["basket/drop"], lift_m, 0.0, 20)


def snacks_script(env, lift_m: float = 0.12) -> WaypointScript:
    """Lay the snack bag on the plate: from above, palm down, fingers across the bag (forward and inward), a
    power grasp round its middle; lift it ``lift_m``, carry it over the plate's middle, lower it until
    its underside is just above the plate, open the hand and take it up. The hand on the bag's side does it."""
    from okami_envs.tasks.snacks import MAX_SKEW_RAD

    m, d = env.model, env.data
    pts = env.task.interaction_points(m, d)
    side = env.task.interaction_sides(pts)["snacks/grasp"]
    fingers = across_body(d.xmat[m.body("snacks").id].reshape(3, 3), side, MAX_SKEW_RAD)
    return _from_above(env, side, fingers, pts["snacks/grasp"], pts["plate/place"], lift_m, 0.05, 25)


class BimanualScript:
    """Two :class:`WaypointScript`, one per arm, played at once step for step: each arm's joints and hand
    come from its own script (pad a script with hold segments, ``Segment({}, n, closure)``, to make one
    hand wait for the other). ``done`` when both have played out."""

    def __init__(self, right: WaypointScript, left: WaypointScript) -> None:
        if right.side != "right" or left.side != "left":
            raise ValueError(
                f"BimanualScript takes the right arm's script, then the left's; got {right.side}, {left.side}"
            )
        self.right, self.left = right, left

    @property
    def done(self) -> bool:
        return self.right.done and self.left.done

    @property
    def max_ik_err_m(self) -> float:
        return max(self.right.max_ik_err_m, self.left.max_ik_err_m)

    def act(self, env) -> np.ndarray:
        a_right, a_left = self.right.act(env), self.left.act(env)
        out = a_left.copy()
        out[0:7], out[14:20] = a_right[0:7], a_right[14:20]  # the right arm's joints and hand
        return out


HANDLE_GRASP_AT_FN_M: tuple[float, float] = (0.12, 0.04)
"""Where the flap handle's bar sits in the hand for the power grasp from above: 10 cm along the fingers from
the wrist, 3.5 cm out of the palm plane."""


def bagging_script(env, lift_m: float = 0.12) -> BimanualScript:
    """Put the chips in the shopping bag: the hand on the bag's side takes the flap's handle from above (palm
    down, fingers towards the hinge, a power grasp round the bar) and lifts it, without turning, on the arc
    that swings the flap open about its hinge, while the other hand comes over the chips; that hand takes
    them from above (fingers across them), lifts them, carries them over the mouth's free part turned to lie
    across it, opens and goes up; then the holding hand lets go and goes up (the flap falls shut)."""
    from okami_envs.tasks.bagging import HOLD_OPEN_DEG, MAX_SKEW_RAD

    task = env.task
    m, d = env.model, env.data
    pts = task.interaction_points(m, d)
    sides = task.interaction_sides(pts)
    hold_side, carry_side = sides["bag/handle"], sides["chips/grasp"]
    up = np.array([0.0, 0.0, 1.0])
    holder = HandFrame(env, hold_side)
    grip = task.handle_fingers(d, hold_side)
    th0, th1 = task.flap_angle_rad(d), np.deg2rad(HOLD_OPEN_DEG)

    def hold_at(th: float, lift: float = 0.0) -> dict[str, np.ndarray]:
        return holder.targets(task.handle_point(d, th) + lift * up, grip, -up, HANDLE_GRASP_AT_FN_M)

    let_go = {n: p - 0.05 * grip + 0.06 * up for n, p in hold_at(th1).items()}  # up and back along the forearm
    carrier = HandFrame(env, carry_side)
    take = across_body(d.xmat[m.body("chips").id].reshape(3, 3), carry_side, MAX_SKEW_RAD)
    across = task.drop_fingers(d, carry_side)
    T_take = lambda p: carrier.targets(p, take, -up, TOP_GRASP_AT_FN_M)  # noqa: E731
    T_drop = lambda p: carrier.targets(p, across, -up, TOP_GRASP_AT_FN_M)  # noqa: E731
    grasp, drop = pts["chips/grasp"], pts["bag/drop"]
    lift = grasp + lift_m * up
    carry = drop + np.array([0.0, 0.0, max(lift[2] - drop[2], 0.0)])
    opening = 40
    take_handle = [
        Segment(hold_at(th0, 0.10), 30, OPEN),
        Segment(hold_at(th0, 0.0), 20, OPEN),  # the thumb not yet across: it would land on the bar
        Segment(hold_at(th0, 0.0), 8, POWER_PRESHAPE),
        Segment(hold_at(th0, 0.0), 20, POWER_GRASP),
    ]
    carry_segments = [
        Segment(T_take(grasp + 0.03 * up), 15, POWER_PRESHAPE),
        Segment(T_take(grasp), 15, POWER_PRESHAPE),
        Segment(T_take(grasp), 25, POWER_GRASP),
        Segment(T_take(lift), 25, POWER_GRASP),
        Segment(T_drop(carry), 35, POWER_GRASP),
        Segment(T_drop(drop), 15, POWER_GRASP),
        Segment(T_drop(drop), 12, POWER_PRESHAPE),
        Segment(T_drop(drop + 0.12 * up), 20, OPEN),
    ]
    let_go_segments = [Segment({}, 12, OPEN), Segment(let_go, 20, OPEN)]
    steps = lambda segments: sum(sg.steps for sg in segments)  # noqa: E731
    hold = WaypointScript(
        hold_side,
        take_handle
        + [Segment({}, opening, POWER_GRASP, path=lambda s: hold_at((1 - s) * th0 + s * th1))]
        + [Segment({}, steps(carry_segments), POWER_GRASP)]  # holding the mouth open while the chips go in
        + let_go_segments,
    )
    carry_script = WaypointScript(
        carry_side,
        [Segment({}, steps(take_handle), OPEN), Segment(T_take(grasp + 0.12 * up), opening, POWER_PRESHAPE)]
        + carry_segments
        + [Segment({}, steps(let_go_segments), OPEN)],
    )
    scripts = {hold_side: hold, carry_side: carry_script}
    return BimanualScript(scripts["right"], scripts["left"])


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


class ScriptedPolicy:
    """The ground-truth scripted policy of a task as an :class:`okami_envs.rollout.Policy`: at ``reset`` it
    builds the task's script from the true layout (fist push for the drawer, power grasp and pour for
    the salt), then plays it; ``status`` is ``DONE`` once the script has played out."""

    SCRIPTS: dict[str, Callable[[Any], WaypointScript | BimanualScript]] = {
        "drawer": drawer_script,
        "salt": SaltScript,
        "laptop": laptop_script,
        "toy": toy_script,
        "snacks": snacks_script,
        "bagging": bagging_script,
    }

    def __init__(self, env) -> None:
        self.env = env.unwrapped
        name = self.env.task.name
        if name not in self.SCRIPTS:
            raise ValueError(f"no scripted policy for task {name!r}; scripted: {sorted(self.SCRIPTS)}")
        self._make = self.SCRIPTS[name]
        self.script: WaypointScript | BimanualScript | None = None

    def reset(self, seed: int | None = None) -> None:
        self.script = self._make(self.env)

    @property
    def status(self) -> Status:
        return Status.DONE if self.script is not None and self.script.done else Status.ACTING

    @property
    def reason(self) -> str | None:
        return "script complete" if self.status is Status.DONE else None

    def act(self, obs: Any = None) -> np.ndarray:
        if self.script is None:
            raise RuntimeError("ScriptedPolicy.act before reset")
        return self.script.act(self.env)
