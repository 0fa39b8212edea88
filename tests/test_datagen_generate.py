"""A whole run: the same data for any worker count, nothing lost to SIGKILL, ``--resume`` with no duplicate
and no missing seed, a non-empty ``--out`` refused, the summary's counts."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import GENERATED_SEEDS

from datagen import GenerateConfig, generate, store
from datagen.generate import OutputNotEmpty, ResumeMismatch, check_out


def _cfg(out: Path, **kw) -> GenerateConfig:
    base = dict(task="drawer", out=out, episodes=len(GENERATED_SEEDS), seed=GENERATED_SEEDS[0], keep="all")
    base.update(kw)
    return GenerateConfig(formats=("lerobot", "hdf5"), **base)  # type: ignore[arg-type]


def test_the_summary_counts_every_attempt(generated_drawer):
    out, s = generated_drawer
    assert s["attempts"] == len(GENERATED_SEEDS) and s["seeds_missing"] == []
    assert s["successes"] + len(s["seeds_failed"]) == s["attempts"]
    assert s["kept"] == len(s["seeds_kept"]) == s["attempts"]  # keep="all"
    assert s["frames_kept"] == sum(len(store.read_data(store.data_path(out, k))) for k in s["seeds_kept"])
    assert s["plan_hash"] and s["versions"]["mujoco"].startswith("3.3")
    assert s["localisation"] == "vision" and "RGB-D" in s["localisation_reads"]
    assert json.loads((out / "okami" / "summary.json").read_text())["attempts"] == s["attempts"]
    assert (out / "okami" / "preview.mp4").stat().st_size > 0


def test_sigkill_then_resume_gives_the_data_of_an_uninterrupted_run_with_two_workers(
    generated_drawer, drawer_plan_dir, tmp_path
):
    ref, _ = generated_drawer
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "datagen.cli", "--task", "drawer", "--plan", str(drawer_plan_dir), "--out", str(out)]
    cmd += ["--episodes", str(len(GENERATED_SEEDS)), "--workers", "2", "--keep", "all", "--format", "lerobot,hdf5"]
    proc = subprocess.Popen(
        cmd + ["--quiet"], start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
    )
    deadline = time.monotonic() + 600
    while not store.read_results(out) and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    finished = store.read_results(out)
    assert finished, "no episode finished before the kill"
    for seed in finished:  # every finished episode is readable after SIGKILL
        assert len(store.read_data(store.data_path(out, seed))) == finished[seed]["steps"]
    with pytest.raises(OutputNotEmpty, match="--resume"):
        check_out(_cfg(out, workers=2), resume=False)
    with pytest.raises(ResumeMismatch, match="--image-size 224, not 96"):
        check_out(_cfg(out, image_size=96), resume=True)

    s = generate(_cfg(out, workers=2), resume=True, show_progress=False)
    assert s["seeds_missing"] == [] and s["attempts"] == len(GENERATED_SEEDS)
    assert s["resumed_from"] == len(finished) and s["episodes_this_run"] == len(GENERATED_SEEDS) - len(finished)
    rows = [json.loads(line) for line in (out / "okami" / "dataset_episodes.jsonl").read_text().splitlines()]
    assert [r["seed"] for r in rows] == list(GENERATED_SEEDS)  # no duplicate, none missing, in seed order
    for seed in GENERATED_SEEDS:  # 1 worker and 2 workers (and a kill in between): the same data
        a = store.read_data(store.data_path(ref, seed))
        b = store.read_data(store.data_path(out, seed))
        assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.action, b.action)
        assert np.array_equal(a.state, b.state) and np.array_equal(a.sim_state, b.sim_state)


def test_a_new_run_refuses_a_non_empty_out(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    with pytest.raises(OutputNotEmpty, match="other files"):
        check_out(_cfg(tmp_path), resume=False)
    with pytest.raises(OutputNotEmpty, match="nothing to resume"):
        check_out(_cfg(tmp_path), resume=True)
    assert check_out(_cfg(tmp_path / "new"), resume=False) is False


def test_a_resume_with_more_episodes_records_them_in_the_config(drawer_plan_dir, tmp_path):
    """The run's config says what the run now covers (evaluation reads its seeds from there)."""
    from datagen.generate import _prepare_out
    from okami_expert.plan import load_plan

    plan = load_plan(drawer_plan_dir)
    _prepare_out(_cfg(tmp_path, episodes=2), plan, resume=False)
    _prepare_out(_cfg(tmp_path, episodes=5), None, resume=True)
    doc = json.loads((store.okami_dir(tmp_path) / "config.json").read_text())
    assert doc["settings"]["episodes"] == 5 and doc["data_settings"]["seed"] == GENERATED_SEEDS[0]


@pytest.mark.slow
def test_the_ray_backend_gives_the_data_of_the_local_one(generated_drawer, tmp_path):
    pytest.importorskip("ray", reason="Ray is not installed (pip install 'okami[ray]')")
    ref, _ = generated_drawer
    out = tmp_path / "ray"
    import shutil

    from okami_expert.plan import load_plan

    s = generate(_cfg(out, workers=2, backend="ray"), plan=load_plan(ref / "okami" / "plan"), show_progress=False)
    assert s["seeds_missing"] == [] and s["attempts"] == len(GENERATED_SEEDS)
    for seed in GENERATED_SEEDS:
        a = store.read_data(store.data_path(ref, seed))
        b = store.read_data(store.data_path(out, seed))
        assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.action, b.action)
        assert np.array_equal(a.sim_state, b.sim_state)
    shutil.rmtree(out)
