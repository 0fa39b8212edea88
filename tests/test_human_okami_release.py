"""The OKAMI release's file set: its track placed in the camera's world, and plans from it equal to the
native file's."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from okami_envs.human import DemoFileError, read_demo, skeleton
from okami_envs.human.okami_release import (
    fit_similarity,
    hand_keypoints_from_joints,
    joints_from_smplh_traj,
    lift_keypoints,
    load_okami_release_folder,
    load_smplh_traj,
    place_track,
    resample_track,
    write_okami_release,
)
from okami_expert.planner import Planner

BOUNDARY_FRAMES = 3
"""Step boundaries of the release-format plan may differ from the native plan's by this many frames."""


def _steps(plan):
    return [(s.segment_type, s.moving_arm, s.target_object, s.reference_object, s.relation) for s in plan.steps]


@pytest.mark.parametrize("task", ["drawer", "salt"])
def test_the_release_file_set_plans_like_the_native_file(record_demo, tmp_path, task):
    native = read_demo(record_demo(task, 1, 0))
    folder = write_okami_release(native, tmp_path / "annotations" / task, track_fps=20.0, camera="iphone")
    # the files are the release's: camera named iphone, depth without units, a track at its own rate, pelvis-relative
    with h5py.File(folder / "human_demo.hdf5") as f:
        assert list(json.loads(f["data"].attrs["data_config"])["intrinsics"]) == ["iphone"]
        assert "units" not in f["data/human_demo/obs/agentview_depth"].attrs
    frames = load_smplh_traj(folder / "smplh_traj.pkl")
    assert len(frames) == int(native.n_frames * 20 / 30) < native.n_frames
    assert np.allclose([fr["body"][0, :3, 3] for fr in frames], 0.0)
    assert np.load(folder / "hamer" / "vitpose_res.npz")["arr_0"].shape == (native.n_frames, 1, 2, 21, 3)

    demo = load_okami_release_folder(folder)
    assert demo.meta["track_fps"] == pytest.approx(20.0, abs=0.2)
    assert demo.n_frames == native.n_frames and demo.fx == native.fx
    assert "table" not in demo.id_to_name.values() and "person" in demo.id_to_name.values()
    # placed from the hands: the hands within 2 cm, the arms within 3 cm (the legs, 1 m from the hands, are
    # further off and unused)
    kp_err = np.linalg.norm(demo.hand_keypoints - native.hand_keypoints, axis=-1)
    assert np.median(kp_err) < 0.01 and kp_err.max() < 0.02, (np.median(kp_err), kp_err.max())
    arm = [skeleton.SMPLH_JOINTS.index(f"{s}_{j}") for s in skeleton.HANDS for j in ("shoulder", "elbow", "wrist")]
    arm_err = np.linalg.norm(demo.joints_T_world[:, arm, :3, 3] - native.joints_T_world[:, arm, :3, 3], axis=-1)
    assert arm_err.max() < 0.03, arm_err.max(axis=0)

    a, b = Planner().plan(native, "native"), Planner().plan(demo, "release")
    assert _steps(b) == _steps(a)
    assert set(b.task_relevant_objects) == set(a.task_relevant_objects)
    gaps = [abs(x.start_frame - y.start_frame) for x, y in zip(a.steps, b.steps, strict=True)]
    assert max(gaps) <= BOUNDARY_FRAMES, ([s.start_frame for s in a.steps], [s.start_frame for s in b.steps])


def test_resampling_interpolates_positions_and_rotations():
    n = 20
    track = np.tile(np.eye(4), (n, 2, 1, 1))
    track[:, 0, :3, 3] = np.arange(n)[:, None] * [0.01, 0.0, 0.0]
    track[:, 1, :3, :3] = Rotation.from_euler("z", np.arange(n)[:, None] * 0.05).as_matrix()
    out = resample_track(track, 30)  # a 20-frame track under a 30-frame video
    u = np.arange(30) * 20 / 30
    np.testing.assert_allclose(out[:, 0, 0, 3], np.minimum(u, n - 1) * 0.01, atol=1e-12)
    np.testing.assert_allclose(
        Rotation.from_matrix(out[:, 1, :3, :3]).as_euler("xyz")[:, 2], np.minimum(u, n - 1) * 0.05, atol=1e-9
    )


