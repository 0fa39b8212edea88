"""The LeRobotDataset v3 of a run, written with lerobot's own API into the run's ``--out`` folder (the
dataset's ``root``): images video-encoded as they are added (lerobot's streaming encoder), fps = the control
rate, feature names = the 26 action names.

lerobot creates a dataset only in a folder that does not exist yet, and a dataset is readable only once
``finalize()`` has written its parquet footers; so it is built in ``<out>/okami/.lerobot_partial`` and
its ``meta/``, ``data/`` and ``videos/`` are moved into ``<out>`` when it is finalised. A killed run
leaves no half dataset in ``<out>``: the episode store (:mod:`datagen.store`) has its episodes, and
``--resume`` builds the dataset again from it.
"""

from __future__ import annotations

import json
import logging
import os
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from datagen.episode import EpisodeData

IMAGE_KEY: str = "observation.images.robotview"
DEPTH_KEY: str = "observation.images.robotview_depth"
STATE_KEY: str = "observation.state"
ACTION_KEY: str = "action"
ROBOT_TYPE: str = "gr1_inspire"
PARTS: tuple[str, ...] = ("meta", "data", "videos")
"""What lerobot writes under a dataset's root."""
STREAM_QUEUE_FRAMES: int = 0
"""lerobot's streaming encoder's frame queue per camera: 0, unbounded. Frames are encoded as they are added
(no PNG per frame, statistics over every frame), but a full queue *drops* the frame (back-pressure for a live
camera); stored episodes are fed faster than the encoder runs, and none may be lost. So a whole episode's
frames may wait at once: 400 frames of 224² RGB + float32 depth are 140 MB."""


def repo_id(task: str) -> str:
    """The repo id a run's dataset is created under (any id loads it with ``root=``)."""
    return f"okami/{task}"


def features(image_size: int, depth: bool) -> dict[str, dict[str, Any]]:
    from okami_envs.robot import ACTION_NAMES

    names = list(ACTION_NAMES)
    f: dict[str, dict[str, Any]] = {
        IMAGE_KEY: {"dtype": "video", "shape": (image_size, image_size, 3), "names": ["height", "width", "channels"]},
        STATE_KEY: {"dtype": "float32", "shape": (len(names),), "names": names},
        ACTION_KEY: {"dtype": "float32", "shape": (len(names),), "names": names},
    }
    if depth:
        f[DEPTH_KEY] = {
            "dtype": "video",
            "shape": (image_size, image_size, 1),
            "names": ["height", "width", "channels"],
            "info": {"is_depth_map": True},
        }
    return f


def remove(out: Path) -> None:
    """Delete the run's dataset (finalised or partial), e.g. before ``--resume`` writes it again."""
    for part in PARTS:
        shutil.rmtree(Path(out) / part, ignore_errors=True)
    shutil.rmtree(_partial(out), ignore_errors=True)
    (Path(out) / "okami" / "dataset_episodes.jsonl").unlink(missing_ok=True)


def _partial(out: Path) -> Path:
    return Path(out) / "okami" / ".lerobot_partial"


class LeRobotWriter:
    """Episodes in, in the order given (the run feeds them in seed order); :meth:`close` finalises.
    ``streaming``: lerobot's streaming encoder (the default); False writes lerobot's default way (a PNG per
    frame, reloaded for the statistics, then encoded), kept for ``benchmarks/lerobot_write.py``."""

    def __init__(
        self, out: Path, task: str, instruction: str, fps: int, image_size: int, depth: bool, streaming: bool = True
    ) -> None:
        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        logging.getLogger("lerobot").setLevel(logging.WARNING)
        os.environ.setdefault("SVT_LOG", "1")  # SVT-AV1: errors only, not its per-video configuration banner
        import av
        import datasets

        av.logging.set_libav_level(av.logging.ERROR)  # lerobot hands logging back to libav's own (verbose) printer
        datasets.disable_progress_bars()  # a "Map" bar per episode would bury the run's own progress bar
        self.out, self.instruction, self.depth = Path(out), instruction, depth
        remove(self.out)
        self.ds = LeRobotDataset.create(
            repo_id(task),
            fps=fps,
            features=features(image_size, depth),
            root=_partial(self.out),
            robot_type=ROBOT_TYPE,
            use_videos=True,
            video_backend="pyav",
            streaming_encoding=streaming,
            encoder_queue_maxsize=STREAM_QUEUE_FRAMES,
        )
        self.rows: list[dict[str, Any]] = []

    def add(self, data: EpisodeData) -> None:
        for t in range(len(data)):
            frame: dict[str, Any] = {
                IMAGE_KEY: data.rgb[t],
                STATE_KEY: data.state[t],
                ACTION_KEY: data.action[t],
                "task": self.instruction,
            }
            if self.depth and data.depth is not None:
                frame[DEPTH_KEY] = data.depth[t][..., None]
            self.ds.add_frame(frame)
        self.ds.save_episode()
        self.rows.append({"episode_index": len(self.rows), "length": len(data), **data.meta})

    def close(self) -> Path:
        """Finalise the dataset and move it into ``out``; writes ``okami/dataset_episodes.jsonl`` (line i:
        LeRobot episode i's seed, success, metrics and the expert's step log)."""
        self.ds.finalize()
        src = _partial(self.out)
        for part in PARTS:
            if (src / part).exists():
                (src / part).replace(self.out / part)
        shutil.rmtree(src, ignore_errors=True)
        with open(self.out / "okami" / "dataset_episodes.jsonl", "w") as f:
            for r in self.rows:
                f.write(json.dumps(r, default=_jsonable) + "\n")
        return self.out


def _jsonable(x: Any) -> Any:
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(type(x))
