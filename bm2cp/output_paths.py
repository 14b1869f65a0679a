"""Checks of output paths (``--out``, ``--save-predictions``, run folders) made before any work starts, so that
a job never fails on ``FileExistsError`` / ``IsADirectoryError`` after its inference or training is done."""

from __future__ import annotations

import os
from pathlib import Path

from bm2cp.errors import ConfigError


def _check_parents(path: Path, what: str) -> None:
    """The nearest existing parent of ``path`` must be a writable folder (no file where a folder is needed)."""
    for parent in path.parents:
        if parent.exists():
            if not parent.is_dir():
                raise ConfigError(f"{what} {path}: {parent} is a file, not a folder")
            if not os.access(parent, os.W_OK | os.X_OK):
                raise ConfigError(f"{what} {path}: cannot write in {parent} (permission denied)")
            return


def check_output_folder(path: str | Path, what: str) -> None:
    """ConfigError naming ``what`` (a flag or key) unless ``path`` is a writable folder or can be created."""
    p = Path(path)
    if p.exists() or p.is_symlink():
        if not p.is_dir():
            raise ConfigError(f"{what} {p}: exists and is not a folder")
        if not os.access(p, os.W_OK | os.X_OK):
            raise ConfigError(f"{what} {p}: cannot write in it (permission denied)")
        return
    _check_parents(p, what)


def check_output_file(path: str | Path, what: str) -> None:
    """ConfigError naming ``what`` unless ``path`` can be written as a file (it is not a folder, and nothing
    but folders lies above it)."""
    p = Path(path)
    if p.is_dir():
        raise ConfigError(f"{what} {p}: is a folder; give a file name")
    _check_parents(p, what)
