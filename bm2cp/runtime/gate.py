"""The receiver's gate: every arriving frame is authenticated, decoded and checked before the ego uses it;
what fails is dropped and counted by reason, and the ego keeps running.

Order: with a fleet key, only the fixed header (:func:`bm2cp.runtime.codec.read_header`: magic, version, the
signed flag) and the tag are read before the tag is verified; nothing of the body is parsed for a frame that
is not the fleet's. Then the frame is decoded, and every decode error is a counted drop.
:meth:`Gate.accept` never raises on the frame's bytes.

Reasons: ``malformed`` / ``crc`` (not a valid frame: truncated, bad CRC, inconsistent lengths or dimensions),
``version``, ``schema`` (a valid frame whose payload does not fit its kind: boxes that are not (K, 8), points
that are not (N, 4), see :mod:`bm2cp.runtime.schema`), ``unsigned`` / ``bad_tag`` (a fleet key is set and the
tag is missing or wrong; a truncated or otherwise damaged signed frame fails its tag), ``unknown_sender``,
``wrong_receiver``, ``grid`` (BEV cells on another grid or of another shape), ``stale`` (older than
``max_age_ns`` before the receiver's clock), ``future`` (stamped more than ``max_ahead_ns`` after the
receiver's clock), ``replay`` (a timestamp not newer than the last one accepted from that sender for that kind
and receiver).

Timestamp window: a frame is stamped with its sensor time and arrives after it (compute and wire time), and
the ego uses it only when it arrives within the deadline of that sensor time
(:class:`bm2cp.runtime.replay.ChannelSettings`), so a genuine frame's stamp lies in
``[now - deadline, now]`` of a receiver on the same clock. The gate accepts ``[now - max_age_ns,
now + max_ahead_ns]``: the runtime sets ``max_age_ns`` to ten deadlines (late frames are counted ``late``
by the wire before they reach the gate) and ``max_ahead_ns`` to one deadline, a clock offset between agents
as large as the whole latency budget. Only a timestamp inside the window can update the replay memory, so a
frame stamped far ahead (say 2^64 - 1) is refused as ``future`` and cannot make the sender's later genuine
frames look like replays; without a key, a forger can at most hold back one sender's frames of one kind for
``max_ahead_ns``.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from bm2cp.runtime.auth import TAG_BYTES, verify
from bm2cp.runtime.codec import Codec, Decoded, MalformedMessage, read_header
from bm2cp.runtime.schema import payload_problem


def timestamp_window(deadline_s: float) -> dict[str, int]:
    """The gate's ``max_age_ns`` (ten deadlines) and ``max_ahead_ns`` (one deadline) for a receiver whose ego
    uses what arrives within ``deadline_s`` of the sensor time (module docstring)."""
    deadline_ns = int(round(deadline_s * 1e9))
    return {"max_age_ns": 10 * deadline_ns, "max_ahead_ns": deadline_ns}


@dataclass
class Gate:
    """Accepts or drops frames addressed to agent ``receiver``.

    Args:
        codec: the decoder.
        receiver: this agent's id; frames for another receiver are dropped.
        known_senders: the fleet's agent ids.
        key: the fleet key; None accepts unsigned frames (and drops none for their tag).
        grid_id: the receiver's grid id; bev and depth frames must carry it.
        bev_shape: the (C, ny, nx) shape a bev message must scatter into (None: not checked).
        max_age_ns: frames stamped more than this before ``now_ns`` are ``stale``.
        max_ahead_ns: frames stamped more than this after ``now_ns`` are ``future`` (module docstring).
    """

    codec: Codec
    receiver: int
    known_senders: frozenset[int]
    key: bytes | None = None
    grid_id: int | None = None
    bev_shape: tuple[int, int, int] | None = None
    max_age_ns: int = 1_000_000_000
    max_ahead_ns: int = 100_000_000
    dropped: Counter = field(default_factory=Counter)
    accepted: int = 0
    last_drop: str = ""
    _last: dict[tuple[int, str, int], int] = field(default_factory=dict)

    def accept(self, frame: bytes, *, now_ns: int) -> Decoded | None:
        """The decoded frame, or None (the reason is counted in ``dropped``); never raises on ``frame``."""
        try:
            fixed = read_header(frame)
        except MalformedMessage as exc:
            return self._drop(exc.reason)
        if self.key is not None:
            if not fixed.signed:
                return self._drop("unsigned")
            if not verify(self.key, frame[:-TAG_BYTES], frame[-TAG_BYTES:]):
                return self._drop("bad_tag")
        try:
            decoded = self.codec.decode(frame)
        except MalformedMessage as exc:
            return self._drop(exc.reason)
        msg, head = decoded.message, decoded.header
        if payload_problem(msg) is not None:
            return self._drop("schema")
        if msg.sender not in self.known_senders:
            return self._drop("unknown_sender")
        if msg.receiver != self.receiver:
            return self._drop("wrong_receiver")
        if msg.kind in ("bev", "depth") and self.grid_id is not None and head.grid_id != self.grid_id:
            return self._drop("grid")
        if msg.kind == "bev" and self.bev_shape is not None and tuple(msg.shape or msg.values.shape) != self.bev_shape:
            return self._drop("grid")
        if head.timestamp_ns < now_ns - self.max_age_ns:
            return self._drop("stale")
        if head.timestamp_ns > now_ns + self.max_ahead_ns:
            return self._drop("future")
        key = (msg.sender, msg.kind, msg.receiver)
        if key in self._last and head.timestamp_ns <= self._last[key]:
            return self._drop("replay")
        self._last[key] = head.timestamp_ns
        self.accepted += 1
        return decoded

    def _drop(self, reason: str) -> None:
        self.dropped[reason] += 1
        self.last_drop = reason
        return None
