"""``okami-imitate``: episodes, the 95% interval, the JSON layout; bad input exits 2."""

from __future__ import annotations

import json

import pytest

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
    assert (
        main(
            [
                "--task",
                "drawer",
                "--demo",
                str(record_demo("drawer", 1, 0)),
                "--episodes",
                "1",
                "--no-vision",
                "--json",
                str(out),
            ]
        )
        == 0
    )
    doc = json.loads(out.read_text())
    assert set(doc) >= {"success_rate", "ci95", "episodes"}
    assert (
        doc["episodes"][0]["seed"] == 0
        and isinstance(doc["episodes"][0]["success"], bool)
        and doc["episodes"][0]["reason"]
    )
    printed = capsys.readouterr()
    assert "okami (ground-truth: simulator object state (ground truth)), drawer" in printed.out
    assert doc["localisation"] == "ground-truth"
    # stderr is not a terminal here, so the progress bar is off and each episode gets a log line
    assert "okami (ground-truth) drawer: episode 1/1 (seed 0) " in printed.err


def test_localisation_modes_and_the_no_vision_alias(capsys):
    from okami_envs.cli import ArgumentParser
    from okami_expert.cli_imitate import add_localisation_args

    p = ArgumentParser(prog="x")
    add_localisation_args(p)
    assert p.parse_args([]).localisation == "vision"
    assert p.parse_args(["--no-vision"]).localisation == "ground-truth"
    assert p.parse_args(["--localisation", "oracle-masks"]).localisation == "oracle-masks"
    with pytest.raises(SystemExit):
        p.parse_args(["--localisation", "oracle-masks", "--no-vision"])
    with pytest.raises(SystemExit):
        p.parse_args(["--localisation", "segmentation"])


def test_bad_input_exits_2(tmp_path, capsys):
    assert main(["--task", "cooking"]) == 2
    assert main(["--task", "drawer", "--demo", str(tmp_path / "none.hdf5")]) == 2
    err = capsys.readouterr().err
    assert "unknown task" in err and "none.hdf5" in err
    assert main(["--task", "drawer", "--release-open-per-step", "0"]) == 2
    assert "--release-open-per-step: release_open_per_step must be in (0, 1], got 0.0" in capsys.readouterr().err
    assert main(["--task", "toy", "--across-skew-deg", "90"]) == 2
    assert "--across-skew-deg: across_skew_deg must be in [0, 90), got 90.0" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["--episodes", "0"], "argument --episodes: must be at least 1, got 0"),
        (["--episodes", "-1"], "argument --episodes: must be at least 1, got -1"),
        (["--seed", "-5"], "argument --seed: must be 0 or more, got -5"),
        (["--method", "dmp"], "argument --method: invalid choice"),
        (["--thumb-bend", "straight"], "argument --thumb-bend: invalid choice"),
    ],
)
def test_bad_numbers_and_choices_exit_2_with_one_line(args, match, capsys):
    with pytest.raises(SystemExit) as e:
        main(["--task", "drawer", *args])
    err = capsys.readouterr().err
    assert e.value.code == 2 and match in err and len(err.strip().splitlines()) == 1, err


def test_an_unwritable_output_stops_before_any_work(record_demo, tmp_path, capsys, monkeypatch):
    from okami_expert import planner

    monkeypatch.setattr(
        planner.Planner, "plan_file", lambda *a, **k: pytest.fail("planned before checking the outputs")
    )
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    for opt in ("--json", "--video"):
        assert main(["--task", "drawer", "--demo", str(record_demo("drawer", 1, 0)), opt, str(blocker / "out")]) == 2
        assert f"{opt} {blocker / 'out'}: {blocker} is a file" in capsys.readouterr().err


def test_a_demo_of_another_task_is_refused(record_demo, capsys):
    assert main(["--task", "salt", "--demo", str(record_demo("drawer", 1, 0))]) == 2
    assert "a demo of task 'drawer', not 'salt' (use --task drawer)" in capsys.readouterr().err


def test_ctrl_c_keeps_the_finished_episodes(record_demo, tmp_path, capsys, monkeypatch):
    """Ctrl-C during the second episode: the first is written, marked interrupted, one line, exit 130."""
    from okami_envs import rollout as rollout_mod

    real = rollout_mod.rollout
    calls = []

    def interrupted_second(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(rollout_mod, "rollout", interrupted_second)
    out = tmp_path / "r.json"
    code = main(
        [
            "--task",
            "drawer",
            "--demo",
            str(record_demo("drawer", 1, 0)),
            "--episodes",
            "5",
            "--no-vision",
            "--json",
            str(out),
        ]
    )
    doc = json.loads(out.read_text())
    err = capsys.readouterr().err
    assert code == 130 and doc["interrupted"] is True and [r["seed"] for r in doc["episodes"]] == [0]
    assert "interrupted; kept 1 finished episode(s)" in err and "Traceback" not in err
