"""Fuzz targets of issue 30 that need the operating system: output paths against input paths, the run-folder
lock, special files in place of a dataset or config file, and signals to a command with child processes.

Each case is a seeded random arrangement (its input bytes are a JSON description, so bench_fuzz's failure
examples show it), run for real on the file system or with real processes, and judged by an oracle written
independently of the code under test:

* ``output-paths``: which outputs clash with inputs or other outputs is computed from ``os.stat`` (device and
  inode) of the nearest existing place each path leads to (links followed by the kernel, ``..`` after a link
  taken as the kernel takes it), never from ``bm2cp.output_paths``; a clash let through is ``data loss:``.
* ``run-lock``: a state machine of who should own the folder, checked after every step with a probe
  ``flock`` on a fresh descriptor, the owner's pid in the lock file and the text of every refusal; holders
  are this process and child processes (``python -c``) killed with SIGKILL.
* ``special-files``: every reader the safe-open helper guards, given a FIFO, a folder, a symlink loop, a
  dangling link, a link to ``/dev/zero``, ... in a reader server process with a wall-clock limit (a FIFO
  blocks in ``open``, where no CPU timer fires), so that a hang is reported and the server replaced.
* ``signals``: ``bm2cp simulate --workers N`` (the cheapest command with child processes: a spawn pool for
  OPV2V, worker processes and a queue for DAIR) in a new session, signalled at a random delay once its
  workers run; every process of the session must be gone within seconds and the exit code be 128 + signum.
"""

from __future__ import annotations

import atexit
import fcntl
import hashlib
import json
import os
import random
import select
import shutil
import signal
import socket
import subprocess
import sys
import time
import traceback
from pathlib import Path
from typing import Any

from bm2cp.engine.run_lock import LOCK_FILE, RunFolderLock, RunFolderLocked
from bm2cp.errors import BM2CPError, ConfigError
from bm2cp.output_paths import PathRole, check_no_clash
from fuzz_core import CpuTimeExceeded, Target

_ROOT = Path(__file__).resolve().parents[2]


class WallTimeExceeded(CpuTimeExceeded):
    """A case over its wall-clock limit (reported as a hang by run_one)."""


def _case(data: bytes) -> dict:
    return json.loads(data.decode())


def _dumps(case: dict) -> bytes:
    return json.dumps(case, sort_keys=True).encode()


def _readline(stream, timeout_s: float, what: str) -> str:
    """One line of a child's ``stream`` within ``timeout_s`` of wall time, else WallTimeExceeded."""
    end = time.monotonic() + timeout_s
    buf = b""
    fd = stream.fileno()
    while not buf.endswith(b"\n"):
        left = end - time.monotonic()
        if left <= 0 or not select.select([fd], [], [], left)[0]:
            raise WallTimeExceeded(f"{what}: no answer within {timeout_s:g} s of wall time")
        chunk = os.read(fd, 1)
        if not chunk:
            return buf.decode(errors="replace")  # the child exited
        buf += chunk
    return buf.decode(errors="replace")


# -- output paths against input paths ----------------------------------------------------------------------
#: The scratch tree of every case (``name -> link target`` for links, ``/`` ending a folder).
_TREE = ("in.bin", "other.bin", "d/", "d/x.bin", "d/e/", "d/e/y.bin")
_LINKS = {"sl": "in.bin", "dl": "d", "deep": "d/e", "dang": "gone.bin", "lx": "d/x.bin"}
_IN_FILES = ("in.bin", "other.bin", "hl", "sl", "abs", "d/x.bin", "d/e/y.bin", "lx")
_IN_FOLDERS = ("d", "dl", "deep", "d/e", "d", "d/e", ".")
#: Other names of the same file or folder (a hard link, symbolic links), for outputs aimed at an input.
_ALIASES = (("in.bin", "hl", "sl"), ("other.bin", "abs"), ("d/x.bin", "lx", "dl/x.bin"), ("d", "dl"),
            ("d/e", "deep", "dl/e"))
_NEW = ("new.bin", "d/new.bin", "d/e/new.bin", "dl/new.bin", "deep/new.bin", "gone.bin", "dang", "newdir",
        "newdir/z.bin", "dl/e/new.bin", "d/e")


