"""The receiver's gate: every arriving frame is decoded, authenticated and checked before the ego uses it;
what fails is dropped and counted by reason, and the ego keeps running.

Reasons: ``malformed`` (not a valid frame: truncated, bad CRC, inconsistent lengths), ``version``,
``unsigned`` / ``bad_tag`` (a fleet key is set and the tag is missing or wrong), ``unknown_sender``,
``replay`` (a timestamp not newer than the last one accepted from that sender for that kind and receiver),
``stale`` (older than ``max_age_ns`` before the receiver's clock), ``wrong_receiver``, ``grid`` (BEV cells on
another grid or of another shape).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from bm2cp.runtime.auth import TAG_BYTES, verify
from bm2cp.runtime.codec import Codec, Decoded, MalformedMessage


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
        max_age_ns: frames older than this before ``now_ns`` are stale.
    """

    codec: Codec
    receiver: int
    known_senders: frozenset[int]
    key: bytes | None = None
    grid_id: int | None = None
    bev_shape: tuple[int, int, int] | None = None
    max_age_ns: int = 1_000_000_000
    dropped: Counter = field(default_factory=Counter)
    accepted: int = 0
    last_drop: str = ""
    _last: dict[tuple[int, str, int], int] = field(default_factory=dict)

    def accept(self, frame: bytes, *, now_ns: int) -> Decoded | None:
        """The decoded frame, or None (the reason is counted in ``dropped``)."""
        try:
            decoded = self.codec.decode(frame)
        except MalformedMessage as exc:
            return self._drop(exc.reason)
        if self.key is not None:
            if not decoded.signed:
                return self._drop("unsigned")
            if not verify(self.key, frame[:-TAG_BYTES], frame[-TAG_BYTES:]):
                return self._drop("bad_tag")
        msg, head = decoded.message, decoded.header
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
