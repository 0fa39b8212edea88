"""ACT + DINOv2's configuration: the paper's defaults, registered with LeRobot, bad values refused."""

from __future__ import annotations

import pytest
from lerobot.configs import PreTrainedConfig

from policies.act_dinov2 import ACTDinov2Config


def test_defaults_are_the_papers_act_table():
    c = ACTDinov2Config()
    assert (c.kl_weight, c.chunk_size, c.dim_model, c.dim_feedforward) == (10.0, 60, 512, 3200)
    assert (c.optimizer_lr, c.optimizer_lr_backbone, c.temporal_ensemble_coeff) == (5e-5, 1e-5, 0.01)
    assert c.n_action_steps == 1 and c.backbone == "vits14" and c.backbone_hidden_size == 384
    assert c.image_size == 224 and c.tokens_per_side == 16
    assert c.pretrained_backbone_weights is None, "never downloads ACT's ResNet weights"


def test_registered_as_a_lerobot_policy_type():
    assert "act_dinov2" in PreTrainedConfig.get_known_choices()
    assert PreTrainedConfig.get_choice_class("act_dinov2") is ACTDinov2Config


@pytest.mark.parametrize(
    ("kw", "match"), [({"backbone": "vitg"}, "backbone must be one of"), ({"image_size": 100}, "multiple of 14")]
)
def test_bad_values_are_refused(kw, match):
    with pytest.raises(ValueError, match=match):
        ACTDinov2Config(**kw)
