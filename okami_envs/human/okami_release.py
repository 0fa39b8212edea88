"""Read (and, for round-trip tests, write) the file set the OKAMI release's own pipeline produces.

The release's ``annotations/human_demo/<demo>/`` folder, as its scripts write it::

    config.json                        {"original_file": <RGB-D hdf5>, "mode": "human_demo", ...}
    text_description.json              {"objects": [name, ...]}            (GPT-4V; object i is mask id i+1)
    masks.npz                          arr_0 (T, H, W) int: 0 none, i+1 object i   (Grounded-SAM + Cutie)
    smplh_traj.pkl                     per track frame {"body": (52, 4, 4), "left_fingers", "right_fingers":
                                       (15, 4, 4) relative to the wrist, ...}      (SLAHMR + HaMeR)
    hamer/vitpose_res.npz              arr_0 (T, 1, 2, 21, 3): per frame, person, [left, right] hand, 21
                                       keypoints (u, v, confidence) in pixels      (ViTPose)
    hamer/hand_masks.npz               arr_0 (T, 2, H, W, 1) uint8 [left, right]   (HaMeR's rendered hands)
    hamer_hand_object_contacts.json    per release temporal segment [left, right] object index or -1

and the RGB-D video in our layout (``data/human_demo/obs/agentview_rgb|agentview_depth``, camera in
``data.attrs["data_config"]`` named ``front_camera`` or ``iphone``).

What the release's track is, read from its ``smplh_normalization.py``: joint positions are relative to
the pelvis in every frame, in SLAHMR's world turned by euler xyz(−90°, 0, 90°) — not the RGB-D camera's
world — and the track has its own frame rate, so its length differs from the video's (the release maps
video frame i to track frame ``floor(i · len_track / len_video)``). :func:`load_okami_release` puts it in
the camera's world: the hands' 2D keypoints are lifted with the depth image, one similarity transform
(rotation, translation, scale: the release's SMPL-H shape is a fixed body, not the person's) maps the
track's hand keypoints onto them over the whole video, and a smoothed per-frame translation restores
the body's drift the pelvis-relative track lost. The hand–object contacts file is not read: it indexes
the release's own temporal segments, and the planner finds contacts itself from the hands and the
object clouds (the release computes them the same way, hand points within 5 cm of the object's).

MANO's 21 keypoints per hand are derived from the 15 finger joints: each finger's three joints, plus a
fingertip extrapolated from the last phalanx (``TIP_RATIO`` × its length), since SMPL-H has no tip joints.
"""

from __future__ import annotations

import json
import pickle
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
from scipy.ndimage import median_filter
from scipy.spatial.transform import Rotation

from okami_envs.camera import pixels_to_world
from okami_envs.human import skeleton
from okami_envs.human.demo_file import OBS, DemoFileError, HumanDemo, attr_str, read_data_config, read_dataset

TIP_RATIO: float = 0.8
"""Distal-phalanx-to-fingertip length as a fraction of the middle-to-distal joint distance."""
KEYPOINT_CONFIDENCE: float = 0.5
"""ViTPose keypoints below this confidence are not lifted (the release drops hands below it too)."""
DEPTH_WINDOW_PX: int = 3
"""Half-width of the window whose median depth lifts a 2D keypoint (the release reads a 7×7 window)."""
INLIER_M: float = 0.03
"""A lifted keypoint further than this from the fitted track (or 3× the median residual, if larger) is
an outlier (depth on the object in front of a finger, a missed detection) and left out of the fit."""
DRIFT_WINDOW_S: float = 0.5
"""Median-filter window of the per-frame translation (the body's drift), seconds."""
RELEASE_TRACK_AXES = Rotation.from_euler("xyz", [-np.pi / 2, 0.0, np.pi / 2])
"""The turn ``smplh_normalization.py`` applies to SLAHMR's world (used only by :func:`write_okami_release`)."""


def hand_keypoints_from_joints(joints_T_world: np.ndarray) -> np.ndarray:
    """(T, 52, 4, 4) SMPL-H joints → (T, 2, 21, 3) MANO keypoints [left, right], world frame."""
    T = joints_T_world.shape[0]
    out = np.zeros((T, 2, skeleton.N_HAND_KEYPOINTS, 3))
    for h, (side, offset) in enumerate((("left", skeleton.LEFT_HAND_OFFSET), ("right", skeleton.RIGHT_HAND_OFFSET))):
        out[:, h, 0] = joints_T_world[:, skeleton.SMPLH_JOINTS.index(f"{side}_wrist"), :3, 3]
        fingers = joints_T_world[:, offset : offset + 15, :3, 3]
        for k, name in enumerate(("thumb", "index", "middle", "ring", "pinky")):
            a, b, c = (fingers[:, i] for i in skeleton.MANO_FINGER_FROM_SMPLH[name])
            out[:, h, 1 + 4 * k : 5 + 4 * k] = np.stack([a, b, c, c + TIP_RATIO * (c - b)], axis=1)
    return out


