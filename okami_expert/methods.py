"""OKAMI's object-aware retargeting and the ORION baseline, as two settings of one expert.

The OKAMI paper's ORION baseline follows the centroid of the human's finger keypoints with position-only
IK; OKAMI retargets the whole arm (pink on the human's palm, upper-arm and forearm poses) and the palm's
orientation, carries a held object along the demo object's path in the robot's actual grasp, and checks
before the episode starts that later steps are in reach. Each difference is one named field here, so
:class:`~okami_expert.expert.OkamiExpert` asks what a method does instead of which method it is.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class RetargetingMethod:
    """What one retargeting method does; see :data:`OKAMI` and :data:`ORION`."""

    name: str
    palm_costs: tuple[float, float]
    """(position, orientation) weights of the palm task in the per-control-step IK."""
    palm_at_finger_centroid: bool
    """The palm path is the centroid of the finger keypoints (else the hand frame at the palm centre,
    with the grasp placed where the Inspire holds the object)."""
    keeps_robot_palm_orientation: bool
    """The warped palm path keeps the robot palm's orientation at the step's start (position-only)."""
    retargets_body: bool
    """The arm posture along a step comes from the human's arm (body retargeting with pink)."""
    carries_in_hand: bool
    """A held object follows the demo object's path in the robot's actual grasp (object-centric carry)."""
    checks_later_reach: bool
    """Before the first step, the ends of later free-hand steps are checked for reach (mirror plan if not)."""


OKAMI = RetargetingMethod(
    "okami",
    palm_costs=(1.0, 0.08),
    palm_at_finger_centroid=False,
    keeps_robot_palm_orientation=False,
    retargets_body=True,
    carries_in_hand=True,
    checks_later_reach=True,
)
ORION = RetargetingMethod(
    "orion",
    palm_costs=(1.0, 0.0),
    palm_at_finger_centroid=True,
    keeps_robot_palm_orientation=True,
    retargets_body=False,
    carries_in_hand=False,
    checks_later_reach=False,
)
METHODS: dict[str, RetargetingMethod] = {m.name: m for m in (OKAMI, ORION)}
