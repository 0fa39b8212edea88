"""Pre/post-processors of ACT + DINOv2: ACT's own (batching, device, state/action normalisation with the
dataset's statistics); images pass unnormalised, the backbone normalises them as DINOv2 expects."""

from __future__ import annotations

from typing import Any

import torch
from lerobot.policies.act.processor_act import make_act_pre_post_processors

from policies.act_dinov2.configuration_act_dinov2 import ACTDinov2Config


def make_act_dinov2_pre_post_processors(
    config: ACTDinov2Config, dataset_stats: dict[str, dict[str, torch.Tensor]] | None = None
) -> tuple[Any, Any]:
    """LeRobot finds this by name (``make_<policy type>_pre_post_processors``)."""
    return make_act_pre_post_processors(config, dataset_stats)
