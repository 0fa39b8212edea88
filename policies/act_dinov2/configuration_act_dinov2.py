"""The configuration of ACT + DINOv2: LeRobot's ``ACTConfig`` with the OKAMI paper's defaults and a DINOv2
backbone in place of the ResNet (which ``ACTConfig.__post_init__`` would insist on)."""

from __future__ import annotations

from dataclasses import dataclass, field

from lerobot.configs import NormalizationMode, PreTrainedConfig
from lerobot.policies.act.configuration_act import ACTConfig

POLICY_TYPE: str = "act_dinov2"

BACKBONES: dict[str, dict[str, int]] = {
    "vits14": {"hidden_size": 384, "num_hidden_layers": 12, "num_attention_heads": 6, "mlp_ratio": 4},
    "tiny": {"hidden_size": 96, "num_hidden_layers": 2, "num_attention_heads": 2, "mlp_ratio": 2},
}
"""DINOv2-architecture ViTs by name: ``vits14`` is DINOv2 ViT-S/14 (facebook/dinov2-small's shape), ``tiny`` a
two-layer one for CPU tests and smoke runs. Both use 14-pixel patches."""
PATCH_PX: int = 14


@PreTrainedConfig.register_subclass(POLICY_TYPE)
@dataclass
class ACTDinov2Config(ACTConfig):
    """ACT (CVAE transformer, action chunking, temporal ensembling) whose image encoder is DINOv2.

    Defaults are the OKAMI paper's ACT table: KL weight 10, chunk 60, hidden 512, feed-forward 3200,
    lr 5e-5 (backbone 1e-5), temporal ensembling 0.01 (so one action per query). The camera images are
    resized to ``image_size`` (a multiple of 14) and normalised with ImageNet statistics inside the
    backbone, as DINOv2 was trained; a 224² image gives 16×16 patch tokens of ``hidden_size`` channels.
    """

    chunk_size: int = 60
    n_action_steps: int = 1
    dim_model: int = 512
    dim_feedforward: int = 3200
    kl_weight: float = 10.0
    temporal_ensemble_coeff: float | None = 0.01
    optimizer_lr: float = 5e-5
    optimizer_lr_backbone: float = 1e-5
    pretrained_backbone_weights: str | None = None  # ACT's ResNet weights: unused, never downloaded
    normalization_mapping: dict[str, NormalizationMode] = field(
        default_factory=lambda: {
            "VISUAL": NormalizationMode.IDENTITY,  # the backbone applies DINOv2's own (ImageNet) normalisation
            "STATE": NormalizationMode.MEAN_STD,
            "ACTION": NormalizationMode.MEAN_STD,
        }
    )

    backbone: str = "vits14"
    """DINOv2 architecture, a key of ``BACKBONES``."""
    image_size: int = 224
    """Side of the square image the backbone sees, pixels (a multiple of 14)."""
    backbone_weights: str | None = None
    """A local DINOv2 checkpoint: a Hugging Face folder (config.json + model.safetensors, e.g.
    facebook/dinov2-small) or a .pth state dict (transformers' layout or the official DINOv2 release's).
    None: randomly initialised, trained from scratch (weights cannot be downloaded here)."""
    freeze_backbone: bool = False
    backbone_init: str | None = None
    """Provenance, filled in when the policy is built and saved with every checkpoint: ``"pretrained:
    <path>"`` or ``"random (no --backbone-weights: trained from scratch)"``."""

    def __post_init__(self) -> None:
        super().__post_init__()  # ACT's checks (its ResNet field keeps its default and is never built)
        if self.backbone not in BACKBONES:
            raise ValueError(f"backbone must be one of {sorted(BACKBONES)}; got {self.backbone!r}")
        if self.image_size < PATCH_PX or self.image_size % PATCH_PX:
            raise ValueError(f"image_size must be a positive multiple of {PATCH_PX} pixels; got {self.image_size}")

    @property
    def backbone_hidden_size(self) -> int:
        return BACKBONES[self.backbone]["hidden_size"]

    @property
    def tokens_per_side(self) -> int:
        return self.image_size // PATCH_PX
