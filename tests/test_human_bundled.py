"""The bundled default demos: cached by task, format and scene revision; an interrupted recording leaves nothing."""

from __future__ import annotations

import pytest

from okami_envs.human import bundled


def test_cache_location_and_name(tmp_path, monkeypatch):
    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path / "cache"))
    path = bundled.default_demo_path("drawer", 2, 5)
    assert (
        path.parent == tmp_path / "cache" / "demos"
        and path.name.startswith("drawer_d2_s5_v")
        and path.suffix == ".hdf5"
    )


def test_a_task_s_demo_revision_renames_only_its_own_demos(tmp_path, monkeypatch):
    from okami_envs.tasks import TASKS

    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path))
    salt, drawer = bundled.default_demo_path("salt"), bundled.default_demo_path("drawer")
    monkeypatch.setattr(TASKS["salt"], "demo_revision", TASKS["salt"].demo_revision + 1)
    assert bundled.default_demo_path("salt") != salt and bundled.default_demo_path("drawer") == drawer
    with pytest.raises(ValueError, match="unknown task 'sushi'"):
        bundled.default_demo_path("sushi")


def test_an_interrupted_recording_leaves_no_half_written_demo(tmp_path, monkeypatch):
    from okami_envs.human import record

    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path))

    def interrupted(task, demonstrator, seed, out, **kwargs):
        out.write_bytes(b"half an hdf5 file")
        raise KeyboardInterrupt

    monkeypatch.setattr(record, "record", interrupted)
    with pytest.raises(KeyboardInterrupt):
        bundled.default_demo("drawer")
    assert list((tmp_path / "demos").iterdir()) == []


def test_a_finished_recording_lands_under_its_name(tmp_path, monkeypatch):
    from okami_envs.human import record

    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path))
    calls = []

    def fake(task, demonstrator, seed, out, **kwargs):
        calls.append(out)
        for p in (out, out.with_suffix(".mp4"), out.with_name(out.stem + "_sheet.png")):
            p.write_bytes(b"x")

    monkeypatch.setattr(record, "record", fake)
    path = bundled.default_demo("salt")
    n = bundled.BUNDLED_DEMO_NOISE
    assert path == bundled.default_demo_path("salt", noise=n, mask_noise=n) and path.read_bytes() == b"x"
    assert sorted(p.name for p in path.parent.iterdir()) == sorted(
        [path.name, path.stem + ".mp4", path.stem + "_sheet.png"]
    )
    assert bundled.default_demo("salt") == path and len(calls) == 1, "cached: recorded once"


def test_the_bundled_demo_is_noisy_and_a_clean_one_has_its_own_name(tmp_path, monkeypatch):
    """The default is recorded at noise 1 (track and masks); a noisy demo never lands under (or is served
    from) the clean demo's name."""
    from okami_envs.human import record

    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path))
    calls = []

    def fake(task, demonstrator, seed, out, **kwargs):
        calls.append(kwargs)
        for p in (out, out.with_suffix(".mp4"), out.with_name(out.stem + "_sheet.png")):
            p.write_bytes(repr(kwargs).encode())

    monkeypatch.setattr(record, "record", fake)
    clean, noisy = bundled.default_demo("drawer", noise=0.0), bundled.default_demo("drawer")
    assert clean != noisy and noisy == bundled.default_demo_path("drawer", noise=1.0, mask_noise=1.0)
    assert clean == bundled.default_demo_path("drawer") and "_n" not in clean.name
    assert calls[0]["noise"] == 0.0 and calls[1] == {"show_progress": True, "noise": 1.0, "mask_noise": 1.0}
    assert bundled.default_demo("drawer", noise=1.0, mask_noise=0.5) not in (clean, noisy)
