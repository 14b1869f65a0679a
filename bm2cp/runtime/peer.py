"""One participant's ZeroMQ endpoints: an inbox (PULL, bound to a loopback port) and one outbox (PUSH) per
other participant.

Every ZeroMQ message is two frames: a JSON envelope and a payload (a codec frame, or empty for control).
Envelopes: ``{"type": "data", "frame": F, "round": R, "from": ROW, "arrival_s": T}`` carries one encoded model
message whose emulated arrival time (sender's link, :class:`bm2cp.runtime.link.Link`) is ``T``;
``{"type": "done", "frame": F, "round": R, "from": ROW, ...}`` says that ``ROW`` sent everything of that round
(with its counts); ``hello`` / ``peers`` / ``tick`` / ``stop`` drive the fleet (:mod:`bm2cp.runtime.fleet`).
An envelope that is not such a JSON object is dropped and counted, never unpickled or evaluated; so is one
whose fields do not fit :func:`envelope_problem` (an arrival time that is NaN, infinite or beyond
:data:`MAX_CLOCK_S`, counts that are not non-negative integers), so that no receiver does arithmetic on them.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field
from typing import Callable

import zmq

LOOPBACK = "tcp://127.0.0.1"
_MAX_ENVELOPE = 1 << 16
#: Largest time (seconds on the fleet's clock, which starts at 0 with each replay) an envelope may carry:
#: 10^9 s is over 30 years, far beyond any replay, and its nanoseconds (10^18) still fit int64.
MAX_CLOCK_S = 1e9
_COUNTS = ("messages", "lost", "bytes", "elements", "evaluator_bytes")


@dataclass
class Envelope:
    head: dict
    payload: bytes


@dataclass
class Collected:
    """What :meth:`Peer.collect` got for one round: data envelopes, the ``done`` envelopes by sender, and the
    senders that never said done (dead or too slow: ``wait_s`` passed)."""

    data: list[Envelope] = field(default_factory=list)
    done: dict[int, dict] = field(default_factory=dict)
    silent: set[int] = field(default_factory=set)


class Peer:
    """Endpoints of participant ``row`` (0: the ego)."""

    def __init__(self, *, row: int, context: zmq.Context | None = None) -> None:
        self.row = row
        self.context = context or zmq.Context.instance()
        self.inbox = self.context.socket(zmq.PULL)
        self.inbox.setsockopt(zmq.LINGER, 0)
        port = self.inbox.bind_to_random_port(LOOPBACK)
        self.address = f"{LOOPBACK}:{port}"
        self.outboxes: dict[int, zmq.Socket] = {}
        self.pending: list[Envelope] = []
        self.malformed = 0

    def connect(self, row: int, address: str) -> None:
        if not address.startswith(LOOPBACK + ":"):
            raise ValueError(f"peer {row}: {address!r} is not a loopback address")
        sock = self.context.socket(zmq.PUSH)
        sock.setsockopt(zmq.LINGER, 0)
        sock.setsockopt(zmq.SNDHWM, 10_000)
        sock.connect(address)
        self.outboxes[row] = sock

    def send(self, row: int, head: dict, payload: bytes = b"") -> bool:
        """Queue an envelope for ``row``; False when its queue is full (a peer that stopped reading)."""
        try:
            self.outboxes[row].send_multipart([json.dumps(head).encode(), payload], flags=zmq.NOBLOCK)
            return True
        except zmq.Again:
            return False

    def receive(self, timeout_s: float) -> Envelope | None:
        """The next well-formed envelope within ``timeout_s`` (malformed ones are counted and skipped)."""
        end = time.monotonic() + max(0.0, timeout_s)
        while True:
            left_ms = max(0, int((end - time.monotonic()) * 1e3))
            if not self.inbox.poll(left_ms):
                return None
            parts = self.inbox.recv_multipart()
            env = _parse(parts)
            if env is not None:
                return env
            self.malformed += 1
            if time.monotonic() >= end:
                return None

    def collect(self, *, frame: int, round: int, expected: set[int], wait_s: float,
                alive: Callable[[int], bool] = lambda row: True) -> Collected:
        """Everything of ``(frame, round)`` until every ``expected`` sender said done, a sender is no longer
        ``alive``, or ``wait_s`` passed; envelopes of later rounds are kept for their own call."""
        out = Collected()
        keep: list[Envelope] = []
        for env in self.pending:
            (self._file(out, env, expected) if _matches(env, frame, round) else keep.append(env))
        self.pending = keep
        end = time.monotonic() + wait_s
        while True:
            waiting = {r for r in expected if r not in out.done and alive(r)}
            if not waiting or time.monotonic() >= end:
                break
            env = self.receive(min(0.05, max(0.0, end - time.monotonic())))
            if env is None:
                continue
            if _matches(env, frame, round):
                self._file(out, env, expected)
            elif int(env.head.get("frame", -1)) >= frame:
                self.pending.append(env)  # a later round or frame; older ones are stale and dropped
        out.silent = {r for r in expected if r not in out.done}
        return out

    @staticmethod
    def _file(out: Collected, env: Envelope, expected: set[int]) -> None:
        sender = env.head["from"]
        if sender not in expected:
            return
        if env.head["type"] == "done":
            out.done[sender] = env.head
        elif env.head["type"] == "data":
            out.data.append(env)

    def close(self) -> None:
        for sock in self.outboxes.values():
            sock.close(0)
        self.inbox.close(0)


def _matches(env: Envelope, frame: int, round: int) -> bool:
    return env.head.get("type") in ("data", "done") and env.head.get("frame") == frame and env.head.get("round") == round


def _parse(parts: list[bytes]) -> Envelope | None:
    if len(parts) != 2 or len(parts[0]) > _MAX_ENVELOPE:
        return None
    try:
        head = json.loads(parts[0].decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        return None
    if envelope_problem(head) is not None:
        return None
    return Envelope(head=head, payload=parts[1])


def _is_int(value: object) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _is_count(value: object) -> bool:
    return _is_int(value) and 0 <= value < 2**63  # type: ignore[operator]


def clock_time(value: object) -> bool:
    """True when ``value`` is a real number (not a bool) within +-:data:`MAX_CLOCK_S`: finite, and its
    nanoseconds fit int64."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    if isinstance(value, int):
        return abs(value) <= MAX_CLOCK_S
    return math.isfinite(value) and abs(value) <= MAX_CLOCK_S


