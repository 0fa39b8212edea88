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
from typing import TYPE_CHECKING, Any

import numpy as np

from datagen.lerobot_format import ACTION_KEY, IMAGE_KEY, ROBOT_TYPE, STATE_KEY, STREAM_QUEUE_FRAMES

if TYPE_CHECKING:
    import torch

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


def _resize_batch(rgb_u8: torch.Tensor, side_px: int) -> np.ndarray:
    """``(N, 3, H, W)`` uint8 tensor → ``(N, side, side, 3)`` uint8 array, resized as :func:`resize_like_backbone`."""
    import torch
    import torch.nn.functional as F

    img = rgb_u8.float() / 255.0
    if tuple(img.shape[-2:]) != (side_px, side_px):
        img = F.interpolate(img, size=(side_px, side_px), mode="bilinear", antialias=True)
    return (img.permute(0, 2, 3, 1).clamp(0, 1) * 255.0).round().to(torch.uint8).numpy()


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
        streaming_encoding=True,  # encoded as added, no PNG per frame (datagen.lerobot_format's writer)
        encoder_queue_maxsize=STREAM_QUEUE_FRAMES,
    )
    from lerobot.datasets.video_utils import decode_video_frames

    bar = tqdm(
        total=len(source), desc=f"decoding {src.name} to {side_px}² frames", unit="frame", disable=not show_progress
    )
    tasks = list(source.meta.tasks.index)
    for ep_idx in range(source.meta.total_episodes):
        # One seek and one forward decode per episode (LeRobot's own decoder, so the pixels are those
        # ``source[i]`` returns); per-frame random access re-decodes from the last keyframe every time.
        ep = source.meta.episodes[ep_idx]
        rows = source.hf_dataset.select(range(int(ep["dataset_from_index"]), int(ep["dataset_to_index"])))
        timestamps = [float(t) for t in rows["timestamp"]]
        shift_s = float(ep[f"videos/{IMAGE_KEY}/from_timestamp"])
        rgb_u8 = decode_video_frames(
            source.root / source.meta.get_video_file_path(ep_idx, IMAGE_KEY),
            [shift_s + t for t in timestamps],
            source.tolerance_s,
            "pyav",
            return_uint8=True,
        )
        small_u8 = _resize_batch(rgb_u8, side_px)
        states, actions, task_index = rows[STATE_KEY], rows[ACTION_KEY], rows["task_index"]
        for j in range(len(timestamps)):
            out.add_frame(
                {
                    IMAGE_KEY: small_u8[j],
                    STATE_KEY: np.asarray(states[j], dtype=np.float32),
                    ACTION_KEY: np.asarray(actions[j], dtype=np.float32),
                    "task": tasks[int(task_index[j])],
                }
            )
        out.save_episode()
        bar.update(len(timestamps))
    out.finalize()
    bar.close()
    (partial / "okami").mkdir(exist_ok=True)
    for f in (src / "okami").iterdir():  # config, summary, episode log: what okami-eval reads the seeds from
        if f.is_file():
            shutil.copy2(f, partial / "okami" / f.name)
    (partial / MARKER).write_text(json.dumps({**_source_id(src), "image_size": side_px}))
    partial.replace(dst)
    return dst
