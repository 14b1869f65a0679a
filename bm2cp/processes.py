"""A signal to a ``bm2cp`` command ends every process it started.

The command's processes are its data-loader workers (forked by ``torch.utils.data.DataLoader``) and the agent
processes of ``bm2cp replay --agents-as-processes`` (spawned), with whatever they start in turn.
:func:`ending_children_on_signals` (the CLI entry wraps every command in it) handles SIGTERM, SIGINT and SIGHUP
in the command's own process: it stops every descendant (SIGTERM, then SIGKILL for those still alive after a
grace period), and raises :class:`Terminated` in the main thread, so that ``finally`` clauses still run (the
run-folder lock is released, temporary files are removed); the CLI then exits with ``128 + signum``.

Python swallows an exception raised where it cannot propagate (an at-fork callback such as ``logging``'s, a
``__del__``, a weakref callback) and prints it as "Exception ignored". A :class:`Terminated` that lands there is
not lost: the stop is remembered, the unraisable hook stays silent about it, whatever the block then raises (the
data loader's "worker exited unexpectedly" once its workers are stopped) or returns becomes the
:class:`Terminated` again at the block's end, and long loops call :func:`raise_if_stopped` at each step.

A forked child that inherited the handler (a data-loader worker) is not the owner: there the signal keeps its
default meaning (SIGINT raises KeyboardInterrupt, the others end the process).

Descendants are found through ``/proc`` (every process whose parent chain leads to this one); where ``/proc``
is missing, the ``multiprocessing`` children of this process.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import threading
import time
from collections.abc import Iterator

#: The signals a command handles: a kill, Ctrl-C, a closed terminal.
HANDLED = tuple(s for s in (getattr(signal, "SIGTERM", None), signal.SIGINT, getattr(signal, "SIGHUP", None))
                if s is not None)
#: Seconds the descendants get to exit after SIGTERM before they are killed.
GRACE_S = 2.0


class Terminated(BaseException):
    """Raised in the command's main thread when a handled signal arrives (a BaseException: an ``except
    Exception`` on the way must not swallow it)."""

    def __init__(self, signum: int) -> None:
        self.signum = signum
        super().__init__(signal_name(signum))


def signal_name(signum: int) -> str:
    try:
        return signal.Signals(signum).name
    except ValueError:
        return f"signal {signum}"


def _parents() -> dict[int, int]:
    """pid -> parent pid of every live (non-zombie) process, from ``/proc`` (empty where there is none)."""
    out: dict[int, int] = {}
    try:
        entries = os.listdir("/proc")
    except OSError:
        return out
    for entry in entries:
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", "rb") as fh:  # a kernel file, not input: read as it is
                fields = fh.read(4096).rsplit(b")", 1)[1].split()
        except (OSError, IndexError):
            continue  # exited meanwhile
        if len(fields) >= 2 and fields[0] not in (b"Z", b"X"):
            out[int(entry)] = int(fields[1])
    return out


def descendants(pid: int | None = None) -> list[int]:
    """Live descendants of ``pid`` (default: this process), children first."""
    root = os.getpid() if pid is None else pid
    parents = _parents()
    if not parents:
        return [p.pid for p in multiprocessing.active_children() if p.pid] if root == os.getpid() else []
    children: dict[int, list[int]] = {}
    for child, parent in parents.items():
        children.setdefault(parent, []).append(child)
    found: list[int] = []
    frontier = [root]
    while frontier:
        kids = [c for p in frontier for c in children.get(p, []) if c not in found and c != root]
        found += kids
        frontier = kids
    return found


#: ``multiprocessing``'s own helper processes (a spawn or forkserver start method starts them), by their command line.
_HELPERS = (b"multiprocessing.resource_tracker", b"multiprocessing.forkserver")


def _is_mp_helper(pid: int) -> bool:
    """Whether ``pid`` is a ``multiprocessing`` resource tracker or fork server (from ``/proc``)."""
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as fh:  # a kernel file, not input
            cmdline = fh.read(4096)
    except OSError:
        return False
    return any(h in cmdline for h in _HELPERS)


def stop_descendants(grace_s: float = GRACE_S) -> list[int]:
    """SIGTERM to every descendant, then SIGKILL to those alive after ``grace_s``; returns the pids stopped.

    Exited children are left for their owners to collect (``multiprocessing`` joins them); a zombie counts as
    gone. ``multiprocessing``'s resource tracker and fork server are spared: they end by themselves when this
    process exits (their pipe closes), and the tracker must outlive the pool's clean-up, which unregisters its
    semaphores there (a tracker killed first is relaunched empty and prints a KeyError per semaphore)."""
    targets = [pid for pid in descendants() if not _is_mp_helper(pid)]
    for pid in targets:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.kill(pid, signal.SIGTERM)
    deadline = time.monotonic() + grace_s
    while time.monotonic() < deadline:
        alive = set(descendants()) & set(targets)
        if not alive:
            break
        time.sleep(0.05)
    for pid in {p for p in descendants() if not _is_mp_helper(p)} | (set(targets) & set(_parents())):
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.kill(pid, signal.SIGKILL)
    return targets


#: The signal that stopped the command, once a handled one arrived inside :func:`ending_children_on_signals`,
#: and the pid of the process that owns that block (-1 outside it).
_stopped_by: list[int] = []
_owner: list[int] = [-1]


def raise_if_stopped() -> None:
    """Raise :class:`Terminated` again if a handled signal arrived and its exception was swallowed on the way
    (module docstring); a no-op otherwise. For loops that may outlive a swallowed stop (a training epoch)."""
    if _stopped_by and os.getpid() == _owner[0]:
        raise Terminated(_stopped_by[0])


def _silent_about_stops(previous_hook):
    def hook(unraisable) -> None:
        if unraisable.exc_type is not None and issubclass(unraisable.exc_type, Terminated):
            return  # remembered in _stopped_by; re-raised by the block's end or raise_if_stopped
        previous_hook(unraisable)
    return hook


@contextlib.contextmanager
def ending_children_on_signals() -> Iterator[None]:
    """Within the block, a handled signal stops every descendant and raises :class:`Terminated` (module
    docstring); outside it, the previous handlers are back. Outside the main thread it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    owner = os.getpid()
    # a signal the command was started ignoring (nohup, a background job's SIGINT) stays ignored
    previous = {s: old for s in HANDLED if (old := signal.getsignal(s)) is not signal.SIG_IGN}

    def handler(signum: int, frame) -> None:
        if os.getpid() != owner:  # a forked child (data-loader worker) that inherited the handler
            if signum == signal.SIGINT:
                signal.default_int_handler(signum, frame)
            signal.signal(signum, signal.SIG_DFL)
            os.kill(os.getpid(), signum)
            return
        for s in previous:  # one stop: a second signal while the children are stopped is ignored
            signal.signal(s, signal.SIG_IGN)
        _stopped_by.append(signum)
        if hasattr(signal, "SIGCHLD"):
            # torch's data loader turns a worker's exit into an error of the main thread: these exits are ours
            signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        stop_descendants()
        raise Terminated(signum)

    for s in previous:
        signal.signal(s, handler)
    _stopped_by.clear()
    _owner[0] = owner
    previous_hook = sys.unraisablehook
    sys.unraisablehook = _silent_about_stops(previous_hook)
    try:
        yield
    except Terminated:
        raise
    except BaseException as exc:
        if _stopped_by:  # the stop was swallowed, and what followed from it (a stopped worker) surfaced instead
            raise Terminated(_stopped_by[0]) from exc
        raise
    else:
        if _stopped_by:
            raise Terminated(_stopped_by[0])
    finally:
        sys.unraisablehook = previous_hook
        _owner[0] = -1
        for s, old in previous.items():
            signal.signal(s, old if old is not None else signal.SIG_DFL)
