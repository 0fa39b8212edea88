"""The privileged handle on an Okami env that the OKAMI expert reads, spelt out as a type.

The expert is a scripted policy with access to the simulator, not a policy that runs on observations
alone: it reads the MuJoCo model and state (the robot's own joint state; without vision, the objects'
true poses) and renders cameras itself (the head camera's RGB-D, and its instance segmentation — the
renderer's, which a real robot does not have). A learned policy needs none of this.
"""

from __future__ import annotations

from typing import Protocol

import mujoco
import numpy as np

from okami_envs.camera import CameraParams
from okami_envs.scene import RobotIndex


class SimEnv(Protocol):
    """What :class:`~okami_expert.expert.OkamiExpert` and its localisers use of
    :class:`okami_envs.env.OkamiEnv` (``env.unwrapped``)."""

    model: mujoco.MjModel
    data: mujoco.MjData
    index: RobotIndex
    control_freq_hz: int
    instance_names: tuple[str, ...]

    def object_pose(self, name: str) -> np.ndarray:
        """Ground-truth (4, 4) ``T_world_object``."""
        ...

    def camera_params(self, camera: str = ..., width: int | None = None, height: int | None = None) -> CameraParams:
        """Intrinsics and ``T_world_camera`` of a camera (default: the head camera)."""
        ...

    def render_camera(
        self,
        camera: str = ...,
        width: int | None = None,
        height: int | None = None,
        depth: bool = False,
        segmentation: bool = False,
        rgb: bool = True,
    ) -> dict[str, np.ndarray]:
        """Render a camera: ``rgb``, ``depth`` (m) and ``segmentation`` (instance ids) as asked."""
        ...