def _spell(rel: str, rng: random.Random) -> str:
    """Another spelling of ``rel`` (under the case folder) that leads to the same place."""
    parts = [p for p in rel.split("/") if p not in ("", ".")]
    for _ in range(rng.randint(0, 2)):
        op = rng.randrange(5)
        if op == 0:
            parts.insert(rng.randint(0, max(0, len(parts) - 1)), ".")  # never last: "file/." is no file
        elif op == 1 and len(parts) >= 2:
            parts.insert(rng.randint(1, len(parts) - 1), "")  # a doubled slash inside
        elif op == 2:
            parts[0:0] = [rng.choice(["d", "dl"]), ".."]  # a real folder and back (dl/.. is d/.. as well)
        elif op == 3 and parts[:1] == ["d"]:
            parts[0:1] = ["deep", ".."]  # deep -> d/e, so deep/.. is d (lexically it would be the case folder)
        elif op == 4 and parts[:1] == ["d"]:
            parts[0:1] = ["dl"]
    return "/".join(parts) or "."


def _paths_generate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    inputs = []
    for _ in range(rng.randint(1, 2)):
        if rng.random() < 0.7:
            inputs.append({"rel": _spell(rng.choice(_IN_FILES), rng), "folder": False})
        else:
            inputs.append({"rel": _spell(rng.choice(_IN_FOLDERS), rng), "folder": True})
    outputs = []
    for _ in range(rng.randint(1, 2)):
        r = rng.random()
        if r < 0.3:  # onto an input, by another name or spelled otherwise
            other = rng.choice(inputs)
            rel = next((rng.choice(names) for names in _ALIASES if other["rel"] in names), other["rel"])
            outputs.append({"rel": _spell(rng.choice([rel, other["rel"]]), rng),
                            "folder": other["folder"] and rng.random() < 0.7})
        elif r < 0.4 and outputs:  # onto another output
            outputs.append({"rel": _spell(outputs[-1]["rel"], rng), "folder": rng.random() < 0.3})
        else:
            rel = rng.choice(_NEW * 2 + _IN_FILES + _IN_FOLDERS)
            outputs.append({"rel": _spell(rel, rng), "folder": rel.endswith("dir") or rng.random() < 0.25})
    return _dumps({"inputs": inputs, "outputs": outputs, "relative": rng.random() < 0.25})


def _build_tree(root: Path) -> None:
    if root.exists():
        shutil.rmtree(root)
    root.mkdir(parents=True)
    for name in _TREE:
        if name.endswith("/"):
            (root / name).mkdir()
        else:
            (root / name).write_bytes(hashlib.sha256(name.encode()).digest())
    os.link(root / "in.bin", root / "hl")
    for name, target in _LINKS.items():
        os.symlink(target, root / name)
    os.symlink(str(root / "other.bin"), root / "abs")


def _snapshot(root: Path) -> dict[str, tuple]:
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            p = os.path.join(dirpath, name)
            st = os.lstat(p)
            if os.path.islink(p):
                body: Any = os.readlink(p)
            elif os.path.isfile(p):
                body = hashlib.sha256(Path(p).read_bytes()).hexdigest()
            else:
                body = None
            out[os.path.relpath(p, root)] = (st.st_mode, st.st_ino, st.st_size, st.st_mtime_ns, body)
    return out


def _where(path: str, hops: int = 0) -> tuple[str, tuple[int, int], tuple[str, ...]]:
    """(the deepest existing place ``path`` leads to, spelled with no link as its last name, so that ``/..``
    after it is its real folder; its device and inode; the names that would be created under it). Every link
    is replaced by its target where the walk meets it (a dangling one too: writing through it creates the
    target), ``..`` is left to the kernel (``os.stat``); nothing is normalised lexically."""
    parts = [p for p in path.split("/") if p not in ("", ".")]
    cur = ""
    for i, name in enumerate(parts):
        nxt = cur + "/" + name
        if os.path.islink(nxt) and hops < 40:
            target = os.readlink(nxt)
            return _where((target if target.startswith("/") else cur + "/" + target) + "/"
                          + "/".join(parts[i + 1:]), hops + 1)
        try:
            os.stat(nxt)
        except FileNotFoundError:
            st = os.stat(cur or "/")
            return cur or "/", (st.st_dev, st.st_ino), tuple(parts[i:])
        cur = nxt
    st = os.stat(cur or "/")
    return cur or "/", (st.st_dev, st.st_ino), ()


