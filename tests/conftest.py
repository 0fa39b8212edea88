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
def salt_rgbd():
    """RGB-D + segmentation observations at the default 224×224: for camera tests."""
    yield from _env("salt", "rgbd")


@pytest.fixture(scope="session")
def drawer_rgbd():
    yield from _env("drawer", "rgbd")


@pytest.fixture(scope="session")
def envs(salt_env, drawer_env):
    return {"salt": salt_env, "drawer": drawer_env}


@pytest.fixture(scope="session")
def rgbd_envs(salt_rgbd, drawer_rgbd):
    return {"salt": salt_rgbd, "drawer": drawer_rgbd}


@pytest.fixture(scope="session")
def record_demo(tmp_path_factory):
    """``record_demo(task, preset, seed, distractors=0, noise=0.0) -> Path``: a synthetic demo file,
    recorded once per session and argument set."""
    from okami_envs.human.record import record

    root = tmp_path_factory.mktemp("demos")
    done: dict[tuple, object] = {}

    def get(task: str, preset: int, seed: int, distractors: int = 0, noise: float = 0.0):
        key = (task, preset, seed, distractors, noise)
        if key not in done:
            path = root / f"{task}_d{preset}_s{seed}_x{distractors}_n{noise:g}.hdf5"
            done[key] = record(task, preset, seed, path, show_progress=False, noise=noise, distractors=distractors)[0]
        return done[key]

    return get
