"""One frame's messages through the wire: encode, send over each link, gate and decode at the receiver.

Time is the sender's clock in seconds from the frame's sensor time: every message leaves at
``compute_s`` (the time the agents took to compute it) and counts when it arrives within ``deadline_s``. A
message that is lost, arrives late or is dropped by the receiver's gate is never waited for.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Callable

from bm2cp.models.comm.message import Message
from bm2cp.runtime.codec import Codec, WireHeader
from bm2cp.runtime.gate import Gate
from bm2cp.runtime.link import Link


@dataclass
class Carried:
    """What one frame's messages did on the wire.

    Attributes:
        delivered: the decoded messages that arrived in time and passed the gate, in sending order.
        failed_senders: per receiver, the senders of at least one message that did not make it.
        bytes_on_wire: bytes of every frame sent (headers, indices, values, CRC and tags).
        arrivals_s: arrival time of each message that arrived (late ones included), from the sensor time.
        in_time: per entry of ``arrivals_s``, whether it was within the deadline and passed the gate.
        outcomes: counts of ``delivered`` / ``lost`` / ``late`` and of each gate reason.
    """

    delivered: list[Message] = field(default_factory=list)
    failed_senders: dict[int, set[int]] = field(default_factory=dict)
    bytes_on_wire: int = 0
    arrivals_s: list[float] = field(default_factory=list)
    in_time: list[bool] = field(default_factory=list)
    outcomes: Counter = field(default_factory=Counter)


@dataclass
class Wire:
    """The links and gates of one sample's agents.

    Args:
        codec: how messages are encoded.
        link: ``(sender, receiver) -> Link`` (each directed link keeps its own queue and random state).
        gate: ``receiver -> Gate``.
        key: fleet key the senders sign with (None: unsigned).
        deadline_s: a message counts when it arrives within this time of its frame's sensor time.
    """

    codec: Codec
    link: Callable[[int, int], Link]
    gate: Callable[[int], Gate]
    key: bytes | None = None
    deadline_s: float = 0.1

    def carry(self, messages: list[Message], *, frame_s: float, compute_s: float, grid_id: int) -> Carried:
        """Send ``messages`` of the frame taken at ``frame_s`` (seconds on a common clock)."""
        out = Carried()
        stamp = int(round(frame_s * 1e9))
        for m in messages:
            frame = self.codec.encode(m, WireHeader(timestamp_ns=stamp, grid_id=grid_id), key=self.key)
            out.bytes_on_wire += len(frame)
            delivery = self.link(m.sender, m.receiver).send(len(frame), at_s=frame_s + compute_s)
            if delivery.arrival_s is None:
                self._fail(out, m, "lost")
                continue
            out.arrivals_s.append(delivery.arrival_s - frame_s)
            out.in_time.append(False)
            if delivery.arrival_s - frame_s > self.deadline_s:
                self._fail(out, m, "late")
                continue
            gate = self.gate(m.receiver)
            decoded = gate.accept(frame, now_ns=int(round(delivery.arrival_s * 1e9)))
            if decoded is None:
                self._fail(out, m, gate.last_drop)
                continue
            out.outcomes["delivered"] += 1
            out.in_time[-1] = True
            out.delivered.append(decoded.message)
        return out

    @staticmethod
    def _fail(out: Carried, m: Message, reason: str) -> None:
        out.outcomes[reason] += 1
        out.failed_senders.setdefault(m.receiver, set()).add(m.sender)