def envelope_problem(head: object) -> str | None:
    """None when ``head`` is an envelope this module's receivers can use, else what is wrong with it: a JSON
    object with a string ``type``; integer ``frame`` / ``round`` / ``from`` where present (all three on
    ``data`` and ``done``); on ``data`` an ``arrival_s`` that :func:`clock_time` accepts; on ``done``, where
    present, non-negative integer counts (``messages``, ``lost``, ``bytes``, ``elements``,
    ``evaluator_bytes``), ``lost_to`` a list of integers and ``depth_outcomes`` a mapping of names to
    non-negative integers."""
    if not isinstance(head, dict) or not isinstance(head.get("type"), str):
        return "not an object with a string 'type'"
    for key in ("frame", "round", "from"):
        if key in head and not _is_int(head[key]):
            return f"'{key}' is not an integer"
    if head["type"] in ("data", "done") and not all(k in head for k in ("frame", "round", "from")):
        return "a data or done envelope without 'frame', 'round' and 'from'"
    if head["type"] == "data" and not clock_time(head.get("arrival_s")):
        return f"'arrival_s' is not a time within +-{MAX_CLOCK_S:g} s"
    if head["type"] == "done":
        for key in _COUNTS:
            if key in head and not _is_count(head[key]):
                return f"'{key}' is not a non-negative integer"
        lost_to = head.get("lost_to", [])
        if not isinstance(lost_to, list) or not all(_is_int(r) for r in lost_to):
            return "'lost_to' is not a list of integers"
        outcomes = head.get("depth_outcomes", {})
        if not isinstance(outcomes, dict) or not all(_is_count(v) for v in outcomes.values()):
            return "'depth_outcomes' is not a mapping of counts"
    return None
