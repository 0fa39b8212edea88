"""The training copy of an ``okami-generate`` dataset: the camera video re-encoded once at the policy's
input side (H.264, every frame a keyframe, CRF 18), so lerobot-train's per-sample decoding and the
backbone's per-batch resize shrink with it.

Why: lerobot-train decodes a 224² AV1 frame per sample (~11 ms on this 2-core CPU) in a DataLoader
worker that shares the cores with the training step, and the backbone then resizes every batch to
112². (A PNG image dataset is slower still: LeRobot 0.6.1 decodes every image of the 20 rows an action
chunk reads.) The copy is made with LeRobot's own writer, so lerobot-train reads it like any dataset.
States, actions and tasks are copied unchanged; the images are resized as the backbone resizes them
(bilinear, antialiased), so a policy trained on the copy sees the pixels one fed the env's 224² frames
sees, up to H.264 at CRF 18 with 4:2:0 chroma (mean absolute error 2–5/255 against the decoded source
frames, measured at 112² on the 100-rollout drawer dataset).
"""

from __future__ import annotations

import json
import logging
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from datagen.lerobot_format import ACTION_KEY, IMAGE_KEY, ROBOT_TYPE, STATE_KEY

MARKER: str = "okami/frames.json"
"""Written last in a finished copy: the source it was decoded from and the image side."""


def resize_like_backbone(rgb_u8: np.ndarray, side_px: int) -> np.ndarray:
    """``(H, W, 3)`` uint8 → ``(side, side, 3)`` uint8, resized exactly as
    :class:`~policies.act_dinov2.modeling_act_dinov2.Dinov2FeatureMap` resizes a float image in [0, 1]."""
    import torch
    import torch.nn.functional as F

    if rgb_u8.shape[:2] == (side_px, side_px):
        return rgb_u8
    img = torch.from_numpy(np.ascontiguousarray(rgb_u8)).permute(2, 0, 1)[None].float() / 255.0
    img = F.interpolate(img, size=(side_px, side_px), mode="bilinear", antialias=True)
    return (img[0].permute(1, 2, 0).clamp(0, 1) * 255.0).round().to(torch.uint8).numpy()


def _source_id(src: Path) -> dict[str, Any]:
    info = json.loads((src / "meta" / "info.json").read_text())
    return {
        "source": str(src.resolve()),
        "total_frames": info["total_frames"],
        "total_episodes": info["total_episodes"],
    }


def is_decoded_copy(dst: Path, src: Path, side_px: int) -> bool:
    """Whether ``dst`` is a finished decoded copy of ``src`` at ``side_px`` (same frame and episode counts)."""
    m = Path(dst) / MARKER
    if not m.is_file():
        return False
    return json.loads(m.read_text()) == {**_source_id(Path(src)), "image_size": side_px}


def decoded_copy(src: Path, dst: Path, side_px: int, show_progress: bool = True) -> Path:
    """Write (or reuse) the decoded copy of dataset ``src`` at ``dst`` with ``side_px``² images.

    Built in ``<dst>.partial`` and renamed when finished, so an interrupted copy is never trained on;
    every file of ``okami/`` comes along (``config.json``, ``summary.json``, ``dataset_episodes.jsonl``:
    the task and the layout seeds ``okami-eval`` checks held-out layouts against). Raises ValueError
    naming ``src`` if it has no camera video feature.
    """
    from lerobot.configs.video import RGBEncoderConfig
    from lerobot.datasets.lerobot_dataset import LeRobotDataset
    from tqdm import tqdm

    src, dst = Path(src), Path(dst)
    if is_decoded_copy(dst, src, side_px):
        return dst
    info = json.loads((src / "meta" / "info.json").read_text())
    feats = info["features"]
    if feats.get(IMAGE_KEY, {}).get("dtype") != "video":
        raise ValueError(f"{src}/meta/info.json: no {IMAGE_KEY!r} video feature to decode")
    logging.getLogger("lerobot").setLevel(logging.WARNING)
    import datasets

    datasets.disable_progress_bars()
    import av

    av.logging.set_libav_level(av.logging.ERROR)
    source = LeRobotDataset(repo_id="okami/source", root=src, video_backend="pyav")
    features = {
        IMAGE_KEY: {"dtype": "video", "shape": (side_px, side_px, 3), "names": ["height", "width", "channels"]},
        STATE_KEY: {k: feats[STATE_KEY][k] for k in ("dtype", "shape", "names")},
        ACTION_KEY: {k: feats[ACTION_KEY][k] for k in ("dtype", "shape", "names")},
    }
    partial = dst.with_name(dst.name + ".partial")
    shutil.rmtree(partial, ignore_errors=True)
    shutil.rmtree(dst, ignore_errors=True)
    out = LeRobotDataset.create(
        "okami/decoded",
        fps=info["fps"],
        features=features,
        root=partial,
        robot_type=info.get("robot_type") or ROBOT_TYPE,
        use_videos=True,
        video_backend="pyav",
        rgb_encoder=RGBEncoderConfig(vcodec="h264", g=1, crf=18),
    )
    bar = tqdm(
        total=len(source), desc=f"decoding {src.name} to {side_px}² frames", unit="frame", disable=not show_progress
    )
    episode = None
    for i in range(len(source)):
        s = source[i]
        ep = int(s["episode_index"])
        if episode is not None and ep != episode:
            out.save_episode()
        episode = ep
        rgb = (s[IMAGE_KEY].permute(1, 2, 0).numpy() * 255.0).round().clip(0, 255).astype(np.uint8)
        out.add_frame(
            {
                IMAGE_KEY: resize_like_backbone(rgb, side_px),
                STATE_KEY: s[STATE_KEY].numpy(),
                ACTION_KEY: s[ACTION_KEY].numpy(),
                "task": s["task"],
            }
        )
        bar.update()
    if episode is not None:
        out.save_episode()
    out.finalize()
    bar.close()
    (partial / "okami").mkdir(exist_ok=True)
    for f in (src / "okami").iterdir():  # config, summary, episode log: what okami-eval reads the seeds from
        if f.is_file():
            shutil.copy2(f, partial / "okami" / f.name)
    (partial / MARKER).write_text(json.dumps({**_source_id(src), "image_size": side_px}))
    partial.replace(dst)
    return dst
