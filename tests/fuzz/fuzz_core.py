"""The fuzz harness shared by tests/fuzz and benchmarks/bench_fuzz.py: run one input through a reader in bounded
CPU time and classify the outcome, and the generic mutators (bytes and text tokens) the targets build on.

Property of every reader: an input either parses into a valid value, or raises a BM2CPError subclass whose
message is one line; never another exception type, and never more than :data:`CPU_LIMIT_S` of CPU time.
"""

from __future__ import annotations

import os
import random
import re
import signal
import time
import traceback
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Callable, Iterator

from hypothesis import HealthCheck, Phase, settings

from bm2cp.errors import BM2CPError

#: CPU seconds one input may take (CPU, not wall time, so that a loaded machine does not make it flaky).
#: Every seed input is a few KB and parses in milliseconds; seconds mean a hang or a bomb.
CPU_LIMIT_S = 1.0
#: Examples per property in CI (BM2CP_FUZZ_EXAMPLES raises it for a longer local run).
CI_EXAMPLES = int(os.environ.get("BM2CP_FUZZ_EXAMPLES", "100"))
#: Deterministic in CI: the same examples on every run, no example database written.
#: Shrinking re-runs a failing input's variants (a hang costs CPU_LIMIT_S each), so CI reports the input as
#: generated; BM2CP_FUZZ_SHRINK=1 asks hypothesis for a minimal one.
_PHASES = tuple(Phase) if os.environ.get("BM2CP_FUZZ_SHRINK") else (Phase.explicit, Phase.reuse, Phase.generate)
FUZZ_SETTINGS = settings(max_examples=CI_EXAMPLES, derandomize=True, deadline=None, database=None, phases=_PHASES,
                         suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
ROUND_TRIP_SETTINGS = settings(FUZZ_SETTINGS, max_examples=max(CI_EXAMPLES * 2 // 5, 20))

OUTCOMES = ("ok", "error", "long", "unclear", "invalid", "crash", "hang")
#: An error message longer than this (one line) is reported as "long": readable, but it quotes too much input.
LONG_MESSAGE = 1000


class CpuTimeExceeded(BaseException):
    """Raised by the CPU timer; a BaseException so that a reader's ``except Exception`` cannot swallow it."""


@dataclass
class Target:
    """One reader under fuzzing.

    Attributes:
        name: the reader's name in reports.
        seeds: valid inputs (bytes), mutated into the generated ones.
        mutate: (seed, rng, seeds) -> a new input.
        parse: input -> the reader's value (writes the input where the reader reads it).
        check: value -> None; AssertionError says why a parsed value is not valid.
        names_file: text every error message must contain (the scratch file's name), or None.
        max_cases: at most this many cases per run (a target whose case runs a command for seconds), or None.
    """

    name: str
    seeds: list[bytes]
    mutate: Callable[[bytes, random.Random, list[bytes]], bytes]
    parse: Callable[[bytes], Any]
    check: Callable[[Any], None]
    names_file: str | None = None
    max_cases: int | None = None

    def generate(self, rng: random.Random) -> bytes:
        return self.mutate(rng.choice(self.seeds), rng, self.seeds)


@dataclass
class Outcome:
    """``kind``: ok (valid value), error (a one-line BM2CPError naming the file), long (the same, over
    :data:`LONG_MESSAGE` characters), unclear (a BM2CPError of several lines or not naming the file), invalid
    (a value that is not valid), crash (any other exception), hang (over the CPU limit). ``detail``: the
    message, the traceback or what is invalid; ``cpu_s``: CPU seconds taken."""

    kind: str
    detail: str
    cpu_s: float

    @property
    def failed(self) -> bool:
        return self.kind not in ("ok", "error", "long")


@contextmanager
def cpu_limit(seconds: float) -> Iterator[None]:
    """Raise CpuTimeExceeded in this (main) thread once the process has used ``seconds`` more CPU time."""
    previous = signal.signal(signal.SIGPROF, _on_timer)
    signal.setitimer(signal.ITIMER_PROF, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, previous)


def _on_timer(signum: int, frame: Any) -> None:
    raise CpuTimeExceeded()


def run_one(target: Target, data: bytes, *, limit_s: float = CPU_LIMIT_S) -> Outcome:
    """Feed ``data`` to ``target`` and classify what happens (see :class:`Outcome`)."""
    start = time.process_time()
    try:
        with cpu_limit(limit_s):
            value = target.parse(data)
    except CpuTimeExceeded as exc:  # or a target's own wall-clock limit (a subclass, with its message)
        return Outcome("hang", str(exc) or f"over {limit_s} s of CPU time", time.process_time() - start)
    except BM2CPError as exc:
        used = time.process_time() - start
        message = str(exc)
        if "\n" in message.strip():
            return Outcome("unclear", f"a message of {message.strip().count(chr(10)) + 1} lines: {message[:300]!r}",
                           used)
        if target.names_file and target.names_file not in message:
            return Outcome("unclear", f"the message does not name the file: {message[:300]!r}", used)
        if len(message) > LONG_MESSAGE:
            return Outcome("long", f"a message of {len(message)} characters: {message[:300]!r}", used)
        return Outcome("error", message, used)
    except Exception:  # noqa: BLE001 - any other exception type is what this harness looks for
        return Outcome("crash", traceback.format_exc(limit=-6), time.process_time() - start)
    used = time.process_time() - start
    try:
        target.check(value)
    except AssertionError as exc:
        return Outcome("invalid", str(exc)[:500], used)
    return Outcome("ok", "", used)


def describe(data: bytes, outcome: Outcome, *, seeds: list[bytes] | None = None, limit: int = 600) -> str:
    """A failure report: the outcome and the input (repr, clipped around its first difference from the
    nearest of ``seeds``, where the mutation is)."""
    start = 0
    if seeds and len(data) > limit:
        common = max(len(os.path.commonprefix([data, s])) for s in seeds)
        start = max(0, common - limit // 4)
    shown = repr(data[start:start + limit])
    where = f" (bytes {start}..{min(start + limit, len(data))} of {len(data)})" if len(data) > limit else ""
    return f"{outcome.kind}: {outcome.detail}\ninput{where}: {shown}"


# ----------------------------------------------------------------------------------------------- values
#: Numbers as a careless or hostile writer puts them in text: non-finite, overflowing, beyond int64, digits of
#: other scripts, YAML / JSON spellings of each.
NASTY_NUMBERS = (
    "nan", "NaN", ".nan", "-nan", "inf", "-inf", ".inf", "-.inf", "Infinity", "-Infinity", "1e400", "-1e400",
    "1e308", "3e38", "-3e38", "1e-400", "4.9e-324", "9" * 30, "9" * 400, "9" * 5000, str(2**63), str(2**63 - 1),
    str(-2**63 - 1), str(2**64), "-1", "0", "-0", "-0.0", "0x10", "0o17", "1_000", "\u0661\u0662", "1e", "-",
    "+", ".", "", " ", "1.2.3", "12:30:00",
)
#: Words and YAML / JSON constructs in place of a token: other types, tags, aliases, unbalanced brackets.
NASTY_WORDS = (
    "null", "~", "true", "False", "[]", "{}", "[1, 2]", "{a: 1}", '"x"', "'", '"', "[", "]", "{", "}", ":", ",",
    "- ", "*a", "&a", "&a [*a, *a]", "!!python/object/apply:os.system ['true']", "!!python/tuple [1]",
    "!!binary AAAA", "!!float x", "!!int 1.5", "!!bool maybe", "!!timestamp x", "!!set [1]", "2021-08-18",
    "\t", "\x00", "\ufeff", "\u00e9", "\U0001F600",
    "\\", "%", "@", "`", "#", "<<: *a", "? ", "|", ">",
)
_TOKEN = re.compile(r"[-+]?[0-9][0-9.eE+\-_]*|[A-Za-z_][A-Za-z0-9_./-]*")


def mutate_bytes(data: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    """1-4 byte-level edits: bit flips, byte sets, truncation, deletion, insertion, repetition, splices."""
    out = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        n = len(out)
        op = rng.randrange(8)
        at = rng.randrange(n + 1)
        if op == 0 and n:
            out[min(at, n - 1)] ^= 1 << rng.randrange(8)
        elif op == 1 and n:
            out[min(at, n - 1)] = rng.choice(b"\x00\xff\x7f\x80\n -9.e\x93")
        elif op == 2:
            del out[at:]
        elif op == 3:
            del out[at:at + rng.randint(1, 64)]
        elif op == 4:
            out[at:at] = rng.choice([rng.randbytes(rng.randint(1, 16)),
                                     rng.choice(NASTY_NUMBERS + NASTY_WORDS).encode("utf-8", "surrogatepass")])
        elif op == 5 and n:
            chunk = out[at:at + rng.randint(1, 256)]
            out[at:at] = chunk * rng.randint(1, 64)
        elif op == 6:
            other = rng.choice(pool)
            out = out[:at] + other[rng.randrange(len(other) + 1):]
        elif op == 7 and n:
            out[at:at + 8] = rng.randbytes(8)
    return bytes(out)


def mutate_text(text: str, rng: random.Random, *, numbers: tuple[str, ...] = NASTY_NUMBERS,
                words: tuple[str, ...] = NASTY_WORDS) -> str:
    """1-3 token-level edits of a text format: a number or word replaced by a nasty one, a line deleted,
    repeated or re-indented, deep nesting inserted."""
    for _ in range(rng.randint(1, 3)):
        tokens = list(_TOKEN.finditer(text))
        op = rng.randrange(10)
        if op <= 5 and tokens:
            tok = rng.choice(tokens)
            is_number = tok.group()[0] in "+-0123456789"
            pick = rng.choice(numbers) if (is_number and op <= 3) or op == 4 else rng.choice(words)
            text = text[:tok.start()] + pick + text[tok.end():]
        elif op == 6:
            lines = text.split("\n")
            i = rng.randrange(len(lines))
            del lines[i]
            text = "\n".join(lines)
        elif op == 7:
            lines = text.split("\n")
            i = rng.randrange(len(lines))
            lines[i:i] = [lines[i]] * rng.randint(1, 3)
            text = "\n".join(lines)
        elif op == 8:
            lines = text.split("\n")
            i = rng.randrange(len(lines))
            lines[i] = rng.choice(["", " ", "  ", "\t", "    "]) + lines[i].lstrip(" ") * rng.randint(0, 1)
            text = "\n".join(lines)
        else:
            at = rng.randrange(len(text) + 1)
            depth = rng.choice([10, 100, 1000, 10_000])
            text = text[:at] + "[" * depth + "]" * rng.choice([depth, 0]) + text[at:]
    return text