def _place(path: str) -> tuple:
    _, ident, tail = _where(path)
    return ident, tail


def _above(path: str) -> list[tuple]:
    """Every place strictly above the one ``path`` leads to (its folder, that folder's folder, ... up to /)."""
    cur, ident, tail = _where(path)
    out = [(ident, tail[:k]) for k in range(len(tail))]
    if not tail and not os.path.isdir(cur):  # a file: its folder is what its (link-free) spelling names
        cur = cur.rsplit("/", 1)[0] or "/"
        st = os.stat(cur)
        out.append(((st.st_dev, st.st_ino), ()))
    seen = {(os.stat(cur).st_dev, os.stat(cur).st_ino)}
    while True:
        cur = cur.rstrip("/") + "/.."
        st = os.stat(cur)
        up = (st.st_dev, st.st_ino)
        if up in seen:
            return out
        seen.add(up)
        out.append((up, ()))


def _expected_clashes(inputs: list[dict], outputs: list[dict]) -> list[str]:
    """The oracle: every (output, other) pair where the output is, lies inside or holds the other."""
    found = []
    for i, o in enumerate(outputs):
        for b in outputs[:i] + inputs:
            po, pb = _place(o["abs"]), _place(b["abs"])
            if po == pb:
                found.append(f"{o['rel']} is {b['rel']}")
            elif b["folder"] and pb in _above(o["abs"]):
                found.append(f"{o['rel']} lies inside {b['rel']}")
            elif o["folder"] and po in _above(b["abs"]):
                found.append(f"{o['rel']} holds {b['rel']}")
    return found


def paths_target(work: Path) -> Target:
    """Random outputs against random inputs (the same file, a symbolic or hard link to it, a folder holding it,
    ``..`` spellings, a dangling link): refused exactly when they clash, and nothing on disk changes."""
    root = work / "case"

    def parse(data: bytes) -> dict:
        case = _case(data)
        _build_tree(root)
        before = _snapshot(root)
        for role in case["inputs"] + case["outputs"]:
            role["abs"] = str(root) + "/" + role["rel"]  # what the kernel opens from cwd = root, spelled out
        given = (lambda r: r["rel"]) if case["relative"] else (lambda r: r["abs"])
        cwd = os.getcwd()
        refused = None
        try:
            os.chdir(root)
            check_no_clash(inputs=[PathRole(f"--in{i}", given(r), r["folder"]) for i, r in enumerate(case["inputs"])],
                           outputs=[PathRole(f"--out{i}", given(r), r["folder"])
                                    for i, r in enumerate(case["outputs"])])
        except ConfigError as exc:
            refused = str(exc)
        finally:
            os.chdir(cwd)
        return {"case": case, "refused": refused, "before": before, "after": _snapshot(root)}

    def check(result: dict) -> None:
        case, refused = result["case"], result["refused"]
        changed = sorted(k for k in set(result["before"]) | set(result["after"])
                         if result["before"].get(k) != result["after"].get(k))
        assert not changed, f"data loss: the check changed {changed} on disk"
        clashes = _expected_clashes(case["inputs"], case["outputs"])
        if clashes:
            assert refused is not None, f"data loss: not refused although {clashes[0]}"
            assert "\n" not in refused.strip(), f"a refusal of {refused.count(chr(10)) + 1} lines"
            assert "--out" in refused, f"the refusal names no output: {refused[:200]!r}"
        else:
            assert refused is None, f"refused without a clash: {refused[:300]!r}"

    seeds = [_dumps({"inputs": [{"rel": "in.bin", "folder": False}], "outputs": [{"rel": "new.bin", "folder": False}],
                     "relative": False}),
             _dumps({"inputs": [{"rel": "d", "folder": True}], "outputs": [{"rel": "dl/new.bin", "folder": False}],
                     "relative": False})]
    return Target(name="output-paths", seeds=seeds, mutate=_paths_generate, parse=parse, check=check)


