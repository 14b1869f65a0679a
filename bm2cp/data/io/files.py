"""Atomic writes, and the one way the package opens a file to read it.

A writer writes to a temporary file in the target folder and renames it, so a crash never leaves a half-written
file under the final name and an existing file is never lost.

Every file the package reads (configs and their ``base:``, dataset YAML / JSON, PCD, PNG / JPEG, key files,
NPZ, safetensors) goes through :func:`open_regular` (or :func:`read_regular` / :func:`check_regular`): it
opens without blocking, refuses anything but a regular file (a FIFO would block the reader forever, a device
such as ``/dev/zero`` never ends, a folder or a socket has no bytes) and a file larger than its kind may be
(:data:`MAX_BYTES`, e.g. a sparse multi-GB "PCD"), before a byte is read. Each refusal, and every OS error of
the open (missing, unreadable, a name too long, a symlink loop), is one error naming the file.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from pathlib import Path
from typing import IO, Callable

from bm2cp.errors import DataFormatError

try:
    import fcntl
except ImportError:  # not POSIX: files open blocking, as there are no FIFOs to block on
    fcntl = None  # type: ignore[assignment]

_MiB = 1 << 20
#: Largest file of each kind that is read, in bytes. Each is far above what a genuine file of the kind holds
#: and bounds the memory a reader may take.
MAX_BYTES: dict[str, int] = {
    "config": _MiB,  # an experiment / model / simulator YAML or a run's config.yaml: a few KB
    "yaml": 64 * _MiB,  # a dataset's frame YAML (OPV2V: tens of KB)
    "json": 512 * _MiB,  # DAIR's data_info.json and per-frame label files
    "pcd": 512 * _MiB,  # one LiDAR sweep: OPV2V / DAIR sweeps are a few MB (at most 2**24 points, pcd.py)
    "image": 128 * _MiB,  # one camera image or depth PNG
    "key": 64 * 1024,  # a fleet key file: a few dozen bytes
    "npz": 1 << 30,  # a predictions file
    "safetensors": 16 << 30,  # model weights / training state
    "log": 1 << 30,  # a run's metrics.jsonl
    "data": 512 * _MiB,  # any other dataset file
}

#: ``error(path, problem)`` builds the exception a caller raises (DataFormatError by default).
ErrorFactory = Callable[[Path, str], Exception]


def _kind_of(mode: int) -> str:
    for test, name in ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return name
    return "not a regular file"


def os_problem(exc: OSError) -> str:
    """A short phrase for an OS error (``file not found``, ``permission denied``, ...), without the path."""
    if isinstance(exc, FileNotFoundError):
        return "file not found"
    if isinstance(exc, IsADirectoryError):
        return "is a folder, expected a file"
    if exc.errno == errno.ELOOP:
        return "a loop of symbolic links"
    if exc.errno == errno.ENAMETOOLONG:
        return "file name too long"
    return (exc.strerror or str(exc) or type(exc).__name__).lower()


def open_regular(path: str | Path, kind: str, *, max_bytes: int | None = None,
                 error: ErrorFactory = DataFormatError) -> IO[bytes]:
    """``path`` opened for binary reading, once it is known to be a regular file of at most ``max_bytes``
    (default :data:`MAX_BYTES` of ``kind``); otherwise ``error(path, problem)`` is raised."""
    path = Path(path)
    limit = MAX_BYTES[kind] if max_bytes is None else max_bytes
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)  # non-blocking: opening a FIFO returns at once instead of waiting for a writer
    except ValueError:  # a NUL byte in the name
        raise error(path, "cannot open: the file name holds a NUL byte") from None
    except OSError as exc:
        try:
            mode = os.stat(path).st_mode  # a socket cannot be opened at all (ENXIO): say what it is
        except (OSError, ValueError):
            mode = None
        if mode is not None and not stat.S_ISREG(mode):
            raise error(path, f"is {_kind_of(mode)}, expected a regular {kind} file") from None
        raise error(path, f"cannot open: {os_problem(exc)}") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise error(path, f"is {_kind_of(info.st_mode)}, expected a regular {kind} file")
        if info.st_size > limit:
            raise error(path, f"{info.st_size} bytes, more than the {limit} a {kind} file may hold")
        if fcntl is not None and hasattr(os, "O_NONBLOCK"):
            fcntl.fcntl(fd, fcntl.F_SETFL, fcntl.fcntl(fd, fcntl.F_GETFL) & ~os.O_NONBLOCK)
        return os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise


def read_regular(path: str | Path, kind: str, *, max_bytes: int | None = None,
                 error: ErrorFactory = DataFormatError) -> bytes:
    """The bytes of regular file ``path`` (:func:`open_regular`); a file that grows past the limit while it is
    read is refused too."""
    path = Path(path)
    limit = MAX_BYTES[kind] if max_bytes is None else max_bytes
    with open_regular(path, kind, max_bytes=limit, error=error) as fh:
        try:
            data = fh.read(limit + 1)
        except OSError as exc:
            raise error(path, f"cannot read: {os_problem(exc)}") from None
    if len(data) > limit:
        raise error(path, f"more than the {limit} bytes a {kind} file may hold")
    return data


def present(path: str | Path) -> bool:
    """Whether anything at all is at ``path``: a file, but also a folder, a FIFO, a dangling link or a link loop.

    Readers test an optional file with this, not with ``is_file()``: what stands where a file should be is then
    read and refused by :func:`open_regular` (one error naming it) instead of being taken for an absent file."""
    return os.path.lexists(path)


def check_regular(path: str | Path, kind: str, *, max_bytes: int | None = None,
                  error: ErrorFactory = DataFormatError) -> None:
    """Refuse ``path`` as :func:`open_regular` would, for readers that open the file by name themselves
    (safetensors)."""
    open_regular(path, kind, max_bytes=max_bytes, error=error).close()


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and an atomic rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        if isinstance(exc, OSError):
            raise named_os_error(exc, path) from None
        raise


def named_os_error(exc: OSError, path: str | Path) -> OSError:
    """``exc`` naming ``path`` when it names no file (a write's ENOSPC / EFBIG names none): the CLI prints it
    as one line ``FILE: problem`` (the subclass, e.g. PermissionError, is kept)."""
    if exc.filename is not None or exc.errno is None:
        return exc
    return OSError(exc.errno, exc.strerror or str(exc), str(path))



def read_bytes(path: Path, kind: str = "data") -> bytes:
    """The bytes of dataset file ``path`` (:func:`read_regular`), or a DataFormatError naming it."""
    return read_regular(path, kind)

