"""The human demo file: round trip and clear errors on bad files (the release's file set: test_human_okami_release)."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest

from okami_envs.human import DemoFileError, HumanDemo, read_demo, read_ground_truth, skeleton, write_demo
from okami_envs.human.okami_release import hand_keypoints_from_joints


def _demo(T=5, H=12, W=16, masks=True) -> HumanDemo:
    rng = np.random.default_rng(0)
    joints = np.tile(np.eye(4), (T, 52, 1, 1))
    joints[..., :3, 3] = rng.normal(0, 0.3, (T, 52, 3))
    Tc = np.eye(4)
    Tc[:3, 3] = [1.0, 0.0, 1.5]
    return HumanDemo(
        rgb=rng.integers(0, 255, (T, H, W, 3), dtype=np.uint8),
        depth_m=rng.uniform(0.5, 2.0, (T, H, W)).astype(np.float32),
        fx=200.0,
        fy=201.0,
        cx=7.5,
        cy=5.5,
        T_world_camera=Tc,
        fps=30.0,
        joints_T_world=joints,
        hand_keypoints=hand_keypoints_from_joints(joints),
        instance_ids=rng.integers(0, 3, (T, H, W)).astype(np.int32) if masks else None,
        id_to_name={0: "background", 1: "bowl", 2: "bottle"} if masks else None,
        meta={"source": "synthetic", "task": "salt"},
    )


@pytest.mark.parametrize("units", ["mm", "m"])
def test_round_trip(tmp_path, units):
    demo = _demo()
    path = write_demo(
        tmp_path / "d.hdf5",
        demo,
        ground_truth={"boundaries": [0, 3], "steps": [{"target": "bottle"}], "arr": np.arange(4)},
        depth_units=units,
    )
    back = read_demo(path)
    np.testing.assert_array_equal(back.rgb, demo.rgb)
    np.testing.assert_allclose(back.depth_m, demo.depth_m, atol=6e-4 if units == "mm" else 0)
    np.testing.assert_allclose(back.joints_T_world, demo.joints_T_world, atol=1e-6)
    np.testing.assert_allclose(back.hand_keypoints, demo.hand_keypoints, atol=1e-6)
    np.testing.assert_array_equal(back.instance_ids, demo.instance_ids)
    assert back.id_to_name == demo.id_to_name and back.meta == demo.meta
    assert (back.fx, back.fy, back.cx, back.cy, back.fps) == (200.0, 201.0, 7.5, 5.5, 30.0)
    np.testing.assert_allclose(back.T_world_camera, demo.T_world_camera)
    gt = read_ground_truth(path)
    assert gt["boundaries"] == [0, 3] and gt["steps"][0]["target"] == "bottle"
    np.testing.assert_array_equal(gt["arr"], np.arange(4))
    with h5py.File(path) as f:  # the OKAMI release's layout
        assert f["data/human_demo/obs/agentview_rgb"].shape == (5, 12, 16, 3)
        assert "front_camera" in json.loads(f["data"].attrs["data_config"])["intrinsics"]
    assert not (tmp_path / "d.hdf5.partial").exists()


def test_real_recording_has_no_masks_or_ground_truth(tmp_path):
    path = write_demo(tmp_path / "real.hdf5", _demo(masks=False))
    demo = read_demo(path)
    assert demo.instance_ids is None and demo.id_to_name is None
    with pytest.raises(DemoFileError, match="no /ground_truth group"):
        read_ground_truth(path)


def test_accessors_follow_the_skeleton_orders():
    demo = _demo()
    np.testing.assert_array_equal(demo.joint("right_wrist"), demo.joints_T_world[:, 21])
    np.testing.assert_array_equal(demo.hand("right"), demo.hand_keypoints[:, 1])
    assert skeleton.N_SMPLH_JOINTS == 52 and skeleton.SMPLH_JOINTS[37] == "right_index1"
    assert skeleton.MANO_KEYPOINTS[4] == "thumb_tip" and skeleton.MANO_KEYPOINTS[20] == "pinky_tip"


def _corrupt(tmp_path, edit):
    path = write_demo(tmp_path / "bad.hdf5", _demo())
    with h5py.File(path, "a") as f:
        edit(f)
    return path


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda f: f.__delitem__("data/human_demo/human_motion"),
            r"bad\.hdf5: missing dataset data/human_demo/human_motion/joints_T_world",
        ),
        (
            lambda f: f["data/human_demo/obs"].__delitem__("agentview_rgb"),
            r"missing dataset data/human_demo/obs/agentview_rgb; found \['agentview_depth'\]",
        ),
        (
            lambda f: (
                f["data/human_demo/obs"].__delitem__("agentview_rgb"),
                f.create_dataset("data/human_demo/obs/agentview_rgb", data=np.zeros((5, 12, 16, 3), np.float32)),
            ),
            r"agentview_rgb has dtype float32; expected \(T, H, W, 3\) uint8",
        ),
        (
            lambda f: (
                f["data/human_demo/obs"].__delitem__("agentview_depth"),
                f.create_dataset(
                    "data/human_demo/obs/agentview_depth", data=np.zeros((5, 12, 15), np.uint16)
                ).attrs.__setitem__("units", "mm"),
            ),
            r"agentview_depth has shape \(5, 12, 15\); expected \(T, H, W\) = \(5, 12, 16\)",
        ),
        (
            lambda f: f["data/human_demo/obs/agentview_depth"].attrs.__delitem__("units"),
            r"agentview_depth has no 'units' attribute; expected 'm'",
        ),
        (
            lambda f: f["data/human_demo/obs/agentview_depth"].attrs.__setitem__("units", "cm"),
            r"units 'cm'; expected 'm' or 'mm'",
        ),
        (
            lambda f: (
                f["data/human_demo/human_motion"].__delitem__("hand_keypoints"),
                f.create_dataset("data/human_demo/human_motion/hand_keypoints", data=np.zeros((5, 2, 20, 3))),
            ),
            r"hand_keypoints has shape \(5, 2, 20, 3\); expected \(T, 2, 21, 3\)",
        ),
        (lambda f: f["data"].attrs.__delitem__("data_config"), r"no 'data_config'"),
        (
            lambda f: f["data"].attrs.__setitem__("data_config", json.dumps({"intrinsics": {}})),
            r"intrinsics\.<camera>.*one of \('front_camera', 'iphone'\)",
        ),
        (lambda f: f["data/human_demo/masks"].attrs.__delitem__("id_to_name"), r"masks has no 'id_to_name'"),
    ],
)
def test_bad_files_name_the_file_field_and_expectation(tmp_path, edit, message):
    path = _corrupt(tmp_path, edit)
    with pytest.raises(DemoFileError, match=message):
        read_demo(path)


def _with_config(**intrinsics):
    def edit(f):
        cfg = json.loads(f["data"].attrs["data_config"])
        cfg["intrinsics"]["front_camera"].update(intrinsics)
        f["data"].attrs["data_config"] = json.dumps(cfg)

    return edit


def _replace(key, data, units=None):
    def edit(f):
        del f[key]
        ds = f.create_dataset(key, data=data)
        if units:
            ds.attrs["units"] = units

    return edit


def _one_frame(f):
    for key in (
        "obs/agentview_rgb",
        "obs/agentview_depth",
        "human_motion/joints_T_world",
        "human_motion/hand_keypoints",
        "masks/instance_ids",
    ):
        _replace(f"data/human_demo/{key}", f[f"data/human_demo/{key}"][:1])(f)
    f["data/human_demo/obs/agentview_depth"].attrs["units"] = "mm"


@pytest.mark.parametrize(
    "edit, message",
    [
        (_with_config(fx=0.0), r"intrinsics.front_camera.fx = 0.0; expected a positive focal length"),
        (_with_config(fy=-3.0), r"intrinsics.front_camera.fy = -3.0"),
        (
            _replace("data/human_demo/obs/agentview_depth", np.zeros((5, 12, 16), np.uint16), units="mm"),
            r"agentview_depth is zero everywhere",
        ),
        (_one_frame, r"agentview_rgb has 1 frame\(s\); a demonstration needs at least 2"),
    ],
)
def test_degenerate_demos_are_refused(tmp_path, edit, message):
    with pytest.raises(DemoFileError, match=message):
        read_demo(_corrupt(tmp_path, edit))


def test_a_damaged_chunk_names_the_file_and_the_dataset(tmp_path):
    """Bytes of a compressed chunk overwritten on disk: h5py's bare OSError becomes a DemoFileError."""
    path = write_demo(tmp_path / "d.hdf5", _demo(T=8, H=48, W=64))
    with h5py.File(path, "r") as f:
        offset = f["data/human_demo/obs/agentview_rgb"].id.get_chunk_info(3).byte_offset
    with open(path, "r+b") as fh:
        fh.seek(offset)
        fh.write(b"\xff" * 64)
    with pytest.raises(
        DemoFileError, match=r"d\.hdf5: data/human_demo/obs/agentview_rgb cannot be read, the file is damaged"
    ):
        read_demo(path)


def test_not_a_file_and_not_hdf5(tmp_path):
    with pytest.raises(DemoFileError, match="no such file"):
        read_demo(tmp_path / "nope.hdf5")
    (tmp_path / "x.hdf5").write_text("hello")
    with pytest.raises(DemoFileError, match="not an hdf5 file"):
        read_demo(tmp_path / "x.hdf5")


def test_writer_rejects_inconsistent_arrays(tmp_path):
    demo = _demo()
    demo.hand_keypoints = demo.hand_keypoints[:-1]
    with pytest.raises(DemoFileError, match=r"hand_keypoints must have shape \(5, 2, 21, 3\)"):
        write_demo(tmp_path / "w.hdf5", demo)
