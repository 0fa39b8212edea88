"""What the command-line tools share: argument types, and output files checked before any work starts and
written atomically."""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path
from typing import Any, NoReturn

from okami_envs.collision_hulls import MIN_HULL_VERTICES

EXIT_USAGE: int = 2
"""Exit status on bad input (argparse's own)."""
EXIT_INTERRUPTED: int = 130
"""Exit status after Ctrl-C (128 + SIGINT)."""


class ArgumentParser(argparse.ArgumentParser):
    """argparse's parser, but a usage error is one line (``prog: message (see --help)``) and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{self.prog}: {message} (see --help)\n")


def usage_error(prog: str, message: object) -> int:
    """Print ``prog: message`` to stderr as one line; returns the exit status for bad input (2)."""
    print(f"{prog}: {message}", file=sys.stderr)
    return EXIT_USAGE


def positive_int(text: str) -> int:
    """argparse type: an integer ≥ 1 (episode counts)."""
    v = int(text)
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {v}")
    return v


def hull_vertices(text: str) -> int | None:
    """argparse type: a collision hull's vertex count, an integer ≥ 4, or ``none`` (the hulls as shipped)."""
    if text.strip().lower() == "none":
        return None
    try:
        v = int(text)
    except ValueError:
        v = 0
    if v < MIN_HULL_VERTICES:
        raise argparse.ArgumentTypeError(f"must be an integer >= {MIN_HULL_VERTICES} or none, got {text!r}")
    return v


HULL_VERTICES_HELP = (
    "keep each of the hands' collision hulls to at most this many vertices (>= 4): faster contacts, slightly "
    "thinner fingers (okami_envs.collision_hulls); none, the default: the hulls as shipped, 700-1200 vertices"
)


MULTI_CCD_HELP = (
    "MuJoCo's multi-CCD contacts: several points for each touching pair of convex geoms (on, the default); "
    "--no-multi-ccd: one point a pair, cheaper physics (benchmarks/salt_physics_probe.py)"
)

ENV_OPTION_FLAGS: tuple[str, ...] = ("collision_hull_vertices", "multi_ccd")
"""The env's physics options (keyword arguments of ``okami_envs.env.OkamiEnv``) the tools take as flags."""


def add_env_option_flags(p: argparse.ArgumentParser) -> None:
    """``--collision-hull-vertices`` and ``--multi-ccd / --no-multi-ccd`` on ``p``; each is absent from the
    parsed arguments unless given, so the env's own default applies (:func:`env_option_flags`)."""
    p.add_argument("--collision-hull-vertices", type=hull_vertices, default=argparse.SUPPRESS, help=HULL_VERTICES_HELP)
    p.add_argument("--multi-ccd", action=argparse.BooleanOptionalAction, default=argparse.SUPPRESS, help=MULTI_CCD_HELP)


def env_option_flags(args: argparse.Namespace) -> dict[str, Any]:
    """The env options given among ``args`` (:func:`add_env_option_flags`), by keyword."""
    return {k: getattr(args, k) for k in ENV_OPTION_FLAGS if hasattr(args, k)}


def non_negative_int(text: str) -> int:
    """argparse type: an integer ≥ 0 (layout seeds)."""
    v = int(text)
    if v < 0:
        raise argparse.ArgumentTypeError(f"must be 0 or more, got {v}")
    return v


class OutputError(ValueError):
    """An output path that cannot be written; the message names it and why."""


def check_writable(path: Path, what: str, is_dir: bool = False) -> None:
    """Raise :class:`OutputError` unless ``path`` (a file, or a directory with ``is_dir``) can be created or
    overwritten: its nearest existing ancestor must be a writable directory, and nothing in the way may be
    a file. Nothing is created. ``what`` names the option in the message (e.g. ``"--json"``)."""
    path = Path(path)
    if path.exists():
        if is_dir != path.is_dir():
            raise OutputError(f"{what} {path}: exists and is {'a file' if is_dir else 'a directory'}")
        target = path if is_dir else path.parent
        if not os.access(target, os.W_OK | os.X_OK):
            raise OutputError(f"{what} {path}: {target} is not writable")
        return
    parent = path.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise OutputError(f"{what} {path}: {parent} is a file, not a directory")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(f"{what} {path}: {parent} is not writable")


def write_json(path: Path, doc: Any) -> Path:
    """Write ``doc`` as indented JSON to ``path`` atomically (a temporary file in the same folder, then
    renamed): a reader never sees half a file, and a crash leaves the previous one intact."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".partial", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(doc, f, indent=2)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
