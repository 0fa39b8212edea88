"""Shared fixtures: envs are expensive to build (1–4 s, an EGL context each), so build few and reuse."""

from __future__ import annotations

import os

os.environ.setdefault("MUJOCO_GL", "egl")

import pytest  # noqa: E402

import okami_envs  # noqa: E402


def _env(task: str, obs_type: str):
    env = okami_envs.make_env(task, obs_type=obs_type, render_mode="rgb_array")
    yield env
    env.close()


@pytest.fixture(scope="session")
def salt_env():
    """State observations (no rendering per step): for physics and task tests."""
    yield from _env("salt", "state")


@pytest.fixture(scope="session")
def drawer_env():
    yield from _env("drawer", "state")


@pytest.fixture(scope="session")
def laptop_env():
    yield from _env("laptop", "state")


@pytest.fixture(scope="session")
def toy_env():
    yield from _env("toy", "state")


@pytest.fixture(scope="session")
def snacks_env():
    yield from _env("snacks", "state")


@pytest.fixture(scope="session")
def bagging_env():
    yield from _env("bagging", "state")


@pytest.fixture(scope="session")
def salt_rgbd():
    """RGB-D + segmentation observations at the default 224×224: for camera tests."""
    yield from _env("salt", "rgbd")


@pytest.fixture(scope="session")
def drawer_rgbd():
    yield from _env("drawer", "rgbd")


@pytest.fixture(scope="session")
def laptop_rgbd():
    yield from _env("laptop", "rgbd")


@pytest.fixture(scope="session")
def toy_rgbd():
    yield from _env("toy", "rgbd")


@pytest.fixture(scope="session")
def snacks_rgbd():
    yield from _env("snacks", "rgbd")


@pytest.fixture(scope="session")
def bagging_rgbd():
    yield from _env("bagging", "rgbd")


@pytest.fixture(scope="session")
def envs(salt_env, drawer_env, laptop_env, toy_env, snacks_env, bagging_env):
    return {
        "salt": salt_env,
        "drawer": drawer_env,
        "laptop": laptop_env,
        "toy": toy_env,
        "snacks": snacks_env,
        "bagging": bagging_env,
    }


@pytest.fixture(scope="session")
def rgbd_envs(salt_rgbd, drawer_rgbd, laptop_rgbd, toy_rgbd, snacks_rgbd, bagging_rgbd):
    return {
        "salt": salt_rgbd,
        "drawer": drawer_rgbd,
        "laptop": laptop_rgbd,
        "toy": toy_rgbd,
        "snacks": snacks_rgbd,
        "bagging": bagging_rgbd,
    }


@pytest.fixture(scope="session")
def performed():
    """``performed(task, preset, seed, distractors=0) -> Recording``: a synthetic demonstration (scene,
    script, demo, ground truth), performed once per session and argument set; the scene's renderer is
    closed, its model and final state kept."""
    from okami_envs.human.record import perform

    done: dict[tuple, object] = {}

    def get(task: str, preset: int, seed: int, distractors: int = 0):
        key = (task, preset, seed, distractors)
        if key not in done:
            rec = perform(task, preset, seed, show_progress=False, distractors=distractors)
            rec.scene.close()
            done[key] = rec
        return done[key]

    return get


@pytest.fixture(scope="session")
def record_demo(tmp_path_factory, performed):
    """``record_demo(task, preset, seed, distractors=0, noise=0.0, mask_noise=0.0) -> Path``: a synthetic demo
    file, written once per session and argument set from :func:`performed` (each demonstration is performed
    once)."""
    from okami_envs.human.record import save

    root = tmp_path_factory.mktemp("demos")
    done: dict[tuple, object] = {}

    def get(task: str, preset: int, seed: int, distractors: int = 0, noise: float = 0.0, mask_noise: float = 0.0):
        key = (task, preset, seed, distractors, noise, mask_noise)
        if key not in done:
            path = root / f"{task}_d{preset}_s{seed}_x{distractors}_n{noise:g}m{mask_noise:g}.hdf5"
            done[key] = save(performed(task, preset, seed, distractors), path, noise=noise, mask_noise=mask_noise)[0]
        return done[key]

    return get


