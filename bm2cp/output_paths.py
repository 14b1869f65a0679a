"""Checks of output paths (``--out``, ``--save-predictions``, run folders) made before any work starts, so that
a job never fails on ``FileExistsError`` / ``IsADirectoryError`` after its inference or training is done, and
never writes over one of its own inputs or outputs (:func:`check_no_clash`, used by ``train``, ``eval`` and
``replay``)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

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


@dataclass(frozen=True)
class PathRole:
    """One path a command reads (an input) or writes (an output), for :func:`check_no_clash`.

    Attributes:
        what: how the messages name it (a flag, a config key or a description, e.g. ``--key-file``).
        path: the path (None: not given, skipped).
        folder: the path stands for everything under it (a dataset root, a ``--viz`` folder, ``checkpoints/``).
    """

    what: str
    path: str | Path | None
    folder: bool = False


def _resolved(path: Path) -> Path:
    """``path`` absolute with every symbolic link followed (a dangling last link too), as far as it exists."""
    try:
        return Path(os.path.realpath(path))
    except (OSError, ValueError):
        return Path(os.path.abspath(path))


def _same(a: Path, b: Path, ra: Path, rb: Path) -> bool:
    if ra == rb:
        return True
    try:  # hard links and bind mounts: the same file under two resolved names
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        return False


def _relation(a: PathRole, b: PathRole, ra: Path, rb: Path) -> str | None:
    """How output ``a`` clashes with ``b`` (an input or another output), or None."""
    if _same(Path(a.path), Path(b.path), ra, rb):  # type: ignore[arg-type]
        return "is the same path as"
    if b.folder and rb in ra.parents:
        return "lies inside"
    if a.folder and ra in rb.parents:
        return "holds"
    return None


def check_no_clash(*, inputs: Iterable[PathRole], outputs: Iterable[PathRole]) -> None:
    """ConfigError, one line naming both paths, when an output is the same path as an input or as another
    output, lies inside a folder input or output, or is a folder that holds one of them.

    Paths are compared resolved (symbolic links followed, also those in parent folders) and, where both
    exist, as files (device and inode: hard links, bind mounts). Call it before any work starts: it reads
    nothing but the file system's metadata and writes nothing, so a clash leaves every file as it was.
    """
    ins = [(r, _resolved(Path(r.path))) for r in inputs if r.path is not None]
    outs = [(r, _resolved(Path(r.path))) for r in outputs if r.path is not None]
    for i, (out, ro) in enumerate(outs):
        for other, rb in outs[:i] + ins:
            relation = _relation(out, other, ro, rb)
            if relation is not None:
                raise ConfigError(f"{_shown(out, ro)} {relation} {_shown(other, rb)}: an output may not be, hold "
                                  "or lie inside an input or another output; choose another path")


def _shown(role: PathRole, resolved: Path) -> str:
    given = Path(os.path.abspath(role.path))  # type: ignore[arg-type]
    return f"{role.what} {role.path}" + ("" if resolved == given else f" (-> {resolved})")
