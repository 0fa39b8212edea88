"""Where okami keeps what it computes once and reuses: ``$OKAMI_CACHE``, or ``~/.cache/okami`` without it
(recorded demos under ``demos/``, simplified display meshes under ``meshes/``)."""

from __future__ import annotations

import os
from pathlib import Path


def cache_root() -> Path:
    """``$OKAMI_CACHE`` or ``~/.cache/okami`` (not created here)."""
    return Path(os.environ.get("OKAMI_CACHE", Path.home() / ".cache" / "okami"))
