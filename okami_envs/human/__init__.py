"""Human demonstrations: the demo file format (RGB-D video + human motion track) with its reader and
writer (:mod:`~okami_envs.human.demo_file`), the adapter for the OKAMI release's files
(:mod:`~okami_envs.human.okami_release`), and the synthetic demonstrator that records demos in sim
(:mod:`~okami_envs.human.demonstrator`, :mod:`~okami_envs.human.record`, the bundled defaults in
:mod:`~okami_envs.human.bundled`)."""

from okami_envs.human.demo_file import DemoFileError, HumanDemo, read_demo, read_ground_truth, write_demo

__all__ = ["DemoFileError", "HumanDemo", "read_demo", "read_ground_truth", "write_demo"]
