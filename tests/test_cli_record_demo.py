"""``okami-record-demo``: a demo file with its preview and contact sheet; bad input is one line, exit 2."""

from __future__ import annotations

import pytest

from okami_envs import cli_record_demo
from okami_envs.human import bundled, read_demo, record
from okami_envs.video import read_mp4


def test_record_cli_writes_demo_preview_and_contact_sheet(tmp_path, capsys, monkeypatch):
    out = tmp_path / "demos" / "drawer.hdf5"
    assert cli_record_demo.main(["--task", "drawer", "--demonstrator", "2", "--seed", "3", "--out", str(out)]) == 0
    assert "success True" in capsys.readouterr().out
    demo = read_demo(out)
    assert read_mp4(out.with_suffix(".mp4")).shape[0] == demo.n_frames
    assert (tmp_path / "demos" / "drawer_sheet.png").stat().st_size > 10_000
    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path / "cache"))
    assert bundled.default_demo_path("drawer").parent == tmp_path / "cache" / "demos"
    with pytest.raises(ValueError, match="unknown demonstrator 7"):
        record.record("drawer", 7, 0, tmp_path / "x.hdf5")


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["--task", "cook"], "unknown task 'cook'; valid: ['bagging', 'drawer', 'laptop', 'salt', 'snacks', 'toy']"),
        (["--task", "drawer", "--demonstrator", "7"], "unknown demonstrator 7; valid: [1, 2, 3]"),
        (["--task", "drawer", "--distractors", "9", "--out", "x.hdf5"], "--distractors 9 must be in [0, 8]"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args, match, capsys):
    assert cli_record_demo.main(args) == 2
    err = capsys.readouterr().err
    assert match in err and len(err.strip().splitlines()) == 1, err


def test_a_noisy_recording_without_out_goes_to_its_own_cache_name(tmp_path, monkeypatch, capsys):
    """``--noise`` without ``--out`` must not overwrite the clean bundled default."""
    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path))
    written = []

    def fake(task, demonstrator, seed, out, **kwargs):
        written.append(out)
        return out, {"task_success": True, "steps": [{"kind": "grasp", "start_frame": 0, "end_frame": 9}]}

    monkeypatch.setattr(cli_record_demo, "record", fake)
    assert cli_record_demo.main(["--task", "salt", "--noise", "1", "--mask-noise", "0.5"]) == 0
    assert written == [bundled.default_demo_path("salt", 1, 0, 1.0, 0.5)] != [bundled.default_demo_path("salt")]
