import json

from okami_envs import cli_demo as demo


def test_demo_closes_the_drawer_and_writes_results(tmp_path, capsys):
    assert demo.main(["--task", "drawer", "--seed", "3", "--out", str(tmp_path), "--no-video"]) == 0
    out = capsys.readouterr().out
    assert "close the drawer: yes (still open" in out
    res = json.loads((tmp_path / "results.json").read_text())
    assert res["success_rate"] == 1.0 and res["episodes"][0]["seed"] == 3


def test_an_out_that_is_a_file_exits_2(tmp_path, capsys):
    blocker = tmp_path / "f"
    blocker.write_text("")
    assert demo.main(["--out", str(blocker)]) == 2
    assert "exists and is a file" in capsys.readouterr().err
