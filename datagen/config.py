"""The settings of one generation run, and which of them a resumed run must share."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from okami_envs.collision_hulls import COLLISION_HULL_VERTICES, check_hull_vertices

FORMATS: tuple[str, ...] = ("lerobot", "hdf5")
KEEP: tuple[str, ...] = ("successes", "all")
BACKENDS: tuple[str, ...] = ("local", "ray")
EXPERT_CAMERA_PX: int = 224
"""The head-camera resolution the expert localises with (the env's observation size): fixed, so that the
dataset's ``--image-size`` never changes what the expert does."""


@dataclass(frozen=True)
class GenerateConfig:
    """One ``okami-generate`` run. Episode ``i`` (0 ≤ i < ``episodes``) is layout seed ``seed + i``."""

    task: str
    out: Path
    episodes: int = 20
    seed: int = 0
    workers: int = 1
    formats: tuple[str, ...] = ("lerobot",)
    image_size: int = 224
    """Side of the square head-camera RGB (and depth) images stored, pixels."""
    depth: bool = False
    keep: str = "successes"
    method: str = "okami"
    localisation: str = "vision"
    """What finds the objects (:data:`okami_expert.localization.LOCALISATIONS`): ``vision`` (the head
    camera's RGB-D + the robot's model), ``oracle-masks`` (+ the renderer's segmentation) or
    ``ground-truth`` (the simulator's object state)."""
    backend: str = "local"
    video_episodes: int = 3
    """Kept episodes shown in ``okami/preview.mp4`` (their head-camera frames, nothing rendered again)."""
    distractors: int = 0
    collision_hull_vertices: int | None = COLLISION_HULL_VERTICES
    """The env's ``collision_hull_vertices`` (:mod:`okami_envs.collision_hulls`): None (the env's default),
    the hands' collision hulls as shipped; an int ≥ 4, at most that many vertices in each (faster contacts)."""
    multi_ccd: bool = True
    """The env's ``multi_ccd``: MuJoCo's multi-CCD contacts (several points a touching pair of convex geoms)."""
    extra: dict[str, Any] = field(default_factory=dict)
    """Provenance (the demo or plan it came from); recorded, not compared on resume."""

    def __post_init__(self) -> None:
        bad = [f for f in self.formats if f not in FORMATS]
        if bad or not self.formats:
            raise ValueError(f"--format must be a comma-separated subset of {list(FORMATS)}; got {list(self.formats)}")
        if self.keep not in KEEP:
            raise ValueError(f"--keep must be one of {list(KEEP)}; got {self.keep!r}")
        if self.backend not in BACKENDS:
            raise ValueError(f"--backend must be one of {list(BACKENDS)}; got {self.backend!r}")
        from okami_expert.localization import LOCALISATIONS

        if self.localisation not in LOCALISATIONS:
            raise ValueError(f"--localisation must be one of {list(LOCALISATIONS)}; got {self.localisation!r}")
        for name in ("episodes", "workers", "image_size"):
            v = getattr(self, name)
            if not isinstance(v, int) or v < 1:
                raise ValueError(f"--{name.replace('_', '-')} must be a positive integer; got {v!r}")
        if self.image_size > 1024:
            raise ValueError(f"--image-size must be at most 1024 pixels; got {self.image_size}")
        if self.seed < 0:
            raise ValueError(f"--seed must be >= 0; got {self.seed}")
        check_hull_vertices(self.collision_hull_vertices, "--collision-hull-vertices")
        if not isinstance(self.multi_ccd, bool):
            raise ValueError(f"--multi-ccd must be True or False; got {self.multi_ccd!r}")

    @property
    def seeds(self) -> list[int]:
        return list(range(self.seed, self.seed + self.episodes))

    def data_settings(self) -> dict[str, Any]:
        """What decides the data of one seed (and the layout of the files): a resumed run must match."""
        return {
            "task": self.task,
            "seed": self.seed,
            "formats": sorted(self.formats),
            "image_size": self.image_size,
            "depth": self.depth,
            "keep": self.keep,
            "method": self.method,
            "localisation": self.localisation,
            "distractors": self.distractors,
            "collision_hull_vertices": self.collision_hull_vertices,  # absent from runs before it: None
            "multi_ccd": self.multi_ccd,  # absent from runs before it: on (check_out)
        }

    def env_kwargs(self) -> dict[str, Any]:
        """The env keyword arguments the run's settings give (besides the task and observation type)."""
        return {
            "distractors": self.distractors,
            "collision_hull_vertices": self.collision_hull_vertices,
            "multi_ccd": self.multi_ccd,
        }

    def to_json(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d["out"] = str(self.out)
        d["formats"] = list(self.formats)
        return d
