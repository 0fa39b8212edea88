"""``okami-train``: a preset over lerobot-train (found through LeRobot's plugin discovery), its loss log,
checkpoints and resume, and its refusals."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from policies import train


def test_lerobot_discovers_the_plugin_in_a_fresh_process():
    code = (
        "from lerobot.utils.import_utils import register_third_party_plugins as r; r(); "
        "from lerobot.configs import PreTrainedConfig as C; print('act_dinov2' in C.get_known_choices())"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert res.stdout.strip().splitlines()[-1] == "True", res.stderr[-2000:]


def test_a_run_trains_through_lerobot_train_and_logs_its_loss(trained_tiny):
    out, log = trained_tiny
    assert "RANDOMLY INITIALISED" in log.split("lerobot_train")[0], "said in the CLI's first lines"
    ckpt = out / "checkpoints" / "last" / "pretrained_model"
    cfg = json.loads((ckpt / "config.json").read_text())
    assert cfg["type"] == "act_dinov2" and cfg["backbone_init"].startswith("random"), "and in the checkpoint"
    rows = (out / "loss.csv").read_text().splitlines()
    assert rows[0] == "step,loss" and [int(r.split(",")[0]) for r in rows[1:]] == [5, 10, 15, 20]
    assert (out / "loss.png").stat().st_size > 0
    tc = json.loads((ckpt / "train_config.json").read_text())
    assert tc["steps"] == 20
    frames = Path(tc["dataset"]["root"])
    assert frames.name == "frames_56px" and frames.parent.name == "okami", "trained on the re-encoded copy"
    assert json.loads((frames / "okami" / "frames.json").read_text())["image_size"] == 56


def test_resume_continues_from_the_last_checkpoint(trained_tiny, tmp_path):
    import shutil

    out = tmp_path / "run"
    shutil.copytree(trained_tiny[0], out, symlinks=True)  # checkpoints/last is a symlink
    assert train.main(["--dataset", "unused", "--out", str(out), "--resume", "--steps", "30", "--log-freq", "5"]) == 0
    steps = [int(r.split(",")[0]) for r in (out / "loss.csv").read_text().splitlines()[1:]]
    assert steps == [5, 10, 15, 20, 25, 30]
    assert (
        json.loads((out / "checkpoints" / "last" / "training_state" / "training_step.json").read_text())["step"] == 30
    )


def _exit(argv: list[str]) -> int:
    try:
        return train.main(argv)
    except SystemExit as e:
        return int(e.code or 0)


def test_refusals(generated_drawer, tmp_path, capsys):
    ds = str(generated_drawer[0])
    assert _exit(["--dataset", ds, "--out", str(tmp_path / "a"), "--backbone-weights", str(tmp_path / "no.pth")]) == 2
    assert "--backbone-weights" in capsys.readouterr().err
    assert _exit(["--dataset", str(tmp_path), "--out", str(tmp_path / "b")]) == 2
    assert "not a LeRobot dataset" in capsys.readouterr().err
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "x").write_text("x")
    assert _exit(["--dataset", ds, "--out", str(tmp_path / "c")]) == 2
    assert "--resume" in capsys.readouterr().err
    assert _exit(["--dataset", ds, "--out", str(tmp_path / "d"), "--resume"]) == 2


@pytest.mark.parametrize("config", sorted(train.PRESETS))
def test_presets_name_real_config_fields(config):
    from policies.act_dinov2 import ACTDinov2Config

    fields = {k.removeprefix("policy.") for k in train.PRESETS[config] if k.startswith("policy.")}
    assert fields <= set(ACTDinov2Config.__dataclass_fields__)
    assert ACTDinov2Config(**{k: train.PRESETS[config][f"policy.{k}"] for k in fields}).backbone in ("vits14", "tiny")


def test_the_loss_log_is_on_disk_row_by_row_and_a_resume_keeps_the_rows_before_it(tmp_path):
    log = train.LossLog(tmp_path, resume=False)
    log.add(5, 0.5)
    log.add(10, 0.4)
    # before close(): a run killed at its wall-time budget keeps what it logged
    assert (tmp_path / "loss.csv").read_text().splitlines() == ["step,loss", "5,0.5", "10,0.4"]
    assert log.close() == tmp_path / "loss.csv" and (tmp_path / "loss.png").stat().st_size > 0
    assert train.LossLog(tmp_path, resume=True).close() is None, "a resume that logs nothing leaves the log"
    assert (tmp_path / "loss.csv").read_text().splitlines() == ["step,loss", "5,0.5", "10,0.4"]
    again = train.LossLog(tmp_path, resume=True)  # resumed from a checkpoint at step 5: step 10 trains again
    again.add(10, 0.3)
    again.add(15, 0.2)
    assert (tmp_path / "loss.csv").read_text().splitlines() == ["step,loss", "5,0.5", "10,0.3", "15,0.2"]
    again.close()
    assert (tmp_path / "loss.csv").read_text().splitlines() == ["step,loss", "5,0.5", "10,0.3", "15,0.2"]
