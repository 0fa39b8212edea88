"""What a task's human demonstration script is made of: subgoals for one hand, relative to objects.

A task file's ``human_demo_script(scene)`` reads the object poses of a laid-out
:class:`~okami_envs.human.demo_scene.DemoScene` (seen through :class:`~okami_envs.tasks.base.DemoSceneView`) and
returns a list of :class:`Subgoal`; the
demonstrator executes them with human-like timing. Kinds: reach, grasp, transport, tilt, push,
release, hold. Each subgoal also says which OKAMI plan segment it belongs to (reach / manipulation /
release) and its target and reference objects — the ground truth that plan generation is scored on.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

KINDS: tuple[str, ...] = ("reach", "grasp", "transport", "tilt", "push", "release", "hold")
SEGMENTS: tuple[str, ...] = ("reach", "manipulation", "release")


@dataclass(frozen=True)
class Subgoal:
    """Move one hand's wrist to ``wrist_pos_m`` with orientation ``R_world_hand`` (columns: fingers,
    palm normal, lateral; world frame) and its fingers into ``hand_shape``, in ``duration_s`` (before
    the demonstrator's speed factor), then pause ``pause_s``.

    ``attach`` / ``detach`` name an object that starts / stops following the hand at the end of this
    subgoal (a grasp closing / a release opening). With ``pivot_m`` and ``axis`` the hand moves so that its
    point ``arc_point_in_hand_m`` (hand frame, metres; the wrist when None) travels on the arc about that
    line (a hinge, :func:`okami_envs.geometry.arc_between`) instead of a straight line. With ``with_next`` the
    next subgoal, for the other hand, runs over the same frames (both hands move at once: the longer of the
    two sets the pace)."""

    kind: str
    side: str
    wrist_pos_m: np.ndarray
    R_world_hand: np.ndarray
    hand_shape: str
    duration_s: float
    segment: str
    target: str
    reference: str | None = None
    pause_s: float = 0.0
    attach: str | None = None
    detach: str | None = None
    pivot_m: np.ndarray | None = None
    axis: np.ndarray | None = None
    arc_point_in_hand_m: np.ndarray | None = None
    with_next: bool = False

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"unknown subgoal kind {self.kind!r}; valid: {KINDS}")
        if self.segment not in SEGMENTS:
            raise ValueError(f"unknown segment {self.segment!r}; valid: {SEGMENTS}")
        if (self.pivot_m is None) != (self.axis is None):
            raise ValueError("an arc subgoal needs both pivot_m and axis")
        if self.side not in ("left", "right"):
            raise ValueError(f"side must be 'left' or 'right', got {self.side!r}")


def together(script: list[Subgoal]) -> list[list[Subgoal]]:
    """``script`` cut into the groups of subgoals that run at once (chained by ``with_next``), each group's
    hands all different."""
    groups: list[list[Subgoal]] = []
    for i, g in enumerate(script):
        if i > 0 and script[i - 1].with_next:
            if g.side in {h.side for h in groups[-1]}:
                raise ValueError(f"subgoal {i} ({g.kind}, {g.side}) runs with the one before it but uses the same hand")
            groups[-1].append(g)
        else:
            groups.append([g])
    if script and script[-1].with_next:
        raise ValueError("the last subgoal has with_next but nothing follows it")
    return groups
