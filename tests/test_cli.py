"""Shared command-line helpers: argument types, output checks before work, atomic JSON."""

from __future__ import annotations

import argparse
import json

import pytest

from okami_envs.cli import OutputError, check_writable, hull_vertices, non_negative_int, positive_int, write_json


def test_argument_types():
    assert positive_int("3") == 3 and non_negative_int("0") == 0
    for bad, f in (("0", positive_int), ("-1", positive_int), ("-5", non_negative_int)):
        with pytest.raises(argparse.ArgumentTypeError):
            f(bad)


def test_hull_vertices_reads_an_int_of_four_or_more_or_none():
    from okami_envs.collision_hulls import MIN_HULL_VERTICES

    assert hull_vertices("64") == 64 and hull_vertices(str(MIN_HULL_VERTICES)) == MIN_HULL_VERTICES
    assert hull_vertices("None") is None
    for bad in ("3", "0", "-4", "many", "6.5"):
        with pytest.raises(argparse.ArgumentTypeError, match=">= 4 or none"):
            hull_vertices(bad)


def test_check_writable(tmp_path):
    check_writable(tmp_path / "new" / "deeper" / "r.json", "--json")  # creatable: nothing is created
    assert not (tmp_path / "new").exists()
    blocker = tmp_path / "file.txt"
    blocker.write_text("x")
    with pytest.raises(OutputError, match=r"--json .*file.txt is a file, not a directory"):
        check_writable(blocker / "r.json", "--json")
    with pytest.raises(OutputError, match=r"--out .*exists and is a file"):
        check_writable(blocker, "--out", is_dir=True)
    with pytest.raises(OutputError, match=r"--json .*exists and is a directory"):
        check_writable(tmp_path, "--json")


def test_write_json_is_atomic(tmp_path):
    path = write_json(tmp_path / "r.json", {"a": 1})
    assert json.loads(path.read_text()) == {"a": 1}
    with pytest.raises(TypeError):
        write_json(path, {"a": object()})  # not serialisable: fails half-way through
    assert json.loads(path.read_text()) == {"a": 1}, "the previous file survives a failed write"
    assert [p.name for p in tmp_path.iterdir()] == ["r.json"], "no temporary file left behind"
