"""``okami-eval``: a trained policy through the rollout seam on held-out layouts."""

from __future__ import annotations

import json

from policies import evaluate


def _exit(argv: list[str]) -> int:
    try:
        return evaluate.main(argv)
    except SystemExit as e:
        return int(e.code or 0)


def test_one_episode_on_a_held_out_layout(trained_tiny, tmp_path, capsys):
    out, _ = trained_tiny
    res = tmp_path / "r.json"
    assert (
        _exit(["--policy", str(out), "--task", "drawer", "--episodes", "1", "--device", "cpu", "--json", str(res)]) == 0
    )
    doc = json.loads(res.read_text())
    assert doc["policy_type"] == "act_dinov2" and len(doc["episodes"]) == 1
    assert doc["episodes"][0]["seed"] == 2, "the first seed after the training dataset's (0-1)"
    assert doc["episodes"][0]["outcome"] in ("success", "time_limit")
    assert "drawer_open_m" in doc["episodes"][0]["final"], "each episode keeps the task's final metrics"
    travel = doc["episodes"][0]["arm_travel_rad"]  # which arm the policy worked with
    assert set(travel) == {"right", "left"} and min(travel.values()) >= 0.0 and max(travel.values()) > 0.0
    printed = capsys.readouterr()
    assert "95% CI" in printed.out
    assert "eval drawer: episode 1/1 (seed 2) " in printed.err, "a line per episode where no progress bar shows"


def test_training_layouts_and_other_tasks_are_refused(trained_tiny, tmp_path, capsys):
    out, _ = trained_tiny
    assert _exit(["--policy", str(out), "--task", "drawer", "--seed", "1", "--episodes", "3"]) == 2
    assert "were in the training dataset" in capsys.readouterr().err
    assert _exit(["--policy", str(out), "--task", "salt"]) == 2
    assert "trained on 'drawer'" in capsys.readouterr().err
    assert _exit(["--policy", str(tmp_path), "--task", "drawer"]) == 2
    assert "no LeRobot checkpoint" in capsys.readouterr().err


def test_training_seeds_cover_a_dataset_extended_by_resume(tmp_path):
    """A dataset generated for 20 episodes, then resumed to 100: every seed it laid out is a training seed
    (its config once recorded only the first run's 20, and an evaluation then reused seeds 20–69)."""
    root = tmp_path / "dataset"
    (root / "okami").mkdir(parents=True)
    (root / "okami" / "config.json").write_text(
        json.dumps({"data_settings": {"seed": 0, "task": "drawer"}, "settings": {"episodes": 20}})
    )
    (root / "okami" / "summary.json").write_text(
        json.dumps({"seeds_kept": [s for s in range(100) if s != 93], "seeds_failed": [{"seed": 93}]})
    )
    ckpt = tmp_path / "ckpt"
    ckpt.mkdir()
    (ckpt / "train_config.json").write_text(json.dumps({"dataset": {"root": str(root)}}))
    assert evaluate.training_seeds(ckpt) == (list(range(100)), "drawer")
