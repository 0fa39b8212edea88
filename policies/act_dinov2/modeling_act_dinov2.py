"""ACT + DINOv2: LeRobot's ``ACTPolicy`` (CVAE transformer, chunking, temporal ensembling, loss, save/load)
with its ResNet feature map replaced by DINOv2's patch tokens (transformers' ``Dinov2Model``)."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import torch
from lerobot.policies.act.modeling_act import ACTPolicy
from torch import nn
from torch.nn import functional as F

from policies.act_dinov2.configuration_act_dinov2 import BACKBONES, PATCH_PX, POLICY_TYPE, ACTDinov2Config

log = logging.getLogger(__name__)

IMAGENET_MEAN: tuple[float, float, float] = (0.485, 0.456, 0.406)
IMAGENET_STD: tuple[float, float, float] = (0.229, 0.224, 0.225)
RANDOM_INIT_WARNING: str = (
    "DINOv2 backbone RANDOMLY INITIALISED: no backbone weights were given (they cannot be downloaded here), so "
    "it is trained from scratch. Pass --backbone-weights PATH (a Hugging Face folder such as facebook/dinov2-small, "
    "or a .pth) for the pretrained encoder the OKAMI paper used."
)


class BackboneWeightsError(ValueError):
    """A ``backbone_weights`` path that is missing or holds no DINOv2 of the configured shape."""


class Dinov2FeatureMap(nn.Module):
    """Images (B, 3, H, W) in [0, 1] → DINOv2 patch tokens as a feature map (B, C, h, w), the shape ACT's
    ResNet gave: ``{"feature_map": ...}``. Resizes to ``image_size`` and normalises with ImageNet stats."""

    def __init__(self, config: ACTDinov2Config) -> None:
        super().__init__()
        from transformers import Dinov2Config, Dinov2Model

        self.image_size = config.image_size
        if config.backbone_weights:
            self.dinov2, provenance = load_dinov2(config.backbone_weights, config.backbone)
        else:
            shape: dict[str, Any] = dict(BACKBONES[config.backbone])
            hf = Dinov2Config(**shape, patch_size=PATCH_PX, image_size=config.image_size)
            self.dinov2 = Dinov2Model(hf)
            provenance = "random (no --backbone-weights: trained from scratch)"
        self.provenance = provenance
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1), persistent=False)
        if config.freeze_backbone:
            self.dinov2.requires_grad_(False)

    def forward(self, img: torch.Tensor) -> dict[str, torch.Tensor]:
        if img.shape[-2:] != (self.image_size, self.image_size):
            img = F.interpolate(img, size=(self.image_size, self.image_size), mode="bilinear", antialias=True)
        x = (img - self.mean) / self.std  # type: ignore[operator]  # buffers
        tokens = self.dinov2(pixel_values=x).last_hidden_state[:, 1:]  # drop the CLS token
        n = self.image_size // PATCH_PX
        return {"feature_map": tokens.transpose(1, 2).reshape(tokens.shape[0], -1, n, n)}


class ACTDinov2Policy(ACTPolicy):
    """LeRobot's ACT with a DINOv2 encoder. Everything but the backbone and its input projection is ACT's."""

    config_class = ACTDinov2Config
    name = POLICY_TYPE

    def __init__(self, config: ACTDinov2Config, **kwargs: Any) -> None:
        super().__init__(config, **kwargs)  # builds ACT with an untrained ResNet (ACT's own), replaced here
        fresh = config.backbone_init is None
        if fresh and not config.backbone_weights:
            log.warning(RANDOM_INIT_WARNING)
        self.model.backbone = Dinov2FeatureMap(config)
        self.model.encoder_img_feat_input_proj = nn.Conv2d(config.backbone_hidden_size, config.dim_model, 1)
        if fresh:
            config.backbone_init = self.model.backbone.provenance
        config.backbone_weights = None  # loaded; a checkpoint carries them itself (provenance: backbone_init)

    @property
    def backbone_pretrained(self) -> bool:
        return bool(self.config.backbone_init and self.config.backbone_init.startswith("pretrained"))


def load_dinov2(path: str | Path, backbone: str):
    """A transformers ``Dinov2Model`` from a local checkpoint; returns it and its provenance string. Raises
    :class:`BackboneWeightsError` naming the path when it is missing, unreadable or of another shape."""
    from transformers import Dinov2Config, Dinov2Model

    p = Path(path).expanduser()
    want = BACKBONES[backbone]["hidden_size"]
    if not p.exists():
        raise BackboneWeightsError(f"backbone weights {p}: no such file or folder")
    if p.is_dir():
        if not (p / "config.json").is_file():
            raise BackboneWeightsError(
                f"backbone weights {p}: a folder without config.json (expected a Hugging Face DINOv2 folder)"
            )
        try:
            model = Dinov2Model.from_pretrained(p, local_files_only=True)
        except (OSError, ValueError, KeyError) as e:
            raise BackboneWeightsError(f"backbone weights {p}: not a loadable DINOv2 folder ({e})") from e
        if model.config.hidden_size != want:
            raise BackboneWeightsError(
                f"backbone weights {p}: hidden size {model.config.hidden_size}, but backbone={backbone!r} needs {want}"
            )
        return model, f"pretrained:{p}"
    try:
        sd = torch.load(p, map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises a variety of errors for a file that is not a checkpoint
        raise BackboneWeightsError(f"backbone weights {p}: not a torch checkpoint ({type(e).__name__}: {e})") from e
    for key in ("model", "state_dict", "teacher"):
        if isinstance(sd, dict) and key in sd and isinstance(sd[key], dict):
            sd = sd[key]
    if not isinstance(sd, dict) or not sd:
        raise BackboneWeightsError(f"backbone weights {p}: holds no state dict")
    if "blocks.0.attn.qkv.weight" in sd:
        sd = official_to_transformers(sd)
    sd = {_current_name(k): v for k, v in sd.items()}
    pos = sd.get("embeddings.position_embeddings")
    if pos is None:
        raise BackboneWeightsError(f"backbone weights {p}: no DINOv2 position embeddings (not a DINOv2 state dict)")
    n_layers = 1 + max(int(k.split(".")[2]) for k in sd if k.startswith("encoder.layer."))
    side = int(round((pos.shape[1] - 1) ** 0.5))
    hidden = int(pos.shape[2])
    if hidden != want:
        raise BackboneWeightsError(
            f"backbone weights {p}: hidden size {hidden}, but backbone={backbone!r} needs {want}"
        )
    shape: dict[str, Any] = dict(BACKBONES[backbone], num_hidden_layers=n_layers)
    model = Dinov2Model(Dinov2Config(**shape, patch_size=PATCH_PX, image_size=side * PATCH_PX))
    missing, unexpected = model.load_state_dict(sd, strict=False)
    missing = [k for k in missing if "mask_token" not in k]
    if missing or unexpected:
        raise BackboneWeightsError(
            f"backbone weights {p}: does not fit DINOv2 {backbone} (missing {missing[:4]}, unexpected {unexpected[:4]})"
        )
    return model, f"pretrained:{p}"


LEGACY_NAMES: dict[str, str] = {
    ".attention.attention.query.": ".attention.q_proj.",
    ".attention.attention.key.": ".attention.k_proj.",
    ".attention.attention.value.": ".attention.v_proj.",
    ".attention.output.dense.": ".attention.o_proj.",
}
"""transformers 4's DINOv2 attention names (state dicts saved with it) → transformers 5's."""


def _current_name(key: str) -> str:
    for old, new in LEGACY_NAMES.items():
        key = key.replace(old, new)
    return key


def official_to_transformers(sd: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """Keys of the official DINOv2 release (``dinov2_vits14_pretrain.pth``) renamed to transformers 5's
    ``Dinov2Model`` layout, the fused qkv projection split into query, key and value (the renames of
    transformers' DINOv2 conversion script, with transformers 5's attention names)."""
    out: dict[str, torch.Tensor] = {}
    top = {
        "cls_token": "embeddings.cls_token",
        "mask_token": "embeddings.mask_token",
        "pos_embed": "embeddings.position_embeddings",
        "patch_embed.proj.weight": "embeddings.patch_embeddings.projection.weight",
        "patch_embed.proj.bias": "embeddings.patch_embeddings.projection.bias",
        "norm.weight": "layernorm.weight",
        "norm.bias": "layernorm.bias",
    }
    block = {
        "norm1": "norm1",
        "norm2": "norm2",
        "attn.proj": "attention.o_proj",
        "mlp.fc1": "mlp.fc1",
        "mlp.fc2": "mlp.fc2",
    }
    for k, v in sd.items():
        if k in top:
            out[top[k]] = v
            continue
        if not k.startswith("blocks."):
            continue
        _, i, rest = k.split(".", 2)
        pre = f"encoder.layer.{i}."
        if rest.startswith("attn.qkv."):
            kind = rest.rsplit(".", 1)[1]
            q, kk, vv = v.chunk(3, dim=0)
            for name, part in (("q_proj", q), ("k_proj", kk), ("v_proj", vv)):
                out[f"{pre}attention.{name}.{kind}"] = part
        elif rest in ("ls1.gamma", "ls2.gamma"):
            out[f"{pre}layer_scale{rest[2]}.lambda1"] = v
        else:
            mod, kind = rest.rsplit(".", 1)
            if mod in block:
                out[f"{pre}{block[mod]}.{kind}"] = v
    return out
