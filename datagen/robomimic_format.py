"""The robomimic-style HDF5 of a run, ``<out>/robomimic.hdf5``::

    data                      attrs: total = num_samples (frames), env_args (JSON), model_file (the scene's MJCF,
                              one for every demo: robomimic keeps it per demo)
      demo_N                  attrs: num_samples, seed, success, metrics (JSON)
        obs/robotview_rgb     (T, S, S, 3) uint8 head camera
        obs/robotview_depth   (T, S, S) float32 metres (with --depth)
        obs/joint_states      (T, 26) float32 measured joints and hand closures (the OKAMI release's name)
        actions               (T, 26) float32
        states                (T, n) float64 flattened MuJoCo state (``OkamiEnv.set_state`` replays it)
        rewards, dones        (T,)

Built from the episode store at the end of a run (copying its compressed chunks), to a temporary name,
then renamed.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import h5py

from datagen import store

FILE_NAME: str = "robomimic.hdf5"

_OBS = {"rgb": "obs/robotview_rgb", "depth": "obs/robotview_depth", "state": "obs/joint_states"}
_TOP = {"action": "actions", "sim_state": "states", "reward": "rewards", "done": "dones"}


def write_robomimic(out: Path, seeds: Iterable[int], env_args: dict[str, Any], model_xml: str) -> Path:
    """``seeds``' stored episodes, in that order, as ``demo_0`` …; returns the file's path."""
    path = Path(out) / FILE_NAME
    tmp = path.with_name(f".{path.name}.{os.getpid()}.partial")
    total = 0
    with h5py.File(tmp, "w") as f:
        data = f.create_group("data")
        for i, seed in enumerate(seeds):
            src_path = store.data_path(out, seed)
            demo = data.create_group(f"demo_{i}")
            with h5py.File(src_path, "r") as src:
                meta = json.loads(src.attrs["meta"])
                for name, dst in {**_OBS, **_TOP}.items():
                    if name in src:
                        src.copy(src[name], demo, name=dst)
                n = int(src["action"].shape[0])
            demo.attrs["num_samples"] = n
            demo.attrs["seed"] = int(meta["seed"])
            demo.attrs["success"] = bool(meta["success"])
            demo.attrs["metrics"] = json.dumps(meta.get("metrics", {}))
            total += n
        data.attrs["total"] = total
        data.attrs["num_samples"] = total
        data.attrs["env_args"] = json.dumps(env_args)
        data.attrs["model_file"] = model_xml
    os.replace(tmp, path)
    return path
