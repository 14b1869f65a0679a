"""One process per run folder: an exclusive advisory lock on ``<run>/.bm2cp-run.lock`` while a process owns it.

The lock is ``flock(LOCK_EX | LOCK_NB)`` (POSIX ``fcntl.flock``) on a file inside the folder, held for as
long as the training runs. The operating system releases it when the owner's file descriptor is closed, in
particular when the process dies (``kill -9`` included), so a lock left by a killed process is stale by
construction and the next process simply takes it over; no pid has to be checked for liveness. The file holds
the owner's pid, only to name it in the refusal. The file itself is never deleted: unlinking a locked file
would let a second process lock a new file of the same name while a third still holds the old one.

A forked child (a data-loader worker, a ``fork`` multiprocessing child) inherits the descriptor, and a flock
lives as long as any descriptor of it: a worker that outlives its killed trainer by a moment would keep the run
locked. Every forked child therefore closes its inherited copies first (``os.register_at_fork``); the parent's
lock is untouched, since only the last descriptor's close releases a flock.

Under ``torchrun`` only rank 0 takes the lock (the other ranks of the same run share the folder by design;
when rank 0 refuses and exits, torchrun ends the other ranks).
"""

from __future__ import annotations

import fcntl
import os
import time
from pathlib import Path

from bm2cp.errors import BM2CPError

LOCK_FILE = ".bm2cp-run.lock"

#: Descriptors of the locks this process holds; a forked child closes its copies (module docstring).
_HELD: set[int] = set()


def _close_held_in_child() -> None:
    for fd in list(_HELD):
        try:
            os.close(fd)
        except OSError:
            pass
    _HELD.clear()


os.register_at_fork(after_in_child=_close_held_in_child)


class RunFolderLocked(BM2CPError):
    """Another live process owns the run folder."""


class RunFolderLock:
    """The lock of run folder ``run_dir`` (created when missing); use as a context manager or
    :meth:`acquire` / :meth:`release`."""

    def __init__(self, run_dir: str | Path) -> None:
        self.run_dir = Path(run_dir)
        self.path = self.run_dir / LOCK_FILE
        self._fd: int | None = None

    def acquire(self) -> "RunFolderLock":
        """Take the lock, or raise :class:`RunFolderLocked` naming the folder and the owner's pid."""
        self.run_dir.mkdir(parents=True, exist_ok=True)
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | getattr(os, "O_CLOEXEC", 0), 0o644)
        except OSError as exc:
            raise RunFolderLocked(f"run folder {self.run_dir}: cannot open its lock file {self.path} "
                                  f"({exc.strerror or exc})") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:  # held by a live process
            owner = _owner(fd)
            os.close(fd)
            raise RunFolderLocked(f"run folder {self.run_dir} is in use by process {owner} (lock {self.path}); "
                                  "wait for it to finish or choose another run folder (--out)") from None
        except OSError as exc:  # a file system without locks
            os.close(fd)
            raise RunFolderLocked(f"run folder {self.run_dir}: cannot lock {self.path} ({exc.strerror or exc}); "
                                  "choose a run folder on a local file system (--out)") from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        self._fd = fd
        _HELD.add(fd)
        return self

    def release(self) -> None:
        if self._fd is not None:
            fd, self._fd = self._fd, None
            if fd not in _HELD:  # a forked child's copy, closed at the fork: the lock is the parent's
                return
            _HELD.discard(fd)
            try:
                fcntl.flock(fd, fcntl.LOCK_UN)
            finally:
                os.close(fd)

    @property
    def held(self) -> bool:
        return self._fd is not None

    def __enter__(self) -> "RunFolderLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


def _owner(fd: int) -> str:
    """The pid the owner wrote (it writes right after locking: wait briefly for it), or ``unknown``."""
    for _ in range(20):
        text = os.pread(fd, 32, 0).decode("ascii", errors="replace").strip()
        if text.isdigit():
            return text
        time.sleep(0.01)
    return "unknown"