def joints_from_smplh_traj(frames: list[dict[str, Any]], where: str = "smplh_traj") -> np.ndarray:
    """Per-frame ``{body, left_fingers, right_fingers}`` → (T, 52, 4, 4) joint poses in the track's frame;
    the hand joints are recomposed as wrist pose × finger-relative pose, so the two stay consistent."""
    if not frames:
        raise DemoFileError(f"{where}: empty trajectory")
    out = []
    for t, fr in enumerate(frames):
        try:
            body = np.asarray(fr["body"], dtype=np.float64)
            lf, rf = np.asarray(fr["left_fingers"], dtype=np.float64), np.asarray(fr["right_fingers"], dtype=np.float64)
        except (KeyError, TypeError) as e:
            raise DemoFileError(f"{where}: frame {t} lacks body/left_fingers/right_fingers ({e!r})") from e
        if body.shape[-2:] != (4, 4) or body.shape[0] < 22 or lf.shape != (15, 4, 4) or rf.shape != (15, 4, 4):
            raise DemoFileError(
                f"{where}: frame {t}: expected body (≥22, 4, 4), fingers (15, 4, 4); got {body.shape}, {lf.shape}, "
                f"{rf.shape}"
            )
        joints = np.tile(np.eye(4), (skeleton.N_SMPLH_JOINTS, 1, 1))
        joints[:22] = body[:22]
        for fingers, side, offset in (
            (lf, "left", skeleton.LEFT_HAND_OFFSET),
            (rf, "right", skeleton.RIGHT_HAND_OFFSET),
        ):
            joints[offset : offset + 15] = body[skeleton.SMPLH_JOINTS.index(f"{side}_wrist")] @ fingers
        out.append(joints)
    return np.stack(out)


def load_smplh_traj(path: str | Path) -> list[dict[str, Any]]:
    """Read a smplh_traj file: a pickle or ``.npy`` holding the per-frame list of dicts, or an ``.npz``
    with arrays ``body`` (T, 52, 4, 4), ``left_fingers`` and ``right_fingers`` (T, 15, 4, 4).
    (Pickles execute code when loaded: only open files you trust.)"""
    path = Path(path)
    if not path.is_file():
        raise DemoFileError(f"{path}: no such file (the release's smplh_traj.pkl)")
    if path.suffix == ".npz":
        z = np.load(path)
        return [
            {"body": z["body"][t], "left_fingers": z["left_fingers"][t], "right_fingers": z["right_fingers"][t]}
            for t in range(len(z["body"]))
        ]
    if path.suffix == ".npy":
        return list(np.load(path, allow_pickle=True))
    with open(path, "rb") as f:
        return list(pickle.load(f))


def resample_track(joints: np.ndarray, n_frames: int) -> np.ndarray:
    """A (T_track, J, 4, 4) track at the video's ``n_frames``: video frame i reads track time
    ``i · T_track / n_frames`` (the release's mapping, which floors it; here positions are interpolated
    linearly and rotations by slerp, so a 20 fps track under a 30 fps video does not stutter)."""
    T_s = joints.shape[0]
    u = np.arange(n_frames) * (T_s / n_frames)
    i0 = np.clip(np.floor(u).astype(int), 0, T_s - 1)
    i1 = np.clip(i0 + 1, 0, T_s - 1)
    w = (u - i0)[:, None]
    out = np.tile(np.eye(4), (n_frames, joints.shape[1], 1, 1))
    out[..., :3, 3] = (1 - w[..., None]) * joints[i0, :, :3, 3] + w[..., None] * joints[i1, :, :3, 3]
    R0 = Rotation.from_matrix(joints[i0, :, :3, :3].reshape(-1, 3, 3))
    R1 = Rotation.from_matrix(joints[i1, :, :3, :3].reshape(-1, 3, 3))
    step = (R0.inv() * R1).as_rotvec() * np.repeat(w, joints.shape[1], axis=0)
    out[..., :3, :3] = (R0 * Rotation.from_rotvec(step)).as_matrix().reshape(n_frames, -1, 3, 3)
    return out


