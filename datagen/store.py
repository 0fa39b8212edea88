"""The episode store: one file pair per attempted seed under ``<out>/okami/episodes/``, written by the
worker that ran it, so that a run killed at any moment (SIGKILL included) loses no finished episode.

* ``seed_000123.h5`` — a kept episode's data (:class:`~datagen.episode.EpisodeData`), written to a
  temporary name and renamed;
* ``seed_000123.json`` — the attempt's result (outcome, reason, metrics), renamed into place *after* the
  data: its presence is what marks the seed done, so a seed is either complete or absent.

The dataset formats are built from these files in seed order, so their contents do not depend on how
many workers ran or in what order episodes finished.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import h5py

from datagen.episode import EpisodeData

ARRAYS: tuple[str, ...] = ("rgb", "depth", "state", "action", "sim_state", "reward", "done")


class StoreError(RuntimeError):
    """A store file is unreadable or of the wrong shape (its path and field named)."""


def okami_dir(out: Path) -> Path:
    return Path(out) / "okami"


def episodes_dir(out: Path) -> Path:
    return okami_dir(out) / "episodes"


def data_path(out: Path, seed: int) -> Path:
    return episodes_dir(out) / f"seed_{seed:06d}.h5"


def result_path(out: Path, seed: int) -> Path:
    return episodes_dir(out) / f"seed_{seed:06d}.json"


def _atomic_json(path: Path, doc: Any) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.partial")
    with open(tmp, "w") as f:
        json.dump(doc, f, indent=1)
        f.flush()
        os.fsync(f.fileno())
    tmp.replace(path)


def write_episode(out: Path, result: dict[str, Any], data: EpisodeData | None) -> None:
    """Store one attempt: its data (when kept), then its result, each atomically."""
    d = episodes_dir(out)
    d.mkdir(parents=True, exist_ok=True)
    seed = int(result["seed"])
    if data is not None:
        path = data_path(out, seed)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.partial")
        with h5py.File(tmp, "w") as f:
            for name in ARRAYS:
                a = getattr(data, name)
                if a is None:
                    continue
                img = a.ndim >= 3
                f.create_dataset(  # gzip, not lzf: any HDF5 reader opens it (the robomimic file copies these chunks)
                    name,
                    data=a,
                    chunks=(1, *a.shape[1:]) if img else None,
                    compression="gzip" if img else None,
                    compression_opts=1 if img else None,
                )
            f.attrs["meta"] = json.dumps(data.meta)
        os.replace(tmp, path)
    _atomic_json(result_path(out, seed), result)


def read_data(path: Path) -> EpisodeData:
    """A stored episode's data; raises :class:`StoreError` naming the file and field."""
    try:
        with h5py.File(path, "r") as f:
            arrays = {name: f[name][()] if name in f else None for name in ARRAYS}
            meta = json.loads(f.attrs["meta"])
    except (OSError, KeyError, ValueError) as e:
        raise StoreError(f"{path}: unreadable episode file ({e})") from e
    for name in ("rgb", "state", "action", "sim_state", "reward", "done"):
        if arrays[name] is None:
            raise StoreError(f"{path}: missing dataset {name!r}")
    n = len(arrays["action"])  # type: ignore[arg-type]
    for name, a in arrays.items():
        if a is not None and len(a) != n:
            raise StoreError(f"{path}: {name!r} has {len(a)} frames, 'action' {n}")
    return EpisodeData(**arrays, meta=meta)  # type: ignore[arg-type]


def read_results(out: Path) -> dict[int, dict[str, Any]]:
    """Every finished attempt's result, by seed (unfinished or half-written files are not results)."""
    d = episodes_dir(out)
    res: dict[int, dict[str, Any]] = {}
    if not d.is_dir():
        return res
    for p in sorted(d.glob("seed_*.json")):
        try:
            doc = json.loads(p.read_text())
        except (OSError, json.JSONDecodeError) as e:
            raise StoreError(f"{p}: unreadable result ({e}); delete it to re-run that seed") from e
        seed = int(doc["seed"])
        if doc.get("kept") and not data_path(out, seed).is_file():
            raise StoreError(f"{p}: says kept but {data_path(out, seed).name} is missing; delete it to re-run the seed")
        res[seed] = doc
    return res


def clean_partials(out: Path) -> int:
    """Remove half-written files a killed worker left (``.*.partial``); returns how many."""
    d = episodes_dir(out)
    n = 0
    if d.is_dir():
        for p in d.glob(".*.partial"):
            p.unlink(missing_ok=True)
            n += 1
    return n