@pytest.fixture(scope="session")
def drawer_plan_dir(tmp_path_factory, record_demo):
    """A plan directory (okami-plan's layout) of the drawer demo of demonstrator 1, seed 0."""
    from okami_expert.plan import save_plan
    from okami_expert.planner import Planner

    return save_plan(Planner().plan_file(record_demo("drawer", 1, 0)), tmp_path_factory.mktemp("plans") / "drawer")


GENERATED_SEEDS = (0, 1)


@pytest.fixture(scope="session")
def generated_drawer(tmp_path_factory, drawer_plan_dir):
    """An okami-generate run (drawer, seeds 0–1, every episode kept, one worker, LeRobot + HDF5) and its
    summary: the reference the other datagen tests compare with."""
    from datagen import GenerateConfig, generate
    from okami_expert.plan import load_plan

    out = tmp_path_factory.mktemp("generated") / "drawer"
    cfg = GenerateConfig(
        task="drawer",
        out=out,
        episodes=len(GENERATED_SEEDS),
        seed=GENERATED_SEEDS[0],
        workers=1,
        formats=("lerobot", "hdf5"),
        keep="all",
    )
    summary = generate(cfg, plan=load_plan(drawer_plan_dir), show_progress=False)
    return out, summary


TINY_POLICY = {
    "backbone": "tiny",
    "image_size": 56,
    "chunk_size": 8,
    "dim_model": 32,
    "dim_feedforward": 64,
    "n_heads": 2,
    "n_encoder_layers": 1,
    "n_vae_encoder_layers": 1,
    "latent_dim": 4,
}
"""A policy small enough that a test trains it in seconds on 2 cores."""


@pytest.fixture(scope="session")
def trained_tiny(tmp_path_factory, generated_drawer):
    """An okami-train run (tiny preset, shrunk further, 20 steps) on the generated drawer dataset."""
    import subprocess
    import sys

    out = tmp_path_factory.mktemp("runs") / "tiny"
    extra = [f"--policy.{k}={v}" for k, v in TINY_POLICY.items()]
    cmd = [sys.executable, "-m", "policies.train", "--dataset", str(generated_drawer[0]), "--config", "tiny"]
    cmd += ["--steps", "20", "--device", "cpu", "--out", str(out), "--log-freq", "5", "--save-freq", "10"]
    cmd += ["--num-workers", "0", "--", *extra]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stdout[-3000:]
    return out, res.stdout


@pytest.fixture(scope="session")
def plans(record_demo):
    """``plans(task) -> Plan``: the plan of the task's demo by demonstrator 1, seed 0, made once."""
    from okami_expert.planner import Planner

    done: dict[str, object] = {}

    def get(task: str):
        if task not in done:
            done[task] = Planner().plan_file(record_demo(task, 1, 0))
        return done[task]

    return get


@pytest.fixture(scope="session")
def cluttered_envs():
    """Salt and drawer envs with 4 distractors (every second one coloured like a task object)."""
    made = {t: okami_envs.make_env(t, obs_type="state", distractors=4) for t in ("salt", "drawer")}
    yield made
    for env in made.values():
        env.close()


@pytest.fixture(scope="session")
def load_benchmark():
    """``load_benchmark(name)``: the module of ``benchmarks/<name>.py``, loaded once from its file
    (``benchmarks/`` is a folder of scripts, not a package)."""
    import importlib.util
    from pathlib import Path

    folder = Path(__file__).resolve().parent.parent / "benchmarks"
    loaded: dict[str, object] = {}

    def load(name: str):
        if name not in loaded:
            spec = importlib.util.spec_from_file_location(f"{name}_bench", folder / f"{name}.py")
            assert spec is not None and spec.loader is not None
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
            loaded[name] = mod
        return loaded[name]

    return load