def test_similarity_and_placement_recover_a_known_transform_through_outliers():
    rng = np.random.default_rng(0)
    s, R, t = 1.1, Rotation.from_euler("xyz", [0.3, -1.2, 2.0]).as_matrix(), np.array([0.5, -0.2, 1.0])
    src = rng.normal(0, 0.3, (200, 3))
    s2, R2, t2 = fit_similarity(src, s * src @ R.T + t)
    assert s2 == pytest.approx(s) and np.allclose(R2, R) and np.allclose(t2, t)

    T = 60
    joints = np.tile(np.eye(4), (T, 52, 1, 1))
    joints[..., :3, 3] = rng.normal(0, 0.3, (52, 3)) + np.sin(np.arange(T) / 9.0)[:, None, None] * 0.1
    drift = np.linspace(0, 0.02, T)[:, None] * [1.0, 0.0, 0.0]  # the body leans 2 cm over the clip
    kp_world = s * hand_keypoints_from_joints(joints) @ R.T + t + drift[:, None, None]
    lifted = kp_world.copy()
    bad = rng.random(lifted.shape[:-1]) < 0.25  # depth on an object in front of the finger
    lifted[bad] += [0.0, 0.0, 0.15]
    placement = place_track(joints, lifted, np.ones(lifted.shape[:-1], dtype=bool), fps=30.0)
    placed = hand_keypoints_from_joints(placement.apply(joints))
    assert np.abs(placed - kp_world).max() < 0.003
    assert placement.n_inliers == pytest.approx((~bad).sum(), rel=0.02)


def test_lifting_reads_the_depth_window_and_skips_unconfident_or_outside_keypoints():
    depth = np.full((1, 40, 60), 1.0, dtype=np.float32)
    depth[0, 20, 30] = 0.0  # a hole under the keypoint: the window's median still reads the surface
    K = np.array([[100.0, 0, 30.0], [0, 100.0, 20.0], [0, 0, 1]])
    kp = np.zeros((1, 2, 21, 3))
    kp[0, :, :] = [30.0, 20.0, 0.9]
    kp[0, 0, 1, 2] = 0.1  # unconfident
    kp[0, 0, 2, :2] = [70.0, 20.0]  # outside the image
    T_world_camera = np.eye(4)
    T_world_camera[:3, 3] = [0.0, 0.0, 2.0]
    pts, ok = lift_keypoints(kp, depth, K, T_world_camera)
    assert ok.sum() == 40 and not ok[0, 0, 1] and not ok[0, 0, 2]
    np.testing.assert_allclose(pts[0, 1, 0], [0.0, 0.0, 3.0])


def test_finger_joints_recompose_on_the_wrist_and_tips_extend_the_last_phalanx():
    rng = np.random.default_rng(1)
    body = np.tile(np.eye(4), (52, 1, 1))
    body[:, :3, 3] = rng.normal(0, 0.3, (52, 3))
    fingers = np.tile(np.eye(4), (15, 1, 1))
    fingers[:, :3, 3] = rng.normal(0, 0.05, (15, 3))
    joints = joints_from_smplh_traj([{"body": body, "left_fingers": fingers, "right_fingers": fingers}])
    wrist = body[skeleton.SMPLH_JOINTS.index("right_wrist")]
    np.testing.assert_allclose(joints[0, skeleton.SMPLH_JOINTS.index("right_index1")], wrist @ fingers[0])
    kp = hand_keypoints_from_joints(joints)[0, 1]
    idx1, idx2, idx3 = (joints[0, skeleton.SMPLH_JOINTS.index(f"right_index{k}"), :3, 3] for k in (1, 2, 3))
    np.testing.assert_allclose(kp[5], idx1)
    np.testing.assert_allclose(kp[8], idx3 + 0.8 * (idx3 - idx2))
    with pytest.raises(DemoFileError, match="frame 0 lacks"):
        joints_from_smplh_traj([{"body": np.eye(4)}])


def test_bad_release_files_name_the_file_and_the_expected_shape(record_demo, tmp_path):
    folder = write_okami_release(read_demo(record_demo("drawer", 1, 0)), tmp_path / "rel")
    kp = np.load(folder / "hamer" / "vitpose_res.npz")["arr_0"]
    np.savez(folder / "hamer" / "vitpose_res.npz", kp[:-3])
    with pytest.raises(DemoFileError, match=r"human_demo\.hdf5: hand keypoints .* expected \(T, \[1,\] 2, 21, 3\)"):
        load_okami_release_folder(folder)
    kp[..., 2] = 0.0  # no confident detection anywhere
    np.savez(folder / "hamer" / "vitpose_res.npz", kp)
    with pytest.raises(DemoFileError, match="only 0 hand keypoints"):
        load_okami_release_folder(folder)
    (folder / "hamer" / "vitpose_res.npz").unlink()
    with pytest.raises(DemoFileError, match=r"vitpose_res\.npz: no such file"):
        load_okami_release_folder(folder)
    with pytest.raises(DemoFileError, match="not a folder"):
        load_okami_release_folder(tmp_path / "missing")
