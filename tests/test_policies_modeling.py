"""ACT + DINOv2's policy: training lowers the loss, save/load keeps the actions, temporal ensembling as
ACT defines it, and backbone weights from a Hugging Face folder or a .pth (or a clear error)."""

from __future__ import annotations

import logging

import pytest
import torch
from conftest import TINY_POLICY
from lerobot.configs.types import FeatureType, PolicyFeature

from policies.act_dinov2 import ACTDinov2Config
from policies.act_dinov2.modeling_act_dinov2 import (
    ACTDinov2Policy,
    BackboneWeightsError,
    load_dinov2,
    official_to_transformers,
)

FEATURES = {
    "input_features": {
        "observation.images.robotview": PolicyFeature(FeatureType.VISUAL, (3, 64, 64)),
        "observation.state": PolicyFeature(FeatureType.STATE, (26,)),
    },
    "output_features": {"action": PolicyFeature(FeatureType.ACTION, (26,))},
}


def _cfg(**kw) -> ACTDinov2Config:
    return ACTDinov2Config(**{**TINY_POLICY, **FEATURES, "device": "cpu", **kw})  # type: ignore[arg-type]


def _obs(seed: int, n: int = 1) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    return {
        "observation.images.robotview": torch.rand(n, 3, 64, 64, generator=g),
        "observation.state": torch.randn(n, 26, generator=g),
    }


def test_the_image_goes_through_dinov2_patch_tokens():
    p = ACTDinov2Policy(_cfg())
    fm = p.model.backbone(torch.rand(2, 3, 64, 64))["feature_map"]
    assert fm.shape == (2, 96, 4, 4), "56² after resizing → 4×4 patches of 14 px, 96 channels (tiny)"
    assert type(p.model.backbone.dinov2).__name__ == "Dinov2Model"


def test_fifty_steps_on_a_generated_dataset_lower_the_loss(generated_drawer):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from lerobot.utils.feature_utils import dataset_to_policy_features

    from policies.act_dinov2.processor_act_dinov2 import make_act_dinov2_pre_post_processors

    out, _ = generated_drawer
    torch.manual_seed(0)
    chunk = TINY_POLICY["chunk_size"]
    meta = LeRobotDataset(repo_id="okami/drawer", root=out, video_backend="pyav").meta
    feats = dataset_to_policy_features(meta.features)
    cfg = ACTDinov2Config(
        **TINY_POLICY,
        input_features={k: v for k, v in feats.items() if k != "action"},
        output_features={"action": feats["action"]},
        device="cpu",
    )
    ds = LeRobotDataset(
        "okami/drawer",
        root=out,
        video_backend="pyav",
        delta_timestamps={"action": [i / meta.fps for i in range(chunk)]},
    )
    pre, _ = make_act_dinov2_pre_post_processors(cfg, meta.stats)
    policy = ACTDinov2Policy(cfg)
    opt = torch.optim.AdamW(policy.parameters(), lr=1e-3)
    loader = torch.utils.data.DataLoader(ds, batch_size=16, shuffle=True, generator=torch.Generator().manual_seed(0))
    held = pre(next(iter(loader)))

    def held_l1() -> float:
        with torch.no_grad():
            torch.manual_seed(1)
            return float(policy.forward(held)[1]["l1_loss"])

    before = held_l1()
    steps = 0
    while steps < 50:
        for batch in loader:
            loss, _ = policy.forward(pre(batch))
            opt.zero_grad()
            loss.backward()
            opt.step()
            steps += 1
            if steps == 50:
                break
    assert held_l1() < 0.6 * before


def test_save_and_load_give_identical_actions(tmp_path):
    p = ACTDinov2Policy(_cfg()).eval()
    p.save_pretrained(tmp_path)
    q = ACTDinov2Policy.from_pretrained(tmp_path, config=ACTDinov2Config.from_pretrained(tmp_path)).eval()
    assert q.config.backbone_init == p.config.backbone_init and q.config.backbone_init.startswith("random")
    for t in range(3):
        torch.testing.assert_close(p.select_action(_obs(t)), q.select_action(_obs(t)), rtol=0, atol=0)


def test_temporal_ensembling_matches_a_hand_computation():
    m = 0.5
    p = ACTDinov2Policy(_cfg(temporal_ensemble_coeff=m)).eval()
    chunks = [p.predict_action_chunk(_obs(t))[0] for t in range(4)]  # (chunk, 26) each, deterministic in eval
    p.reset()
    for t in range(4):
        got = p.select_action(_obs(t))[0]
        w = torch.exp(-m * torch.arange(t + 1, dtype=torch.float32))  # w_0 for the oldest prediction
        want = sum(w[j] * chunks[j][t - j] for j in range(t + 1)) / w.sum()
        torch.testing.assert_close(got, want, rtol=1e-5, atol=1e-5)


