"""``okami-plan``: writes the plan and its figures; bad input exits 2 with a message naming the file."""

from __future__ import annotations

import json

import imageio.v3 as iio

from okami_expert.cli_plan import main


def test_cli_writes_plan_and_figures(record_demo, tmp_path, capsys):
    out = tmp_path / "plans" / "drawer"
    assert main(["--demo", str(record_demo("drawer", 1, 0)), "--out", str(out)]) == 0
    doc = json.loads((out / "plan.json").read_text())
    assert [s["segment_type"] for s in doc["steps"]] == ["reach", "manipulation", "release"]
    assert {"start_frame", "end_frame", "segment_type", "moving_arm", "target_object", "reference_object"} <= set(
        doc["steps"][0]
    )
    assert iio.imread(out / "speed.png").shape[2] in (3, 4)
    sheet = iio.imread(out / "keyframes.png")
    assert sheet.shape[0] == 3 * 2 * 240  # one row per step, frames shown at 2×
    assert "step 1" in capsys.readouterr().out


def test_cli_bad_demo_exits_2(tmp_path, capsys):
    assert main(["--demo", str(tmp_path / "missing.hdf5"), "--out", str(tmp_path / "p")]) == 2
    assert "missing.hdf5: no such file" in capsys.readouterr().err


def test_an_out_that_is_a_file_exits_2_before_planning(record_demo, tmp_path, capsys):
    blocker = tmp_path / "plan_here"
    blocker.write_text("")
    assert main(["--demo", str(record_demo("drawer", 1, 0)), "--out", str(blocker)]) == 2
    assert f"--out {blocker}: exists and is a file" in capsys.readouterr().err


def test_cli_plans_from_an_okami_release_folder(record_demo, tmp_path, capsys):
    from okami_envs.human import read_demo
    from okami_envs.human.okami_release import write_okami_release

    folder = write_okami_release(read_demo(record_demo("drawer", 1, 0)), tmp_path / "annotations" / "drawer")
    out = tmp_path / "plans" / "drawer"
    assert main(["--release", str(folder), "--out", str(out), "--no-figures"]) == 0
    doc = json.loads((out / "plan.json").read_text())
    assert [s["segment_type"] for s in doc["steps"]] == ["reach", "manipulation", "release"]
    assert read_demo(out / "demo.hdf5").meta["source"] == "okami_release"
    assert "lifted hand keypoints" in capsys.readouterr().out
    assert main(["--release", str(tmp_path / "nowhere"), "--out", str(tmp_path / "p")]) == 2
    assert "nowhere: not a folder" in capsys.readouterr().err
