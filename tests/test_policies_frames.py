"""``policies.frames``: the decoded copy okami-train trains on holds the source dataset's frames, states,
actions and okami metadata, at the policy's input side, and is reused, not rebuilt."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
import torch.nn.functional as F

from policies import frames


def test_resize_matches_the_backbone_resize_up_to_rounding():
    rgb = np.random.default_rng(0).integers(0, 256, size=(224, 224, 3), dtype=np.uint8)
    out = frames.resize_like_backbone(rgb, 112)
    assert out.shape == (112, 112, 3) and out.dtype == np.uint8
    img = torch.from_numpy(rgb).permute(2, 0, 1)[None].float() / 255.0
    ref = F.interpolate(img, size=(112, 112), mode="bilinear", antialias=True)[0].permute(1, 2, 0).numpy()
    assert np.abs(out / 255.0 - ref).max() <= 0.5 / 255.0 + 1e-6
    assert frames.resize_like_backbone(out, 112) is out


def test_decoded_copy_holds_the_source_frames(generated_drawer, tmp_path):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    src = generated_drawer[0]
    dst = frames.decoded_copy(src, tmp_path / "frames", 56, show_progress=False)
    a = LeRobotDataset("okami/a", root=src, video_backend="pyav")
    b = LeRobotDataset("okami/b", root=dst, video_backend="pyav")
    assert len(a) == len(b) and a.num_episodes == b.num_episodes
    assert tuple(b.meta.features[frames.IMAGE_KEY]["shape"]) == (56, 56, 3)
    for i in (0, len(a) // 2, len(a) - 1):
        sa, sb = a[i], b[i]
        assert int(sa["episode_index"]) == int(sb["episode_index"]) and sa["task"] == sb["task"]
        assert torch.equal(sa[frames.STATE_KEY], sb[frames.STATE_KEY])
        assert torch.equal(sa[frames.ACTION_KEY], sb[frames.ACTION_KEY])
        rgb = (sa[frames.IMAGE_KEY].permute(1, 2, 0).numpy() * 255).round().astype(np.uint8)
        want = frames.resize_like_backbone(rgb, 56).astype(int)
        got = (sb[frames.IMAGE_KEY].permute(1, 2, 0).numpy() * 255).round().astype(int)
        assert got.shape == (56, 56, 3) and np.abs(got - want).mean() < 5.0, (
            "H.264 at CRF 18, 4:2:0 chroma: 2–5/255 off"
        )
    for name in ("config.json", "summary.json", "dataset_episodes.jsonl"):
        assert (dst / "okami" / name).read_bytes() == (src / "okami" / name).read_bytes()
    assert not (tmp_path / "frames.partial").exists()

    stamp = (dst / frames.MARKER).stat().st_mtime_ns
    assert frames.decoded_copy(src, dst, 56, show_progress=False) == dst
    assert (dst / frames.MARKER).stat().st_mtime_ns == stamp, "a finished copy is reused"
    assert not frames.is_decoded_copy(dst, src, 112), "another side is another copy"


def test_a_dataset_without_video_is_refused_naming_its_info_file(tmp_path):
    (tmp_path / "meta").mkdir()
    info = {"fps": 20, "total_frames": 1, "total_episodes": 1, "features": {"observation.state": {"dtype": "float32"}}}
    (tmp_path / "meta" / "info.json").write_text(json.dumps(info))
    with pytest.raises(ValueError, match=r"meta/info.json: no 'observation.images.robotview' video feature"):
        frames.decoded_copy(tmp_path, tmp_path / "frames", 56, show_progress=False)
