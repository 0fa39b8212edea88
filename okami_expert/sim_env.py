"""The privileged handle on an Okami env that the OKAMI expert reads, spelt out as a type.

The expert is a scripted policy with access to the simulator, not a policy that runs on observations
alone. With ``vision`` it reads only what a real robot has: the robot's own joint state and model (a
robot-only depth render, to mask its own pixels) and the head camera's RGB-D. The other modes read more:
``oracle-masks`` the renderer's instance segmentation, ``ground-truth`` the objects' true poses. A
learned policy needs none of this.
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

    def render_robot_depth(self, camera: str = ..., width: int | None = None, height: int | None = None) -> np.ndarray:
        """(H, W) depth (m) of the robot alone at its current joint state (far plane elsewhere)."""
        ...