# -- the run-folder lock -----------------------------------------------------------------------------------
_HOLDER = """\
import sys
from bm2cp.engine.run_lock import RunFolderLock, RunFolderLocked
lock = RunFolderLock(sys.argv[1])
try:
    lock.acquire()
except RunFolderLocked as exc:
    print("refused " + str(exc).replace("\\n", "\\\\n"), flush=True)
    sys.exit(0)
print("held", flush=True)
for line in sys.stdin:
    if line.strip() == "release":
        lock.release()
        print("released", flush=True)
"""
_CHILD_S = 60.0  # a python start and one import on a loaded 2-core machine


def _lock_generate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    slots = [rng.choice(["here", "child"]) for _ in range(rng.randint(2, 3))]
    steps = []
    for _ in range(rng.randint(3, 9)):
        s = rng.randrange(len(slots))
        ops = ["acquire", "acquire", "release"] + (["kill", "kill"] if slots[s] == "child" else [])
        steps.append([rng.choice(ops), s])
    return _dumps({"slots": slots, "steps": steps})


def _probe(path: Path) -> bool:
    """Whether some process holds the lock file (a fresh descriptor cannot take it)."""
    if not path.exists():
        return False
    fd = os.open(path, os.O_RDWR)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)  # closing drops the probe's own lock, if it got one
    return False


def lock_target(work: Path) -> Target:
    """Acquire / release / SIGKILL of holders in this process and in child processes on one run folder: a second
    holder is refused while the first lives, in one line naming the folder and the owner, and takes over once
    the owner released or died."""
    counter = [0]

    def parse(data: bytes) -> dict:
        case = _case(data)
        counter[0] += 1
        run = work / f"run-{counter[0]}"
        env = {**os.environ, "PYTHONPATH": str(_ROOT), "OMP_NUM_THREADS": "1"}
        here: dict[int, RunFolderLock] = {}
        kids: dict[int, subprocess.Popen] = {}
        trace = []
        try:
            for op, s in case["steps"]:
                row: dict[str, Any] = {"op": op, "slot": s}
                if op == "acquire" and case["slots"][s] == "here":
                    lock = RunFolderLock(run)
                    try:
                        here[s] = lock.acquire()
                        row.update(result="held", pid=os.getpid())
                    except RunFolderLocked as exc:
                        row.update(result="refused", message=str(exc))
                elif op == "acquire":
                    if s in kids and kids[s].poll() is None:
                        kids[s].kill()  # a released holder: a new process asks
                        kids[s].wait()
                    kids[s] = p = subprocess.Popen([sys.executable, "-c", _HOLDER, str(run)], env=env,
                                                   stdin=subprocess.PIPE, stdout=subprocess.PIPE)
                    line = _readline(p.stdout, _CHILD_S, f"holder process {s}")
                    word, _, message = line.strip().partition(" ")
                    row.update(result=word or f"exited {p.wait()}", message=message, pid=p.pid)
                elif op == "release" and case["slots"][s] == "here":
                    if s in here:
                        here.pop(s).release()
                        row["result"] = "released"
                elif op == "release":
                    if s in kids and kids[s].poll() is None:
                        kids[s].stdin.write(b"release\n")
                        kids[s].stdin.flush()
                        row["result"] = _readline(kids[s].stdout, _CHILD_S, f"holder process {s}").strip()
                elif op == "kill" and s in kids and kids[s].poll() is None:
                    kids[s].send_signal(signal.SIGKILL)
                    kids[s].wait()
                    row["result"] = "killed"
                lock_path = run / LOCK_FILE
                row["probe"] = _probe(lock_path)
                row["file_pid"] = lock_path.read_text().strip() if lock_path.exists() else None
                trace.append(row)
        finally:
            for lock in here.values():
                lock.release()
            for p in kids.values():
                if p.poll() is None:
                    p.kill()
                p.wait()
                for stream in (p.stdin, p.stdout):
                    stream.close()
        return {"slots": case["slots"], "trace": trace}

    def check(result: dict) -> None:
        owner: int | None = None  # the slot that should hold the lock
        owner_pid: int | None = None
        for k, row in enumerate(result["trace"]):
            op, s, got = row["op"], row["slot"], row.get("result")
            where = f"step {k} ({op} by holder {s})"
            if op == "acquire" and owner == s and result["slots"][s] == "child":
                owner = owner_pid = None  # a child slot asks with a new process: its previous one is killed first
            if op == "acquire":
                if owner is None:
                    assert got == "held", f"{where}: the lock is free, yet {got}: {row.get('message', '')[:200]!r}"
                    owner, owner_pid = s, row["pid"]
                else:
                    assert got == "refused", f"{where}: holder {owner} (pid {owner_pid}) owns the folder, yet {got}"
                    message = row["message"]
                    assert "\n" not in message and "\\n" not in message, f"{where}: a refusal of several lines"
                    assert "run-" in message and str(owner_pid) in message, \
                        f"{where}: the refusal names neither the folder nor the owner {owner_pid}: {message[:200]!r}"
            elif op == "release" and owner == s and got is not None:
                assert got == "released", f"{where}: {got}"
                owner = owner_pid = None
            elif op == "kill" and got == "killed" and owner == s:
                owner = owner_pid = None  # the owner died: the next one takes over
            assert row["probe"] == (owner is not None), \
                f"{where}: the lock is {'held' if row['probe'] else 'free'}, holder {owner} should " \
                f"{'hold it' if owner is not None else 'be none'}"
            if owner is not None:
                assert row["file_pid"] == str(owner_pid), \
                    f"{where}: the lock file names {row['file_pid']!r}, the owner is {owner_pid}"

    seeds = [_dumps({"slots": ["child", "here"], "steps": [["acquire", 0], ["acquire", 1], ["kill", 0],
                                                            ["acquire", 1], ["release", 1], ["acquire", 0]]})]
    return Target(name="run-lock", seeds=seeds, mutate=_lock_generate, parse=parse, check=check)


