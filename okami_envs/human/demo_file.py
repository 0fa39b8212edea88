"""The human demonstration file: one RGB-D video of a person plus their motion track, in hdf5.

The video part keeps the OKAMI release's layout, so its files and ours read the same way::

    /data                                   attrs: data_config (JSON), format_version, fps, source, task
    /data/human_demo/obs/agentview_rgb      (T, H, W, 3) uint8
    /data/human_demo/obs/agentview_depth    (T, H, W) float32 metres or uint16 millimetres; attr units ∈ {"m", "mm"}
    /data/human_demo/human_motion/joints_T_world   (T, 52, 4, 4) SMPL-H joint poses in the world frame
    /data/human_demo/human_motion/hand_keypoints   (T, 2, 21, 3) MANO keypoints [left, right], world frame, m
    /data/human_demo/masks/instance_ids     (T, H, W) int32, optional; attr id_to_name (JSON {id: name})
    /ground_truth/...                       synthetic demos only — for tests and benchmarks, never the planner:
                                            attrs steps (JSON list: kind, segment, side, target, reference,
                                            start_frame, end_frame), datasets traj_<body> (T, 3) object positions

``data_config`` holds ``{"intrinsics": {"front_camera": {"fx", "fy", "cx", "cy"}},
"extrinsics": {"front_camera": {"translation": [3], "rotation": [[3×3]]}}}``; the extrinsics are the
camera-to-world transform with the camera frame in OpenCV convention (x right, y down, z forward).
Real recordings fill the same file without ``masks`` and ``ground_truth``.

:func:`read_demo` validates everything and names the file, the dataset and the expected shape or dtype
on any mismatch. It never reads ``/ground_truth``; :func:`read_ground_truth` does, for scoring.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from okami_envs.human import skeleton

FORMAT_VERSION: int = 1
OBS = "data/human_demo/obs"
MOTION = "data/human_demo/human_motion"
MASKS = "data/human_demo/masks"
GROUND_TRUTH = "ground_truth"
MIN_FRAMES: int = 2
"""Fewest video frames a demo may have (one frame shows no motion)."""


class DemoFileError(ValueError):
    """A demo file that does not follow the format; the message names the file and the field."""


@dataclass
class HumanDemo:
    """One human demonstration in memory. Arrays are time-major; positions in metres, world frame."""

    rgb: np.ndarray  # (T, H, W, 3) uint8
    depth_m: np.ndarray  # (T, H, W) float32, metres (0 = no reading)
    fx: float
    fy: float
    cx: float
    cy: float
    T_world_camera: np.ndarray  # (4, 4), OpenCV camera frame
    fps: float
    joints_T_world: np.ndarray  # (T, 52, 4, 4) SMPL-H joints
    hand_keypoints: np.ndarray  # (T, 2, 21, 3) MANO keypoints, [left, right]
    instance_ids: np.ndarray | None = None  # (T, H, W) int32
    id_to_name: dict[int, str] | None = None
    meta: dict[str, Any] = field(default_factory=dict)  # source, task, demonstrator, …

    @property
    def n_frames(self) -> int:
        return int(self.rgb.shape[0])

    @property
    def K(self) -> np.ndarray:
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def joint(self, name: str) -> np.ndarray:
        """(T, 4, 4) world poses of the SMPL-H joint ``name`` (see :mod:`okami_envs.human.skeleton`)."""
        return self.joints_T_world[:, skeleton.SMPLH_JOINTS.index(name)]

    def hand(self, side: str) -> np.ndarray:
        """(T, 21, 3) MANO keypoints of the ``side`` ∈ {'left', 'right'} hand."""
        return self.hand_keypoints[:, skeleton.HANDS.index(side)]


def write_demo(
    path: str | Path,
    demo: HumanDemo,
    ground_truth: dict[str, Any] | None = None,
    depth_units: str = "mm",
    compression: str | None = "gzip",
) -> Path:
    """Write ``demo`` (and, for synthetic demos, its ``ground_truth``) to ``path``.

    Depth is stored as uint16 millimetres by default (the RealSense convention, 4× smaller than float32
    after compression) or float32 metres with ``depth_units='m'``.
    ``ground_truth`` values may be arrays, numbers, strings or JSON-able lists/dicts.
    """
    _check(demo, str(path))
    if depth_units not in ("m", "mm"):
        raise ValueError(f"depth_units must be 'm' or 'mm', got {depth_units!r}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    kw = {"compression": compression} if compression else {}
    tmp = path.with_suffix(path.suffix + ".partial")
    with h5py.File(tmp, "w") as f:
        data = f.create_group("data")
        data.attrs["data_config"] = json.dumps(
            {
                "intrinsics": {"front_camera": {"fx": demo.fx, "fy": demo.fy, "cx": demo.cx, "cy": demo.cy}},
                "extrinsics": {
                    "front_camera": {
                        "translation": demo.T_world_camera[:3, 3].tolist(),
                        "rotation": demo.T_world_camera[:3, :3].tolist(),
                    }
                },
            }
        )
        data.attrs["format_version"] = FORMAT_VERSION
        data.attrs["fps"] = float(demo.fps)
        data.attrs["meta"] = json.dumps(demo.meta)
        obs = f.create_group(OBS)
        T, H, W = demo.rgb.shape[:3]
        chunk = (1, H, W)
        obs.create_dataset("agentview_rgb", data=demo.rgb, chunks=chunk + (3,), **kw)
        if depth_units == "mm":
            depth = np.clip(np.round(demo.depth_m * 1000.0), 0, np.iinfo(np.uint16).max).astype(np.uint16)
        else:
            depth = demo.depth_m.astype(np.float32)
        d = obs.create_dataset("agentview_depth", data=depth, chunks=chunk, **kw)
        d.attrs["units"] = depth_units
        motion = f.create_group(MOTION)
        motion.create_dataset("joints_T_world", data=demo.joints_T_world.astype(np.float32), **kw)
        motion.create_dataset("hand_keypoints", data=demo.hand_keypoints.astype(np.float32), **kw)
        motion.attrs["fps"] = float(demo.fps)
        motion.attrs["joint_names"] = json.dumps(skeleton.SMPLH_JOINTS)
        motion.attrs["keypoint_names"] = json.dumps(skeleton.MANO_KEYPOINTS)
        motion.attrs["hands"] = json.dumps(skeleton.HANDS)
        if demo.instance_ids is not None:
            m = f.create_group(MASKS)
            m.create_dataset("instance_ids", data=demo.instance_ids.astype(np.int32), chunks=chunk, **kw)
            m.attrs["id_to_name"] = json.dumps({str(k): v for k, v in (demo.id_to_name or {}).items()})
        if ground_truth is not None:
            gt = f.create_group(GROUND_TRUTH)
            gt.attrs["warning"] = "scoring only: the planner and the expert must never read this group"
            for k, v in ground_truth.items():
                if isinstance(v, np.ndarray):
                    gt.create_dataset(k, data=v)
                else:
                    gt.attrs[k] = json.dumps(v)
    tmp.replace(path)  # a crash never leaves a half-written file under the final name
    return path


def read_demo(path: str | Path) -> HumanDemo:
    """Read and validate a demo file (ours, or the OKAMI release's video part with a motion track added).

    Raises :class:`DemoFileError` naming the file, the dataset and what was expected."""
    path = Path(path)
    where = str(path)
    if not path.is_file():
        raise DemoFileError(f"{where}: no such file")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise DemoFileError(f"{where}: not an hdf5 file ({e})") from e
    with f:
        rgb = read_dataset(f, OBS + "/agentview_rgb", where, ndim=4, dtype=np.uint8, last=3, what="(T, H, W, 3) uint8")
        T, H, W = rgb.shape[:3]
        if T < MIN_FRAMES:
            raise DemoFileError(
                f"{where}: {OBS}/agentview_rgb has {T} frame(s); a demonstration needs at least {MIN_FRAMES}"
            )
        depth_ds = _get(f, OBS + "/agentview_depth", where)
        if "units" not in depth_ds.attrs:
            raise DemoFileError(
                f"{where}: {OBS}/agentview_depth has no 'units' attribute; expected 'm' (float32 metres) or 'mm' "
                "(uint16 millimetres)"
            )
        units = attr_str(depth_ds.attrs["units"])
        expected = {"m": np.float32, "mm": np.uint16}
        if units not in expected:
            raise DemoFileError(f"{where}: {OBS}/agentview_depth units {units!r}; expected 'm' or 'mm'")
        depth = read_dataset(
            f,
            OBS + "/agentview_depth",
            where,
            ndim=3,
            dtype=expected[units],
            shape=(T, H, W),
            what=f"(T, H, W) = {(T, H, W)} {np.dtype(expected[units]).name}",
        )
        depth_m = depth.astype(np.float32) * (1e-3 if units == "mm" else 1.0)
        if not np.any(depth_m > 0):
            raise DemoFileError(f"{where}: {OBS}/agentview_depth is zero everywhere (no depth reading in any frame)")
        cfg = read_data_config(f, where)
        fps = float(f["data"].attrs.get("fps", f[MOTION].attrs.get("fps", 0.0) if MOTION in f else 0.0))
        if not fps > 0:
            raise DemoFileError(f"{where}: data attrs 'fps' missing or not positive")
        joints = read_dataset(
            f,
            MOTION + "/joints_T_world",
            where,
            ndim=4,
            shape=(T, skeleton.N_SMPLH_JOINTS, 4, 4),
            what=f"(T, 52, 4, 4) = {(T, 52, 4, 4)} float",
        )
        kps = read_dataset(
            f,
            MOTION + "/hand_keypoints",
            where,
            ndim=4,
            shape=(T, 2, skeleton.N_HAND_KEYPOINTS, 3),
            what=f"(T, 2, 21, 3) = {(T, 2, 21, 3)} float",
        )
        for name, arr in (("joints_T_world", joints), ("hand_keypoints", kps)):
            if not np.issubdtype(arr.dtype, np.floating):
                raise DemoFileError(f"{where}: {MOTION}/{name} has dtype {arr.dtype}; expected float32 or float64")
            if not np.all(np.isfinite(arr)):
                raise DemoFileError(f"{where}: {MOTION}/{name} contains NaN or inf")
        ids = names = None
        if MASKS in f:
            ids = read_dataset(
                f, MASKS + "/instance_ids", where, ndim=3, shape=(T, H, W), what=f"(T, H, W) = {(T, H, W)} integer"
            )
            if not np.issubdtype(ids.dtype, np.integer):
                raise DemoFileError(f"{where}: {MASKS}/instance_ids has dtype {ids.dtype}; expected an integer type")
            if "id_to_name" not in f[MASKS].attrs:
                raise DemoFileError(f"{where}: {MASKS} has no 'id_to_name' attribute (JSON {{id: name}})")
            names = {int(k): v for k, v in json.loads(attr_str(f[MASKS].attrs["id_to_name"])).items()}
            ids = ids.astype(np.int32)
        meta = json.loads(attr_str(f["data"].attrs["meta"])) if "meta" in f["data"].attrs else {}
    return HumanDemo(
        rgb=rgb,
        depth_m=depth_m,
        fps=fps,
        joints_T_world=joints.astype(np.float64),
        hand_keypoints=kps.astype(np.float64),
        instance_ids=ids,
        id_to_name=names,
        meta=meta,
        **cfg,
    )


def read_ground_truth(path: str | Path) -> dict[str, Any]:
    """The ``/ground_truth`` group of a synthetic demo (for tests and benchmarks only)."""
    where = str(path)
    with h5py.File(path, "r") as f:
        if GROUND_TRUTH not in f:
            raise DemoFileError(f"{where}: no /{GROUND_TRUTH} group (real recordings have none)")
        g = f[GROUND_TRUTH]
        out: dict[str, Any] = {k: json.loads(attr_str(v)) for k, v in g.attrs.items() if k != "warning"}
        out.update({k: g[k][()] for k in g.keys()})
    return out


# ---------------------------------------------------------------------------------------------------
def _check(demo: HumanDemo, where: str) -> None:
    """Validate an in-memory demo before writing (same rules as the reader)."""
    T = demo.rgb.shape[0] if demo.rgb.ndim == 4 else -1
    if demo.rgb.ndim != 4 or demo.rgb.shape[-1] != 3 or demo.rgb.dtype != np.uint8:
        raise DemoFileError(f"{where}: rgb must be (T, H, W, 3) uint8, got {demo.rgb.shape} {demo.rgb.dtype}")
    H, W = demo.rgb.shape[1:3]
    for name, arr, shape in (
        ("depth_m", demo.depth_m, (T, H, W)),
        ("joints_T_world", demo.joints_T_world, (T, skeleton.N_SMPLH_JOINTS, 4, 4)),
        ("hand_keypoints", demo.hand_keypoints, (T, 2, skeleton.N_HAND_KEYPOINTS, 3)),
    ):
        if arr.shape != shape:
            raise DemoFileError(f"{where}: {name} must have shape {shape}, got {arr.shape}")
    if demo.instance_ids is not None and demo.instance_ids.shape != (T, H, W):
        raise DemoFileError(f"{where}: instance_ids must have shape {(T, H, W)}, got {demo.instance_ids.shape}")
    if demo.T_world_camera.shape != (4, 4):
        raise DemoFileError(f"{where}: T_world_camera must be (4, 4), got {demo.T_world_camera.shape}")


def _get(f: h5py.File, key: str, where: str) -> h5py.Dataset:
    if key not in f:
        parent = key.rsplit("/", 1)[0]
        have = sorted(f[parent].keys()) if parent in f else f"(no group {parent})"
        raise DemoFileError(f"{where}: missing dataset {key}; found {have}")
    return f[key]


def read_dataset(
    f: h5py.File,
    key: str,
    where: str,
    ndim: int,
    what: str,
    dtype: Any = None,
    last: int | None = None,
    shape: tuple[int, ...] | None = None,
) -> np.ndarray:
    """Dataset ``key`` of an open demo file, checked for rank, shape and dtype; ``where`` (the file) and
    ``what`` (the expected shape and dtype, in words) go into the :class:`DemoFileError` on a mismatch
    or an unreadable (corrupted) chunk."""
    ds = _get(f, key, where)
    if (
        ds.ndim != ndim
        or (last is not None and ds.shape[-1] != last)
        or (shape is not None and tuple(ds.shape) != tuple(shape))
    ):
        raise DemoFileError(f"{where}: {key} has shape {ds.shape}; expected {what}")
    if dtype is not None and ds.dtype != dtype:
        raise DemoFileError(f"{where}: {key} has dtype {ds.dtype}; expected {what}")
    try:
        return ds[()]
    except OSError as e:
        raise DemoFileError(f"{where}: {key} cannot be read, the file is damaged ({e})") from e


CAMERA_NAMES: tuple[str, ...] = ("front_camera", "iphone")
"""The camera names ``data_config`` may use: ours and the release's RealSense (``front_camera``), the
release's iPhone recordings (``iphone``)."""


def read_data_config(f: h5py.File, where: str) -> dict[str, Any]:
    """The camera of an open demo file from ``data.attrs["data_config"]``: fx, fy, cx, cy (pixels, fx and
    fy positive) and ``T_world_camera`` (4, 4). The camera may be named any of :data:`CAMERA_NAMES`, or
    anything when the file has only one."""
    if "data" not in f or "data_config" not in f["data"].attrs:
        raise DemoFileError(f"{where}: data attrs has no 'data_config' (camera intrinsics and extrinsics)")
    cam = "front_camera"
    try:
        cfg = json.loads(attr_str(f["data"].attrs["data_config"]))
        named = list(cfg["intrinsics"])
        known = [n for n in CAMERA_NAMES if n in named]
        cam = known[0] if known else (named[0] if len(named) == 1 else "front_camera")
        intr = cfg["intrinsics"][cam]
        extr = cfg["extrinsics"][cam]
        T = np.eye(4)
        T[:3, :3] = np.asarray(extr["rotation"], dtype=np.float64).reshape(3, 3)
        T[:3, 3] = np.asarray(extr["translation"], dtype=np.float64).reshape(3)
        out: dict[str, Any] = {
            "fx": float(intr["fx"]),
            "fy": float(intr["fy"]),
            "cx": float(intr["cx"]),
            "cy": float(intr["cy"]),
            "T_world_camera": T,
        }
    except (KeyError, TypeError, ValueError, json.JSONDecodeError) as e:
        raise DemoFileError(
            f"{where}: data_config must hold intrinsics.<camera>.{{fx,fy,cx,cy}} and "
            f"extrinsics.<camera>.{{translation[3], rotation[3x3]}}, <camera> one of {CAMERA_NAMES} "
            f"(read as {cam!r}): {e!r}"
        ) from e
    for k in ("fx", "fy"):
        if not (np.isfinite(out[k]) and out[k] > 0):
            raise DemoFileError(
                f"{where}: data_config intrinsics.{cam}.{k} = {out[k]}; expected a positive focal length in pixels"
            )
    if not np.all(np.isfinite(T)):
        raise DemoFileError(f"{where}: data_config extrinsics.{cam} contains NaN or inf")
    return out


def attr_str(v: Any) -> str:
    """An hdf5 string attribute as ``str`` (h5py gives ``bytes`` for some writers)."""
    return v.decode() if isinstance(v, bytes) else str(v)
