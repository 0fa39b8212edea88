"""Cameras: offscreen RGB, depth and instance segmentation through ``mujoco.Renderer``, plus the
pinhole parameters needed to go between pixels and world points.

Conventions
-----------
* Images are in OpenCV orientation: row 0 is the top of the image.
* Depth is metres along the camera's optical axis (z-depth), float32.
* ``T_world_camera`` (4×4) maps points from the camera frame to the world frame, with the camera
  frame in OpenCV convention (x right, y down, z forward). MuJoCo's own camera frame is x right,
  y up, z backward; the conversion is a flip of the y and z axes.
* Intrinsics use integer pixel centres: pixel (u, v) = (fx·x/z + cx, fy·y/z + cy).
"""

from __future__ import annotations

import atexit
import weakref
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

_MJ_TO_CV = np.diag([1.0, -1.0, -1.0])


def ensure_headless_gl() -> None:
    """Use EGL when MuJoCo picked GLFW on a Linux machine without a display.

    MuJoCo chooses its GL backend from ``MUJOCO_GL`` when ``mujoco`` is first imported; importing
    ``okami_envs`` first sets ``MUJOCO_GL=egl``, but a script that imported ``mujoco`` earlier would get
    GLFW, which cannot open a context headless."""
    import os
    import sys

    from mujoco import gl_context

    if not sys.platform.startswith("linux") or os.environ.get("DISPLAY"):
        return
    if gl_context.GLContext is not None and gl_context.GLContext.__module__.startswith("mujoco.glfw"):
        if "OpenGL" not in sys.modules:
            os.environ["PYOPENGL_PLATFORM"] = "egl"
        from mujoco.egl import GLContext

        gl_context.GLContext = GLContext


@dataclass(frozen=True)
class CameraParams:
    """Pinhole intrinsics and camera-to-world extrinsics of one camera at one resolution."""

    name: str
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    T_world_camera: np.ndarray  # (4, 4), OpenCV camera frame

    @property
    def K(self) -> np.ndarray:
        """(3, 3) intrinsic matrix."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def project(self, pos_world_m: np.ndarray) -> np.ndarray:
        """World points (N, 3) → pixel coordinates (N, 2) as (u, v); also returns nothing for depth."""
        pos_world_m = np.atleast_2d(pos_world_m)
        T_camera_world = np.linalg.inv(self.T_world_camera)
        p_cam = pos_world_m @ T_camera_world[:3, :3].T + T_camera_world[:3, 3]
        u = self.fx * p_cam[:, 0] / p_cam[:, 2] + self.cx
        v = self.fy * p_cam[:, 1] / p_cam[:, 2] + self.cy
        return np.stack([u, v], axis=1)

    def backproject(self, depth_m: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
        """Depth image (H, W) → world points (N, 3) for the pixels in ``mask`` with a depth reading (all if None)."""
        return backproject(depth_m, mask, self.K, self.T_world_camera)


def backproject(depth_m: np.ndarray, mask: np.ndarray | None, K: np.ndarray, T_world_camera: np.ndarray) -> np.ndarray:
    """(N, 3) world points (m) of the pixels in ``mask`` (H, W) bool (every pixel if None) that have a depth
    reading (finite, > 0): z-depth along the optical axis, OpenCV camera frame, ``T_world_camera``."""
    valid = np.isfinite(depth_m) & (depth_m > 0)
    v, u = np.nonzero(valid if mask is None else valid & mask)
    return pixels_to_world(u, v, depth_m[v, u].astype(np.float64), K, T_world_camera)


def pixels_to_world(
    u: np.ndarray, v: np.ndarray, z_m: np.ndarray, K: np.ndarray, T_world_camera: np.ndarray
) -> np.ndarray:
    """(..., 3) world points (m) of pixel coordinates ``u``, ``v`` (any shape, sub-pixel allowed) at z-depths
    ``z_m`` along the optical axis: the pinhole back-projection, OpenCV camera frame, ``T_world_camera``."""
    p_camera = np.stack([(u - K[0, 2]) / K[0, 0] * z_m, (v - K[1, 2]) / K[1, 1] * z_m, z_m], axis=-1)
    return p_camera @ T_world_camera[:3, :3].T + T_world_camera[:3, 3]


def camera_params(model: mujoco.MjModel, data: mujoco.MjData, name: str, width: int, height: int) -> CameraParams:
    """Intrinsics from the camera's vertical field of view, extrinsics from ``data.cam_xpos/xmat``
    (needs a prior ``mj_forward``)."""
    cam_id = model.camera(name).id
    fovy_rad = np.deg2rad(model.cam_fovy[cam_id])
    fy = 0.5 * height / np.tan(0.5 * fovy_rad)
    T = np.eye(4)
    T[:3, :3] = data.cam_xmat[cam_id].reshape(3, 3) @ _MJ_TO_CV
    T[:3, 3] = data.cam_xpos[cam_id]
    return CameraParams(name, width, height, fy, fy, (width - 1) / 2.0, (height - 1) / 2.0, T)


UP: np.ndarray = np.array([0.0, 0.0, 1.0])
"""World up (+z)."""


def look_at_quat(eye_m: np.ndarray, target_m: np.ndarray, up: np.ndarray = UP) -> np.ndarray:
    """MuJoCo camera quaternion (w, x, y, z), in the parent frame that ``eye``/``target`` are given in,
    for a camera at ``eye_m`` looking at ``target_m``."""
    z_back = eye_m - target_m
    z_back = z_back / np.linalg.norm(z_back)
    x = np.cross(up, z_back)
    x = x / np.linalg.norm(x)
    y = np.cross(z_back, x)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.stack([x, y, z_back], axis=1).ravel())
    return quat


_OBJ_GEOM: int = int(mujoco.mjtObj.mjOBJ_GEOM)
_OBJ_UNKNOWN: int = int(mujoco.mjtObj.mjOBJ_UNKNOWN)
"""Plain ints: numpy compares an array with a pybind11 enum element by element in Python (27 ms for a
224² frame against 0.1 ms)."""

_LIVE_RENDERERS: weakref.WeakSet[MultiRenderer] = weakref.WeakSet()
_ATEXIT_REGISTERED = False


def _close_live_renderers() -> None:
    """Free GL contexts before the interpreter tears EGL down (otherwise each one logs an EGLError).
    Registered after the GL backend is imported, so that it runs before the backend's own exit hook."""
    for r in list(_LIVE_RENDERERS):
        r.close()


