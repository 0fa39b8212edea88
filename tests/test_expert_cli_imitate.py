"""``okami-imitate``: episodes, the 95% interval, the JSON layout; bad input exits 2."""

from __future__ import annotations

import json

from okami_expert.cli_imitate import main, wilson_ci95


def test_wilson_interval():
    lo, hi = wilson_ci95(50, 50)
    assert hi == 1.0 and 0.92 < lo < 0.94
    lo, hi = wilson_ci95(0, 10)
    assert lo == 0.0 and 0.27 < hi < 0.29
    lo, hi = wilson_ci95(5, 10)
    assert lo < 0.5 < hi


def test_one_episode_writes_the_json(record_demo, tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["--task", "drawer", "--demo", str(record_demo("drawer", 1, 0)), "--episodes", "1", "--no-vision", "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert set(doc) >= {"success_rate", "ci95", "episodes"}
    assert doc["episodes"][0]["seed"] == 0 and isinstance(doc["episodes"][0]["success"], bool) and doc["episodes"][0]["reason"]
    assert "okami without vision, drawer" in capsys.readouterr().out


def test_bad_input_exits_2(tmp_path, capsys):
    assert main(["--task", "cooking"]) == 2
    assert main(["--task", "drawer", "--demo", str(tmp_path / "none.hdf5")]) == 2
    err = capsys.readouterr().err
    assert "unknown task" in err and "none.hdf5" in err