def test_random_initialisation_is_said_loudly(caplog):
    with caplog.at_level(logging.WARNING):
        p = ACTDinov2Policy(_cfg())
    assert "RANDOMLY INITIALISED" in caplog.text and p.config.backbone_init.startswith("random")
    assert not p.backbone_pretrained


def _tiny_dinov2():
    from transformers import Dinov2Config, Dinov2Model

    torch.manual_seed(0)
    return Dinov2Model(
        Dinov2Config(hidden_size=96, num_hidden_layers=2, num_attention_heads=2, mlp_ratio=2, image_size=56)
    )


def test_weights_from_a_hugging_face_folder(tmp_path):
    src = _tiny_dinov2()
    src.save_pretrained(tmp_path / "dinov2")
    p = ACTDinov2Policy(_cfg(backbone_weights=str(tmp_path / "dinov2")))
    assert p.backbone_pretrained and p.config.backbone_init == f"pretrained:{tmp_path / 'dinov2'}"
    assert p.config.backbone_weights is None, "a checkpoint carries the weights itself"
    for k, v in src.state_dict().items():
        torch.testing.assert_close(p.model.backbone.dinov2.state_dict()[k], v)


def _to_official(sd: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """transformers' layout → the official release's (the inverse of the code under test, by hand)."""
    out = {
        "cls_token": sd["embeddings.cls_token"],
        "mask_token": sd["embeddings.mask_token"],
        "pos_embed": sd["embeddings.position_embeddings"],
        "patch_embed.proj.weight": sd["embeddings.patch_embeddings.projection.weight"],
        "patch_embed.proj.bias": sd["embeddings.patch_embeddings.projection.bias"],
        "norm.weight": sd["layernorm.weight"],
        "norm.bias": sd["layernorm.bias"],
    }
    for i in range(2):
        h = f"encoder.layer.{i}."
        for kind in ("weight", "bias"):
            qkv = [sd[f"{h}attention.{n}_proj.{kind}"] for n in ("q", "k", "v")]
            out[f"blocks.{i}.attn.qkv.{kind}"] = torch.cat(qkv, 0)
            out[f"blocks.{i}.attn.proj.{kind}"] = sd[f"{h}attention.o_proj.{kind}"]
            for n in ("norm1", "norm2", "mlp.fc1", "mlp.fc2"):
                out[f"blocks.{i}.{n}.{kind}"] = sd[f"{h}{n}.{kind}"]
        out[f"blocks.{i}.ls1.gamma"] = sd[f"{h}layer_scale1.lambda1"]
        out[f"blocks.{i}.ls2.gamma"] = sd[f"{h}layer_scale2.lambda1"]
    return out


def test_weights_from_a_pth_in_either_layout(tmp_path):
    src = _tiny_dinov2()
    x = torch.rand(1, 3, 56, 56)
    want = src(pixel_values=x).last_hidden_state
    legacy = {
        k.replace(".attention.q_proj.", ".attention.attention.query.")
        .replace(".attention.k_proj.", ".attention.attention.key.")
        .replace(".attention.v_proj.", ".attention.attention.value.")
        .replace(".attention.o_proj.", ".attention.output.dense."): v
        for k, v in src.state_dict().items()
    }  # noqa: E501
    layouts = {"hf.pth": src.state_dict(), "hf4.pth": legacy, "official.pth": _to_official(src.state_dict())}
    for name, sd in layouts.items():
        torch.save(sd, tmp_path / name)
        model, prov = load_dinov2(tmp_path / name, "tiny")
        assert prov.startswith("pretrained:")
        torch.testing.assert_close(model(pixel_values=x).last_hidden_state, want)
    assert set(official_to_transformers(_to_official(src.state_dict()))) == set(src.state_dict())


def test_bad_weights_paths_say_what_is_wrong(tmp_path):
    with pytest.raises(BackboneWeightsError, match="no such file"):
        load_dinov2(tmp_path / "nope.pth", "tiny")
    (tmp_path / "empty").mkdir()
    with pytest.raises(BackboneWeightsError, match="without config.json"):
        load_dinov2(tmp_path / "empty", "tiny")
    (tmp_path / "junk.pth").write_bytes(b"not a checkpoint")
    with pytest.raises(BackboneWeightsError, match="not a torch checkpoint"):
        load_dinov2(tmp_path / "junk.pth", "tiny")
    _tiny_dinov2().save_pretrained(tmp_path / "small")
    with pytest.raises(BackboneWeightsError, match="hidden size 96, but backbone='vits14' needs 384"):
        load_dinov2(tmp_path / "small", "vits14")
