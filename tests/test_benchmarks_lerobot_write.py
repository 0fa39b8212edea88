"""benchmarks/lerobot_write.py: both write paths over a stored run, and a run folder without episodes."""

from __future__ import annotations

import json

import pytest


@pytest.fixture(scope="module")
def bench(load_benchmark):
    return load_benchmark("lerobot_write")


def test_writes_a_stored_run_both_ways_with_every_frame(bench, generated_drawer, tmp_path, capsys):
    out, summary = generated_drawer
    assert bench.main([str(out), "--json", str(tmp_path / "w.json")]) == 0
    doc = json.loads((tmp_path / "w.json").read_text())
    assert doc["frames"] == summary["frames_kept"] and doc["same_frames"] and doc["max_diff"] == 0.0
    assert len(doc["times_s"]["png"]) == len(doc["times_s"]["streaming"]) == 1
    assert "streaming / png" in capsys.readouterr().out


def test_a_folder_without_stored_episodes_is_named(bench, tmp_path):
    with pytest.raises(SystemExit, match=str(tmp_path / "okami" / "episodes")):
        bench.main([str(tmp_path)])