class MultiRenderer:
    """One ``mujoco.Renderer`` per resolution, with reflections off and sites and geom groups ≥ 3 hidden.

    ``geom_to_instance`` maps each geom id to a stable instance id (0 = background)."""

    def __init__(self, model: mujoco.MjModel, geom_to_instance: np.ndarray) -> None:
        ensure_headless_gl()
        self._model = model
        self._renderers: dict[tuple[int, int], mujoco.Renderer] = {}
        self._option = mujoco.MjvOption()
        self._option.sitegroup[:] = 0
        self._option.geomgroup[3:] = 0  # hidden: the robot's collision geoms and marker geoms
        self._lut = np.concatenate([[0], geom_to_instance]).astype(np.int32)  # index = geom id + 1
        _LIVE_RENDERERS.add(self)

    def _renderer(self, width: int, height: int) -> mujoco.Renderer:
        key = (width, height)
        if key not in self._renderers:
            max_w, max_h = self._model.vis.global_.offwidth, self._model.vis.global_.offheight
            if width > max_w or height > max_h:
                raise ValueError(f"render size {width}x{height} exceeds the model's offscreen buffer {max_w}x{max_h}")
            r = mujoco.Renderer(self._model, height=height, width=width)
            global _ATEXIT_REGISTERED
            if not _ATEXIT_REGISTERED:
                atexit.register(_close_live_renderers)
                _ATEXIT_REGISTERED = True
            r.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
            self._renderers[key] = r
        return self._renderers[key]

    def render(
        self,
        data: mujoco.MjData,
        camera: str,
        width: int,
        height: int,
        depth: bool = False,
        segmentation: bool = False,
        rgb: bool = True,
        extra: Sequence[tuple[mujoco.MjModel, mujoco.MjData, int]] = (),
    ) -> dict[str, np.ndarray]:
        """Render one camera. Returns, as asked, ``rgb`` (H, W, 3) uint8, ``depth`` (H, W) float32 metres
        and ``segmentation`` (H, W) int32 instance ids (RGB + depth one pass, segmentation another).

        ``extra`` adds the geoms of other (kinematic, never stepped) models to the same picture, each
        with its own instance id — how the human demonstrator is drawn into a task scene."""
        r = self._renderer(width, height)
        r.update_scene(data, camera=camera, scene_option=self._option)
        for m2, d2, inst in extra:
            n0 = r.scene.ngeom
            mujoco.mjv_addGeoms(m2, d2, self._option, mujoco.MjvPerturb(), mujoco.mjtCatBit.mjCAT_ALL, r.scene)
            for i in range(n0, r.scene.ngeom):  # tag them: objtype UNKNOWN, objid = instance id
                r.scene.geoms[i].objtype = mujoco.mjtObj.mjOBJ_UNKNOWN
                r.scene.geoms[i].objid = inst
        out: dict[str, np.ndarray] = {}
        if rgb:
            out["rgb"] = r.render().copy()
            if depth and not segmentation:
                out["depth"] = self._read_depth_m(r)  # same frame: no second pass
        if segmentation:
            r.enable_segmentation_rendering()
            seg = r.render()
            r.disable_segmentation_rendering()
            if depth and "depth" not in out:
                out["depth"] = self._read_depth_m(r)
            geom_ids = np.where(seg[..., 1] == _OBJ_GEOM, seg[..., 0], -1)
            ids = self._lut[geom_ids + 1]
            if extra:
                tagged = seg[..., 1] == _OBJ_UNKNOWN
                ids[tagged] = seg[..., 0][tagged]
            out["segmentation"] = ids
        if depth and "depth" not in out:
            r.enable_depth_rendering()
            out["depth"] = r.render().astype(np.float32)
            r.disable_depth_rendering()
        return out

    def _read_depth_m(self, r: mujoco.Renderer) -> np.ndarray:
        """Metric z-depth of the frame ``r`` has just rendered, read from its depth buffer without a new
        render pass (``mujoco.Renderer`` only offers depth through a full extra pass). Same
        reverse-Z conversion as ``mujoco.Renderer.render``."""
        buf = np.empty((r.height, r.width), dtype=np.float32)
        mujoco.mjr_readPixels(None, buf, r._rect, r._mjr_context)
        extent = self._model.stat.extent
        zfar, znear = np.float32(self._model.vis.map.zfar * extent), np.float32(self._model.vis.map.znear * extent)
        c = np.float32(-0.5) * (-(zfar + znear) / (zfar - znear)) - np.float32(0.5)
        d = np.float32(-0.5) * (-(np.float32(2) * zfar * znear) / (zfar - znear))
        return np.flipud(d / (buf.astype(np.float64) + c)).astype(np.float32)

    def close(self) -> None:
        for r in self._renderers.values():
            try:
                r.close()
            except Exception:  # GL already torn down (interpreter exit): nothing left to free
                r._gl_context = None
                r._mjr_context = None
        self._renderers.clear()
