"""Human demonstrations: the demo file format (RGB-D video + human motion track), its reader and
writer, and the adapter for the OKAMI release's files. The synthetic demonstrator follows."""

from okami_envs.human.demo_file import DemoFileError, HumanDemo, read_demo, read_ground_truth, write_demo

__all__ = ["DemoFileError", "HumanDemo", "read_demo", "read_ground_truth", "write_demo"]
