"""The cache root: ``$OKAMI_CACHE`` when set, ``~/.cache/okami`` otherwise, shared by demos and meshes."""

from __future__ import annotations

from pathlib import Path

from okami_envs import cache, visual_meshes
from okami_envs.human import bundled


def test_cache_root_follows_okami_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path / "c"))
    assert cache.cache_root() == tmp_path / "c" and not (tmp_path / "c").exists()
    monkeypatch.delenv("OKAMI_CACHE")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert cache.cache_root() == Path(tmp_path / "home" / ".cache" / "okami")


def test_demos_and_meshes_live_under_the_one_root(tmp_path, monkeypatch):
    monkeypatch.setenv("OKAMI_CACHE", str(tmp_path))
    assert bundled.cache_dir() == tmp_path / "demos"
    assert visual_meshes.cache_dir() == tmp_path / "meshes"
