"""The worker pools (local processes and Ray actors) with jobs that succeed, raise, die and fail to start."""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path
from typing import Any

import pytest

from datagen.workers import WorkerInitError, run_local, run_ray


def make_job(arg: dict[str, Any]):
    """A stand-in for the episode runner: answers a row per seed; dies or raises on the seeds named."""
    marks = Path(arg["dir"])

    def job(seed: int) -> dict[str, Any]:
        if seed in arg.get("die_always", ()):
            os._exit(3)
        if seed in arg.get("die_once", ()) and not (marks / f"died_{seed}").exists():
            (marks / f"died_{seed}").touch()
            os._exit(3)
        if seed in arg.get("raise", ()):
            raise ValueError(f"bad seed {seed}")
        return {"seed": seed, "success": True, "kept": True, "outcome": "success", "reason": "", "steps": 1}

    return job


def make_broken_job(arg: Any):
    raise RuntimeError("no EGL display")


def _run(backend, tmp_path: Path, seeds, **arg) -> tuple[dict[int, dict[str, Any]], list[str]]:
    rows: dict[int, dict[str, Any]] = {}
    events: list[str] = []

    def on_result(r: dict[str, Any]) -> None:
        assert r["seed"] not in rows, f"seed {r['seed']} answered twice"
        rows[r["seed"]] = r

    backend(seeds, 2, make_job, {"dir": str(tmp_path), **arg}, on_result, events.append)
    return rows, events


def test_every_seed_is_answered_once(tmp_path):
    rows, events = _run(run_local, tmp_path, range(7))
    assert sorted(rows) == list(range(7)) and all(r["outcome"] == "success" for r in rows.values())
    assert events == []


def test_a_dead_worker_is_restarted_and_its_seed_retried_once(tmp_path):
    rows, events = _run(run_local, tmp_path, range(5), die_once=[2], die_always=[4])
    assert sorted(rows) == list(range(5))
    assert rows[2]["outcome"] == "success"  # died once, retried on a fresh worker
    assert rows[4]["outcome"] == "error" and "worker died twice" in rows[4]["reason"]
    assert any("seed 2" in e and "retrying" in e for e in events)
    assert any("seed 4" in e and "again" in e for e in events)


def test_an_exception_is_an_error_row_not_a_retry(tmp_path):
    rows, events = _run(run_local, tmp_path, range(3), **{"raise": [1]})
    assert rows[1]["outcome"] == "error" and "ValueError: bad seed 1" in rows[1]["reason"]
    assert rows[0]["outcome"] == rows[2]["outcome"] == "success"


def test_a_worker_that_cannot_start_stops_the_run(tmp_path):
    with pytest.raises(WorkerInitError, match="no EGL display"):
        run_local(range(3), 2, make_broken_job, None, lambda r: None, lambda m: None)


ray_missing = importlib.util.find_spec("ray") is None


@pytest.fixture(scope="module")
def local_ray():
    if ray_missing:
        pytest.skip("Ray is not installed (pip install 'okami[ray]'); the Ray backend is untested here")
    import ray
    import ray.cloudpickle

    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])  # ship this module's jobs to the actors
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield ray
    ray.shutdown()


def test_ray_backend_answers_every_seed_and_retries_a_dead_actor(local_ray, tmp_path):
    rows, events = _run(run_ray, tmp_path, range(6), die_once=[1], die_always=[3], **{"raise": [5]})
    assert sorted(rows) == list(range(6))
    assert rows[1]["outcome"] == "success", (rows, events)
    assert rows[3]["outcome"] == "error" and "died twice" in rows[3]["reason"]
    assert rows[5]["outcome"] == "error" and "bad seed 5" in rows[5]["reason"]


def test_ray_worker_that_cannot_start_stops_the_run(local_ray):
    with pytest.raises(WorkerInitError, match="no EGL display"):
        run_ray(range(2), 2, make_broken_job, None, lambda r: None, lambda m: None)