# -- special files in place of a dataset or config file ----------------------------------------------------
#: Reader kinds (every file kind of bm2cp.data.io.files.MAX_BYTES a user hands over or a dataset holds) and
#: the file name extension of each.
_KINDS = {"config": "yaml", "config-base": "yaml", "yaml": "yaml", "json": "json", "pcd": "pcd", "image": "png",
          "key": "key", "npz": "npz", "safetensors": "safetensors"}
_SPECIALS = ("fifo", "folder", "loop", "dangling", "dev-zero", "dev-null", "link-to-fifo", "link-to-folder",
             "socket", "link-chain-to-dev-zero")
_VICTIM = "fuzz-special"
_SPECIAL_WALL_S = 10.0  # a genuine read takes milliseconds; a blocked open or an endless read is caught here


def _regular_bytes(kind: str) -> bytes:
    import io

    import numpy as np

    if kind in ("config", "config-base"):
        return b"run:\n  seed: 1\n"
    if kind == "yaml":
        return b"lidar_pose: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]\n"
    if kind == "json":
        return b'{"a": 1}'
    if kind == "key":
        return b"0123456789abcdef0123456789abcdef\n"
    if kind == "image":
        from PIL import Image
        buf = io.BytesIO()
        Image.new("RGB", (4, 3), (10, 20, 30)).save(buf, format="PNG")
        return buf.getvalue()
    if kind == "npz":
        buf = io.BytesIO()
        np.savez(buf, a=np.zeros(3, dtype=np.float32))
        return buf.getvalue()
    if kind == "pcd":
        return (b"# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                b"WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3 0.5\n4 5 6 0.25\n")
    if kind == "safetensors":
        return (_ROOT / "bm2cp" / "pretrained" / "lite-attention.safetensors").read_bytes()
    raise KeyError(kind)


def _readers() -> dict:
    """Each kind's reader (imported in the server process only)."""
    from bm2cp.config import read_config_file
    from bm2cp.data.io import read_json, read_yaml
    from bm2cp.data.io.images import read_image
    from bm2cp.data.io.pcd import read_pcd
    from bm2cp.engine.checkpoint import read_model_metadata
    from bm2cp.eval.npz import read_npz
    from bm2cp.runtime.session import _key

    return {"config": read_config_file, "config-base": read_config_file, "yaml": read_yaml, "json": read_json,
            "pcd": read_pcd, "image": read_image, "key": _key, "safetensors": read_model_metadata,
            "npz": lambda p: read_npz(p, required=["a"], max_bytes=1 << 20),
            "unguarded": lambda p: open(p, "rb").read()}  # the harness's own test: a reader that blocks


def _serve() -> None:
    """The reader server: one JSON case per line on stdin, one JSON answer per line on stdout."""
    import resource
    import warnings

    warnings.simplefilter("ignore")
    readers = _readers()
    try:  # an endless read (a regression letting /dev/zero through) ends in MemoryError, not in the OOM killer
        with open("/proc/self/status") as fh:
            data_kb = next(int(line.split()[1]) for line in fh if line.startswith("VmData:"))
        resource.setrlimit(resource.RLIMIT_DATA, ((data_kb << 10) + (2 << 30), resource.RLIM_INFINITY))
    except (OSError, ValueError, StopIteration):
        pass
    print("ready", flush=True)
    for line in sys.stdin:
        case = json.loads(line)
        try:
            readers[case["kind"]](Path(case["path"]))
            answer = {"status": "ok"}
        except BM2CPError as exc:
            answer = {"status": "error", "type": type(exc).__name__, "message": str(exc)}
        except BaseException:  # noqa: BLE001 - reported to the harness as a traceback
            answer = {"status": "crash", "traceback": traceback.format_exc(limit=-6)}
        print(json.dumps(answer), flush=True)


class ReaderRefused(BM2CPError):
    """A reader's BM2CPError, as the server reported it."""


class _Server:
    def __init__(self) -> None:
        self.proc: subprocess.Popen | None = None
        atexit.register(self.stop)

    def ask(self, kind: str, path: Path, *, wall_s: float = _SPECIAL_WALL_S) -> dict:
        if self.proc is None or self.proc.poll() is not None:
            env = {**os.environ, "PYTHONPATH": str(_ROOT), "OMP_NUM_THREADS": "1"}
            self.proc = subprocess.Popen([sys.executable, __file__, "--serve"], env=env, stdin=subprocess.PIPE,
                                         stdout=subprocess.PIPE)
            ready = _readline(self.proc.stdout, 300.0, "the reader server")
            if ready.strip() != "ready":
                raise RuntimeError(f"the reader server did not start: {ready!r}")
        self.proc.stdin.write(json.dumps({"kind": kind, "path": str(path)}).encode() + b"\n")
        self.proc.stdin.flush()
        try:
            line = _readline(self.proc.stdout, wall_s, f"the {kind} reader on {path.name}")
        except WallTimeExceeded:
            self.stop()  # blocked: the next case gets a fresh server
            raise
        if not line:
            self.stop()
            raise RuntimeError(f"the reader server died reading {path}")
        return json.loads(line)

    def stop(self) -> None:
        if self.proc is not None:
            if self.proc.poll() is None:
                self.proc.kill()
            self.proc.wait()
            self.proc.stdin.close()
            self.proc.stdout.close()
            self.proc = None


def _special_generate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    return _dumps({"kind": rng.choice(list(_KINDS)),
                   "special": rng.choice(_SPECIALS) if rng.random() < 0.95 else "regular",
                   "spelling": rng.choice(["plain", "plain", "dot", "link-folder"])})


def _make_special(folder: Path, victim: Path, special: str, kind: str) -> list[socket.socket]:
    """Put ``special`` at ``victim``; returns sockets to keep open for the case."""
    keep: list[socket.socket] = []
    if special == "regular":
        victim.write_bytes(_regular_bytes(kind))
    elif special == "fifo":
        os.mkfifo(victim)
    elif special == "folder":
        victim.mkdir()
    elif special == "loop":
        os.symlink(victim.name + ".b", victim)
        os.symlink(victim.name, victim.with_name(victim.name + ".b"))
    elif special == "dangling":
        os.symlink("missing-" + victim.name, victim)
    elif special in ("dev-zero", "dev-null"):
        os.symlink("/dev/zero" if special == "dev-zero" else "/dev/null", victim)
    elif special == "link-to-fifo":
        os.mkfifo(folder / "real.fifo")
        os.symlink("real.fifo", victim)
    elif special == "link-to-folder":
        (folder / "real.d").mkdir()
        os.symlink("real.d", victim)
    elif special == "socket":
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.bind(str(victim))
        keep.append(s)
    elif special == "link-chain-to-dev-zero":
        os.symlink("/dev/zero", folder / "z1")
        os.symlink("z1", victim)
    return keep


def _case_folder(work: Path, counter: list[int]) -> Path:
    """A new empty folder ``work/case-N`` for the next case (``counter[0]`` counts the cases)."""
    counter[0] += 1
    folder = work / f"case-{counter[0]}"
    folder.mkdir(parents=True)
    return folder


def special_target(work: Path) -> Target:
    """A FIFO, a folder, a symbolic link loop, a dangling link, a link to /dev/zero, ... where a config, its
    ``base:``, a dataset YAML / JSON / PCD / image, a key file, an NPZ or weights are expected: refused in one
    line naming the file, within a wall-clock limit."""
    server = _Server()
    counter = [0]

    def parse(data: bytes) -> dict:
        case = _case(data)
        folder = _case_folder(work, counter)
        kind, special = case["kind"], case["special"]
        victim = folder / f"{_VICTIM}.{_KINDS[kind]}"
        keep = _make_special(folder, victim, special, kind)
        try:
            path = victim
            if kind == "config-base":
                (folder / "main.yaml").write_text(f"base: {victim.name}\nrun:\n  seed: 2\n")
                path = folder / "main.yaml"
            if case["spelling"] == "dot":
                path = Path(str(path.parent) + "/./" + path.name)
            elif case["spelling"] == "link-folder":
                os.symlink(folder.name, work / f"via-{counter[0]}")
                path = work / f"via-{counter[0]}" / path.name
            answer = server.ask(kind, path)
        finally:
            for s in keep:
                s.close()
        if answer["status"] == "error":
            raise ReaderRefused(answer["message"])
        if answer["status"] == "crash":
            raise RuntimeError(f"the {kind} reader raised:\n{answer['traceback']}")
        return case

    def check(case: dict) -> None:
        assert case["special"] == "regular", f"a {case['special']} accepted as a {case['kind']} file"

    seeds = [_dumps({"kind": k, "special": "regular", "spelling": "plain"}) for k in ("config", "pcd", "key")]
    return Target(name="special-files", seeds=seeds, mutate=_special_generate, parse=parse, check=check,
                  names_file=_VICTIM)


# -- signals to a command with child processes -------------------------------------------------------------
_SIGNALS = ("SIGTERM", "SIGINT", "SIGHUP")
_FORMATS = {"opv2v": ["--preset", "opv2v-lite"], "dair": ["--preset", "dair-lite"]}
_SIM_SMALL = ["lidar.channels=8", "world.blocks_x=2", "world.blocks_y=2"]
_START_S = 240.0  # the workers' start (spawn, imports) on a loaded 2-core machine
_EXIT_S = 30.0  # the command's own exit after the signal: its grace period is 2 s
_GONE_S = 5.0  # every process of the command's session gone after it exited


def _session_members(sid: int) -> list[int]:
    """Live (non-zombie) processes of session ``sid``, from /proc (the command's own bookkeeping aside)."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", "rb") as fh:
                fields = fh.read(4096).rsplit(b")", 1)[1].split()
        except (OSError, IndexError):
            continue
        if len(fields) > 3 and fields[0] not in (b"Z", b"X") and int(fields[3]) == sid:
            found.append(int(entry))
    return found


def _signals_generate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    return _dumps({"signal": rng.choice(_SIGNALS), "delay_s": rng.choice([0.0, 0.3, 1.5]),
                   "format": rng.choice(list(_FORMATS)), "workers": rng.choice([2, 3]),
                   "to": rng.choice(["process", "process", "group"])})


def signals_target(work: Path) -> Target:
    """SIGTERM / SIGINT / SIGHUP at a random delay to ``bm2cp simulate --workers N`` once its workers run (to its
    process, or to its whole process group as a terminal's Ctrl-C does): exit code 128 + signum, one line
    saying so, no traceback, and no process of its session left within seconds."""
    counter = [0]

    def parse(data: bytes) -> dict:
        case = _case(data)
        folder = _case_folder(work, counter)
        signum = int(getattr(signal, case["signal"]))
        cmd = [sys.executable, "-m", "bm2cp.cli", "simulate", *_FORMATS[case["format"]], "--out", str(folder / "d"),
               "--scenarios", "6", "--frames", "200", "--workers", str(case["workers"]), "--no-progress",
               *_SIM_SMALL]
        env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONUNBUFFERED": "1", "PYTHONPATH": str(_ROOT)}
        with open(folder / "stderr.txt", "w+b") as err:
            # its own session: every process it starts is found; SIGINT at its default even where this test was
            # started ignoring it (a background job), since a command keeps an ignored signal ignored
            proc = subprocess.Popen(cmd, cwd=folder, env=env, stdout=subprocess.DEVNULL, stderr=err,
                                    start_new_session=True,
                                    preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
            try:
                deadline = time.monotonic() + _START_S
                while time.monotonic() < deadline and proc.poll() is None \
                        and len(_session_members(proc.pid)) < case["workers"] + 1:
                    time.sleep(0.1)
                members = _session_members(proc.pid)
                if proc.poll() is not None or len(members) < case["workers"] + 1:
                    err.seek(0)
                    raise RuntimeError(f"the command never ran {case['workers']} workers (exit {proc.poll()}): "
                                       f"{err.read()[-1500:].decode(errors='replace')}")
                time.sleep(case["delay_s"])
                started = time.monotonic()
                if case["to"] == "group":
                    os.killpg(proc.pid, signum)
                else:
                    os.kill(proc.pid, signum)
                try:
                    code = proc.wait(timeout=_EXIT_S)
                except subprocess.TimeoutExpired:
                    raise WallTimeExceeded(f"still running {_EXIT_S:g} s after {case['signal']}") from None
                exit_s = time.monotonic() - started
                end = time.monotonic() + _GONE_S
                while _session_members(proc.pid) and time.monotonic() < end:
                    time.sleep(0.1)
                left = _session_members(proc.pid)
                err.seek(0)
                stderr = err.read().decode(errors="replace")
            finally:
                if proc.poll() is None:
                    proc.kill()
                    proc.wait()
                for pid in _session_members(proc.pid):
                    try:
                        os.kill(pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
        shutil.rmtree(folder, ignore_errors=True)
        return {"case": case, "signum": signum, "code": code, "exit_s": exit_s, "left": left, "seen": members,
                "stderr": stderr}

    def check(r: dict) -> None:
        name = r["case"]["signal"]
        assert not r["left"], f"processes {r['left']} of the command (of {r['seen']}) alive {_GONE_S:g} s after " \
                              f"it exited on {name}"
        assert r["code"] == 128 + r["signum"], f"exit code {r['code']} on {name}, expected {128 + r['signum']}: " \
                                               f"{r['stderr'][-600:]!r}"
        assert "Traceback" not in r["stderr"], f"a traceback on {name}: {r['stderr'][-800:]!r}"
        assert f"stopped by {name}" in r["stderr"], f"no 'stopped by {name}' line: {r['stderr'][-600:]!r}"

    seeds = [_dumps({"signal": "SIGTERM", "delay_s": 0.3, "format": "opv2v", "workers": 2, "to": "process"})]
    return Target(name="signals", seeds=seeds, mutate=_signals_generate, parse=parse, check=check, max_cases=12)


if __name__ == "__main__" and sys.argv[1:] == ["--serve"]:
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    _serve()
