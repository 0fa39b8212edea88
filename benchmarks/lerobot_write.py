"""Writing a run's LeRobot dataset, lerobot's default way against the streaming encoder, in one run.

    .venv/bin/python benchmarks/lerobot_write.py /tmp/g            # an okami-generate --out folder
    .venv/bin/python benchmarks/lerobot_write.py /tmp/g --repeats 2 --json out/write.json

Reads the run's stored episodes (``<out>/okami/episodes/*.h5``, what ``--resume`` rebuilds the dataset
from) and writes them with :class:`datagen.lerobot_format.LeRobotWriter` into a temporary folder, once
each way per repeat, alternating: ``png`` (lerobot's default: a PNG per frame, reloaded for the episode's
statistics, then encoded) and ``streaming`` (encoded as added; the writer's default). Prints the wall
times, their ratio, and checks that both datasets hold every frame and decode to the same pixels.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def write(episodes, out: Path, cfg: dict, streaming: bool) -> float:
    """Wall seconds to write ``episodes`` into a new dataset at ``out``."""
    from datagen.lerobot_format import LeRobotWriter
    from okami_envs.env import OkamiEnv
    from okami_envs.tasks import TASKS

    t = time.perf_counter()
    w = LeRobotWriter(
        out,
        cfg["task"],
        TASKS[cfg["task"]].instruction,
        OkamiEnv.control_freq_hz,
        int(cfg["image_size"]),
        bool(cfg["depth"]),
        streaming=streaming,
    )
    for e in episodes:
        w.add(e)
    w.close()
    return time.perf_counter() - t


def main(argv: list[str] | None = None) -> int:
    from datagen import store
    from datagen.lerobot_format import IMAGE_KEY, repo_id

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", type=Path, help="an okami-generate --out folder")
    p.add_argument("--repeats", type=int, default=1)
    p.add_argument("--json", type=Path, default=None)
    args = p.parse_args(argv)

    paths = sorted(store.episodes_dir(args.run).glob("*.h5"))
    if not paths:
        raise SystemExit(f"{store.episodes_dir(args.run)}: no stored episodes (*.h5) to write")
    cfg = json.loads((store.okami_dir(args.run) / "config.json").read_text())["data_settings"]
    episodes = [store.read_data(p) for p in paths]
    frames = sum(len(e) for e in episodes)
    times: dict[str, list[float]] = {"png": [], "streaming": []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.repeats):
            for mode in times:
                times[mode].append(write(episodes, Path(tmp) / f"{mode}{r}", cfg, mode == "streaming"))
        from lerobot.datasets.lerobot_dataset import LeRobotDataset

        a, b = (LeRobotDataset(repo_id(cfg["task"]), root=Path(tmp) / f"{m}0", video_backend="pyav") for m in times)
        same = a.num_frames == b.num_frames == frames
        worst = 0.0
        for i in np.linspace(0, frames - 1, 12).round().astype(int):
            x, y = a[int(i)], b[int(i)]
            for key in (k for k in x if k.startswith(IMAGE_KEY)):  # the camera and its depth, if stored
                worst = max(worst, float((x[key] - y[key]).abs().max()))
    png, stream = float(np.mean(times["png"])), float(np.mean(times["streaming"]))
    print(f"{len(episodes)} episodes, {frames} frames ({cfg['image_size']}² RGB{' + depth' if cfg['depth'] else ''})")
    for mode, ts in times.items():
        print(f"  {mode:9s} " + ", ".join(f"{t:.1f} s" for t in ts))
    print(
        f"  streaming / png: {stream / png:.2f} of the time; every frame in both: {same}; "
        f"largest difference at 12 frames: {worst:.3g} (RGB in 0-1, depth in mm)"
    )
    if args.json:
        from okami_envs.cli import write_json

        write_json(
            args.json,
            {
                "episodes": len(episodes),
                "frames": frames,
                "times_s": times,
                "same_frames": same,
                "max_diff": worst,
            },
        )
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