def lift_keypoints(
    keypoints_px: np.ndarray, depth_m: np.ndarray, K: np.ndarray, T_world_camera: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """2D hand keypoints (T, 2, 21, 3) (u, v, confidence) → world points (T, 2, 21, 3) m and a (T, 2, 21)
    validity mask: the median depth reading in a (2·DEPTH_WINDOW_PX+1)² window, back-projected."""
    T, H, W = depth_m.shape
    uv = keypoints_px[..., :2]
    ok = (keypoints_px[..., 2] >= KEYPOINT_CONFIDENCE) & np.all(np.isfinite(uv), axis=-1)
    u = np.clip(np.round(np.nan_to_num(uv[..., 0])).astype(int), 0, W - 1)
    v = np.clip(np.round(np.nan_to_num(uv[..., 1])).astype(int), 0, H - 1)
    ok &= (uv[..., 0] >= 0) & (uv[..., 0] <= W - 1) & (uv[..., 1] >= 0) & (uv[..., 1] <= H - 1)
    r = DEPTH_WINDOW_PX
    z = np.zeros(ok.shape)
    for t, h, k in zip(*np.nonzero(ok), strict=True):
        win = depth_m[t, max(0, v[t, h, k] - r) : v[t, h, k] + r + 1, max(0, u[t, h, k] - r) : u[t, h, k] + r + 1]
        win = win[np.isfinite(win) & (win > 0)]
        z[t, h, k] = np.median(win) if win.size else 0.0
    ok &= z > 0
    p_world = pixels_to_world(uv[..., 0], uv[..., 1], z, K, T_world_camera)
    return np.where(ok[..., None], p_world, np.nan), ok


def fit_similarity(src: np.ndarray, dst: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """Least-squares ``dst ≈ s · R @ src + t`` over (N, 3) point pairs (Umeyama 1991); returns s, R, t."""
    mu_s, mu_d = src.mean(0), dst.mean(0)
    a, b = src - mu_s, dst - mu_d
    U, S, Vt = np.linalg.svd(b.T @ a / len(src))
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    R = U @ D @ Vt
    s = float(np.trace(np.diag(S) @ D) / (a**2).sum(1).mean())
    return s, R, mu_d - s * R @ mu_s


@dataclass
class TrackPlacement:
    """How a track was put in the camera's world: ``p_world = scale · R @ p_track + t + drift_m[frame]``."""

    scale: float
    R: np.ndarray  # (3, 3)
    t: np.ndarray  # (3,) m
    drift_m: np.ndarray  # (T, 3) per-frame translation, m
    n_keypoints: int  # lifted keypoints available
    n_inliers: int  # of them, used in the fit
    residual_m: float  # median distance of the inliers to the placed track

    def apply(self, joints_track: np.ndarray) -> np.ndarray:
        out = joints_track.copy()
        out[..., :3, :3] = self.R @ joints_track[..., :3, :3]
        out[..., :3, 3] = self.scale * joints_track[..., :3, 3] @ self.R.T + self.t + self.drift_m[:, None]
        return out


def place_track(joints_track: np.ndarray, lifted_m: np.ndarray, valid: np.ndarray, fps: float) -> TrackPlacement:
    """Fit the placement of a (T, 52, 4, 4) track (already at the video's frames) onto the lifted hand
    keypoints (T, 2, 21, 3) with their (T, 2, 21) validity: one similarity over all frames, refitted on
    the inliers, and the per-frame median residual (median-filtered over ``DRIFT_WINDOW_S``), the two
    fitted in turn three times (a drift left in the points would tilt the similarity)."""
    kp = hand_keypoints_from_joints(joints_track)
    T = kp.shape[0]
    n = int(valid.sum())
    if n < 10:
        raise DemoFileError(
            f"only {n} hand keypoints have a confident detection and a depth reading; at least 10 are needed to "
            "place the track in the camera's world"
        )
    src, dst, frame = kp[valid], lifted_m[valid], np.nonzero(valid)[0]
    inl = np.ones(n, dtype=bool)
    drift = np.zeros((T, 3))
    for _ in range(3):  # alternate: the similarity on the drift-corrected points, then the drift
        target = dst - drift[frame]
        s, R, t = fit_similarity(src[inl], target[inl])
        res = np.linalg.norm(s * src @ R.T + t - target, axis=1)
        inl = res <= np.median(res[inl])  # the better half first: outliers pull a fit on all of them
        for _ in range(6):
            s, R, t = fit_similarity(src[inl], target[inl])
            res = np.linalg.norm(s * src @ R.T + t - target, axis=1)
            new = res < max(INLIER_M, 3.0 * float(np.median(res[inl])))
            if new.sum() < 10 or np.array_equal(new, inl):
                break
            inl = new
        placed = s * src @ R.T + t
        drift = _drift(dst - placed, frame, inl, T, fps)
    final = np.linalg.norm(placed + drift[frame] - dst, axis=1)
    return TrackPlacement(s, R, t, drift, n, int(inl.sum()), float(np.median(final[inl])))


def _drift(residual: np.ndarray, frame: np.ndarray, inl: np.ndarray, T: int, fps: float) -> np.ndarray:
    """(T, 3) per-frame median of the inliers' residuals, filled across frames without three of them and
    median-filtered over ``DRIFT_WINDOW_S``; zeros where fewer than two frames have one."""
    drift = np.full((T, 3), np.nan)
    for f in np.unique(frame[inl]):
        sel = inl & (frame == f)
        if sel.sum() >= 3:
            drift[f] = np.median(residual[sel], axis=0)
    have = np.isfinite(drift[:, 0])
    if have.sum() < 2:
        return np.zeros((T, 3))
    for k in range(3):
        drift[:, k] = np.interp(np.arange(T), np.nonzero(have)[0], drift[have, k])
    w = max(1, int(round(DRIFT_WINDOW_S * fps)) | 1)
    return median_filter(drift, size=(w, 1), mode="nearest")


def _npz(path: Path, what: str) -> np.ndarray:
    if not path.is_file():
        raise DemoFileError(f"{path}: no such file ({what})")
    with np.load(path, allow_pickle=False) as z:
        if "arr_0" not in z:
            raise DemoFileError(f"{path}: no array 'arr_0' ({what}); has {list(z.keys())}")
        return np.asarray(z["arr_0"])


def load_okami_release(
    rgbd_path: str | Path,
    smplh_traj: str | Path | list[dict[str, Any]],
    keypoints_px: np.ndarray,
    masks: np.ndarray | None = None,
    object_names: list[str] | None = None,
    hand_masks: np.ndarray | None = None,
    fps: float = 30.0,
    depth_units: str | None = None,
) -> HumanDemo:
    """Build a :class:`HumanDemo` from the release's RGB-D hdf5, its smplh_traj and ViTPose's 2D hand
    keypoints (``keypoints_px`` (T, 2, 21, 3) or the file's (T, 1, 2, 21, 3)), optionally with the object
    masks (T, H, W) ids 1..N, their names and HaMeR's hand masks (T, 2, H, W[, 1]) (the person's pixels).

    Args:
        fps: the video's frame rate (the release's hdf5 does not store it); the track's is derived from
            the two lengths and kept in ``meta["track_fps"]``.
        depth_units: 'mm' or 'm'; by default taken from the dataset's ``units`` attribute if present,
            else 'mm' for integer depth and 'm' for float depth.
    """
    where = str(rgbd_path)
    if not Path(rgbd_path).is_file():
        raise DemoFileError(f"{where}: no such file (the release's RGB-D video hdf5)")
    frames = smplh_traj if isinstance(smplh_traj, list) else load_smplh_traj(smplh_traj)
    with h5py.File(rgbd_path, "r") as f:
        rgb = read_dataset(f, OBS + "/agentview_rgb", where, ndim=4, dtype=np.uint8, last=3, what="(T, H, W, 3) uint8")
        depth = read_dataset(
            f, OBS + "/agentview_depth", where, ndim=3, shape=rgb.shape[:3], what=f"(T, H, W) = {rgb.shape[:3]}"
        )
        units = depth_units or (
            attr_str(f[OBS + "/agentview_depth"].attrs["units"])
            if "units" in f[OBS + "/agentview_depth"].attrs
            else ("mm" if np.issubdtype(depth.dtype, np.integer) else "m")
        )
        cfg = read_data_config(f, where)
    T, H, W = rgb.shape[:3]
    depth_m = depth.astype(np.float32) * (1e-3 if units == "mm" else 1.0)
    kp = np.asarray(keypoints_px, dtype=np.float64)
    if kp.ndim == 5:
        kp = kp[:, 0]
    if kp.shape != (T, 2, skeleton.N_HAND_KEYPOINTS, 3):
        raise DemoFileError(
            f"{where}: hand keypoints (hamer/vitpose_res.npz) have shape {kp.shape}; expected (T, [1,] 2, 21, 3) with "
            f"T = {T} video frames"
        )
    K = np.array([[cfg["fx"], 0.0, cfg["cx"]], [0.0, cfg["fy"], cfg["cy"]], [0.0, 0.0, 1.0]])
    joints_track = resample_track(joints_from_smplh_traj(frames), T)
    lifted, valid = lift_keypoints(kp, depth_m, K, cfg["T_world_camera"])
    try:
        placement = place_track(joints_track, lifted, valid, fps)
    except DemoFileError as e:
        raise DemoFileError(f"{where}: {e}") from e
    joints = placement.apply(joints_track)
    ids = names = None
    if masks is not None:
        ids = np.asarray(masks).astype(np.int32)
        if ids.shape != (T, H, W):
            raise DemoFileError(f"{where}: object masks (masks.npz) have shape {ids.shape}; expected {(T, H, W)}")
        n_obj = int(ids.max())
        names = {0: "background"} | {
            i: (object_names[i - 1] if object_names and i <= len(object_names) else f"object_{i}")
            for i in range(1, n_obj + 1)
        }
        if hand_masks is not None:
            hm = np.asarray(hand_masks)
            hm = hm[..., 0] if hm.ndim == 5 else hm
            if hm.shape != (T, 2, H, W):
                raise DemoFileError(
                    f"{where}: hand masks (hamer/hand_masks.npz) have shape {hm.shape}; expected (T, 2, H, W[, 1]) = "
                    f"{(T, 2, H, W)}"
                )
            ids[(ids == 0) & hm.any(axis=1)] = n_obj + 1
            names[n_obj + 1] = "person"
    return HumanDemo(
        rgb=rgb,
        depth_m=depth_m,
        fps=fps,
        joints_T_world=joints,
        hand_keypoints=hand_keypoints_from_joints(joints),
        instance_ids=ids,
        id_to_name=names,
        meta={
            "source": "okami_release",
            "track_frames": len(frames),
            "track_fps": fps * len(frames) / T,
            "placement": {
                "scale": placement.scale,
                "keypoints": placement.n_keypoints,
                "inliers": placement.n_inliers,
                "residual_m": placement.residual_m,
                "max_drift_m": float(np.abs(placement.drift_m).max()),
            },
        },
        **cfg,
    )


def load_okami_release_folder(folder: str | Path, rgbd_path: str | Path | None = None, fps: float = 30.0) -> HumanDemo:
    """:func:`load_okami_release` on a release annotation folder (see the module docstring); the RGB-D hdf5
    is ``config.json``'s ``original_file`` unless ``rgbd_path`` is given."""
    folder = Path(folder)
    if not folder.is_dir():
        raise DemoFileError(f"{folder}: not a folder (expected the release's annotations/human_demo/<demo>)")
    if rgbd_path is None:
        cfg_path = folder / "config.json"
        if not cfg_path.is_file():
            raise DemoFileError(f"{cfg_path}: no such file (its original_file names the RGB-D hdf5; or pass rgbd_path)")
        original = json.loads(cfg_path.read_text()).get("original_file")
        if not original:
            raise DemoFileError(f"{cfg_path}: no 'original_file' (the RGB-D hdf5)")
        rgbd_path = Path(original) if Path(original).is_absolute() else folder / original
    names = None
    if (folder / "text_description.json").is_file():
        names = list(json.loads((folder / "text_description.json").read_text()).get("objects", []))
    return load_okami_release(
        rgbd_path,
        folder / "smplh_traj.pkl",
        _npz(folder / "hamer" / "vitpose_res.npz", "ViTPose 2D hand keypoints"),
        masks=_npz(folder / "masks.npz", "Cutie object masks") if (folder / "masks.npz").is_file() else None,
        object_names=names,
        hand_masks=_npz(folder / "hamer" / "hand_masks.npz", "HaMeR hand masks")
        if (folder / "hamer" / "hand_masks.npz").is_file()
        else None,
        fps=fps,
    )


HAND_BOX_MARGIN_PX: int = 8
"""write_okami_release: a hand's mask is the person's pixels within this margin of its keypoints' box."""


def write_okami_release(demo: HumanDemo, folder: str | Path, track_fps: float = 20.0, camera: str = "iphone") -> Path:
    """Write a synthetic demo as the release's file set (for round-trip tests of the loader): the video
    hdf5 with uint16 mm depth and no units attribute, the track pelvis-relative in SLAHMR-like axes
    (the first camera frame turned as ``smplh_normalization.py`` turns it) at ``track_fps``, and in
    place of ViTPose, HaMeR and Cutie outputs the projections of the demo's own keypoints, hand pixels
    and instance masks — the files' formats, not those models' outputs. Returns the folder."""
    if demo.instance_ids is None:
        raise ValueError("write_okami_release needs a demo with instance masks (a synthetic one)")
    folder = Path(folder)
    (folder / "hamer").mkdir(parents=True, exist_ok=True)
    T, H, W = demo.rgb.shape[:3]
    rgbd = folder / "human_demo.hdf5"
    with h5py.File(rgbd, "w") as f:
        f.create_dataset(OBS + "/agentview_rgb", data=demo.rgb, compression="gzip")
        depth_mm = np.clip(np.round(demo.depth_m * 1000.0), 0, np.iinfo(np.uint16).max).astype(np.uint16)
        f.create_dataset(OBS + "/agentview_depth", data=depth_mm, compression="gzip")
        f["data"].attrs["data_config"] = json.dumps(
            {
                "intrinsics": {camera: {"fx": demo.fx, "fy": demo.fy, "cx": demo.cx, "cy": demo.cy}},
                "extrinsics": {
                    camera: {
                        "translation": demo.T_world_camera[:3, 3].tolist(),
                        "rotation": demo.T_world_camera[:3, :3].tolist(),
                    }
                },
            }
        )
    (folder / "config.json").write_text(json.dumps({"original_file": str(rgbd.resolve()), "mode": "human_demo"}))
    names = demo.id_to_name or {}
    objects = [(i, n) for i, n in sorted(names.items()) if n not in ("background", "table", "person", "human")]
    (folder / "text_description.json").write_text(json.dumps({"objects": [n for _, n in objects]}))
    masks = np.zeros((T, H, W), dtype=np.uint8)
    for k, (i, _) in enumerate(objects):
        masks[demo.instance_ids == i] = k + 1
    np.savez_compressed(folder / "masks.npz", masks)

    T_camera_world = np.linalg.inv(demo.T_world_camera)
    p_cam = demo.hand_keypoints @ T_camera_world[:3, :3].T + T_camera_world[:3, 3]
    uv = np.stack(
        [demo.fx * p_cam[..., 0] / p_cam[..., 2] + demo.cx, demo.fy * p_cam[..., 1] / p_cam[..., 2] + demo.cy], -1
    )
    np.savez_compressed(
        folder / "hamer" / "vitpose_res.npz", np.concatenate([uv, np.ones(uv.shape[:-1] + (1,))], -1)[:, None]
    )
    person = np.isin(demo.instance_ids, [i for i, n in names.items() if n in ("person", "human")])
    hands = np.zeros((T, 2, H, W, 1), dtype=np.uint8)
    m = HAND_BOX_MARGIN_PX
    for t in range(T):
        for h in range(2):
            lo = np.floor(uv[t, h].min(0)).astype(int) - m
            hi = np.ceil(uv[t, h].max(0)).astype(int) + m
            box = np.zeros((H, W), dtype=bool)
            box[max(0, lo[1]) : max(0, hi[1] + 1), max(0, lo[0]) : max(0, hi[0] + 1)] = True
            hands[t, h, ..., 0] = box & person[t]
    np.savez_compressed(folder / "hamer" / "hand_masks.npz", hands)

    n_track = int(np.floor(T * track_fps / demo.fps))
    track = resample_track(demo.joints_T_world, n_track)
    R_track_world = RELEASE_TRACK_AXES.as_matrix() @ T_camera_world[:3, :3]
    track[..., :3, :3] = R_track_world @ track[..., :3, :3]
    pos = track[..., :3, 3] @ R_track_world.T
    track[..., :3, 3] = pos - pos[:, :1]  # pelvis-relative, as the release writes it
    wrists = [skeleton.SMPLH_JOINTS.index(f"{s}_wrist") for s in skeleton.HANDS]
    frames = [
        {
            "body": track[t],
            "left_fingers": np.linalg.inv(track[t, wrists[0]])
            @ track[t, skeleton.LEFT_HAND_OFFSET : skeleton.LEFT_HAND_OFFSET + 15],
            "right_fingers": np.linalg.inv(track[t, wrists[1]])
            @ track[t, skeleton.RIGHT_HAND_OFFSET : skeleton.RIGHT_HAND_OFFSET + 15],
        }
        for t in range(n_track)
    ]
    with open(folder / "smplh_traj.pkl", "wb") as fh:
        pickle.dump(frames, fh)
    return folder
