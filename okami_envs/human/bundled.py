"""The bundled default demos: one per task (demonstrator 1, layout seed 0, motion track and masks noised at
:data:`BUNDLED_DEMO_NOISE` as a reconstruction from a real video would be), recorded deterministically on
first use into a cache (``$OKAMI_CACHE/demos`` or ``~/.cache/okami/demos``) and reused after."""

from __future__ import annotations

import os
from pathlib import Path

from okami_envs.cache import cache_root

BUNDLED_DEMO_NOISE = 1.0
"""The noise level of the bundled demos (``okami-record-demo --noise 1 --mask-noise 1``): the paper's figures
come from reconstructed human motion and Cutie's masks, not from exact ones."""


def cache_dir() -> Path:
    """``demos/`` under :func:`okami_envs.cache.cache_root`."""
    return cache_root() / "demos"


def default_demo_path(
    task: str, demonstrator: int = 1, seed: int = 0, noise: float = 0.0, mask_noise: float = 0.0
) -> Path:
    """Where the cached demo of (task, demonstrator, seed, motion-track noise, mask noise) lives; the name
    carries the file format version, the demo scene's revision and the task's own ``demo_revision`` (when
    not 0), so a change to any of them records anew, and the noise levels when not 0, so a noisy demo never
    takes a clean one's place."""
    from okami_envs.human.demo_file import FORMAT_VERSION
    from okami_envs.human.demo_scene import SCENE_REVISION
    from okami_envs.tasks import TASKS

    if task not in TASKS:
        raise ValueError(f"unknown task {task!r}; valid: {sorted(TASKS)}")
    task_rev = TASKS[task].demo_revision
    rev = f"r{SCENE_REVISION}" + (f"t{task_rev}" if task_rev else "")
    noisy = f"_n{noise:g}m{mask_noise:g}" if noise or mask_noise else ""
    return cache_dir() / f"{task}_d{demonstrator}_s{seed}_v{FORMAT_VERSION}{rev}{noisy}.hdf5"


def default_demo(
    task: str,
    noise: float = BUNDLED_DEMO_NOISE,
    mask_noise: float | None = None,
    show_progress: bool = True,
    *,
    demonstrator: int = 1,
    seed: int = 0,
) -> Path:
    """The bundled default demo of ``task`` (``demonstrator`` 1, layout ``seed`` 0; the benchmarks ask for
    other demonstrators and layouts through the same cache), its motion track noised at ``noise``
    (default :data:`BUNDLED_DEMO_NOISE`) and its masks at ``mask_noise`` (default: ``noise``), as
    ``okami-record-demo --noise --mask-noise`` records them; ``noise=0`` gives the exact demo. Recorded on
    first use (to a temporary name, then renamed, so an interrupted recording never leaves a half-written
    demo in the cache)."""
    from okami_envs.human.record import record

    mask_noise = noise if mask_noise is None else mask_noise
    path = default_demo_path(task, demonstrator, seed, noise, mask_noise)
    if not path.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.stem}.{os.getpid()}.hdf5")
        try:
            record(task, demonstrator, seed, tmp, show_progress=show_progress, noise=noise, mask_noise=mask_noise)
            for suffix in (".hdf5", ".mp4"):
                tmp.with_suffix(suffix).replace(path.with_suffix(suffix))
            tmp.with_name(tmp.stem + "_sheet.png").replace(path.with_name(path.stem + "_sheet.png"))
        finally:
            for leftover in (tmp, tmp.with_suffix(".mp4"), tmp.with_name(tmp.stem + "_sheet.png")):
                leftover.unlink(missing_ok=True)
    return path
