"""datagen: the OKAMI expert as a data generator.

Batch rollouts of the expert on seeded random layouts (episode *i* is layout ``seed + i``), kept by the
paper's rule (successes only, by default), written as a LeRobotDataset v3 and a robomimic-style HDF5
file, in parallel worker processes (or Ray tasks), crash-safe and resumable::

    okami-generate --task salt --episodes 1000 --workers 2 --out datasets/okami_salt

Modules: :mod:`~datagen.config` (the run's settings), :mod:`~datagen.episode` (one recorded rollout),
:mod:`~datagen.store` (the per-seed files that survive a crash), :mod:`~datagen.lerobot_format` and
:mod:`~datagen.robomimic_format` (the two dataset formats), :mod:`~datagen.workers` (local processes and
Ray), :mod:`~datagen.generate` (the run) and :mod:`~datagen.cli` (``okami-generate``).
"""

from datagen.config import GenerateConfig
from datagen.generate import generate

__all__ = ["GenerateConfig", "generate"]
