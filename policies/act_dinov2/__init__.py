"""ACT with a DINOv2 image encoder, as a LeRobot policy plugin (``--policy.type=act_dinov2``).

LeRobot's split: :mod:`.configuration_act_dinov2` (the config, registered with LeRobot on import),
:mod:`.modeling_act_dinov2` (the policy: LeRobot's ACT with its ResNet swapped for DINOv2) and
:mod:`.processor_act_dinov2` (ACT's pre/post-processors). Importing this package registers the type;
the ``lerobot_policy_okami`` distribution imports it from LeRobot's third-party plugin discovery.
"""

from policies.act_dinov2.configuration_act_dinov2 import BACKBONES, ACTDinov2Config

__all__ = ["BACKBONES", "ACTDinov2Config"]
