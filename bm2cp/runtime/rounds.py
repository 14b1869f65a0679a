"""One round of one frame between agent processes: send a participant's messages over its emulated links,
and accept what arrived at a receiver (the same codec, link and gate rules as :class:`bm2cp.runtime.wire.Wire`).

Clock: seconds on the fleet's common clock. A frame's sensor time is ``sensor_s``; a message leaves at
``leave_s`` and its link gives its arrival (or its loss); it counts when it arrives within ``deadline_s`` of
``sensor_s`` and passes the receiver's gate. Lost messages never reach the receiver's socket: the sender
counts them, as the radio would never deliver them.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import Callable

from bm2cp.models.comm.message import Message
from bm2cp.runtime.codec import Codec, WireHeader
from bm2cp.runtime.gate import Gate
from bm2cp.runtime.link import Link
from bm2cp.runtime.peer import Collected, Peer, clock_time, envelope_problem


@dataclass
class Sent:
    """A sender's counts for one round (they travel in its ``done`` envelope)."""

    messages: int = 0
    lost: int = 0
    bytes_on_wire: int = 0
    elements: int = 0
    evaluator_bytes: int = 0
    lost_to: list[int] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"messages": self.messages, "lost": self.lost, "bytes": self.bytes_on_wire, "elements": self.elements,
                "evaluator_bytes": self.evaluator_bytes, "lost_to": self.lost_to}


def send_round(peer: Peer, messages: list[Message], *, codec: Codec, key: bytes | None,
               link: Callable[[int], Link], frame: int, round: int, sensor_s: float, leave_s: float,
               grid_id: int, live: set[int], extra: dict | None = None) -> Sent:
    """Encode, sign and send ``messages`` (senders = ``peer.row``) to their receivers among ``live``, then
    say done to every live participant (with the counts and ``extra``); returns the counts. ``elements`` /
    ``evaluator_bytes`` are the evaluator's counts of the same messages (lost ones included, as sent)."""
    out = Sent()
    stamp = int(round_ns(sensor_s))
    for m in messages:
        if m.receiver not in live or m.receiver == peer.row:
            continue
        data = codec.encode(m, WireHeader(timestamp_ns=stamp, grid_id=grid_id), key=key)
        out.messages += 1
        out.bytes_on_wire += len(data)
        out.elements += m.num_elements
        out.evaluator_bytes += m.num_bytes
        delivery = link(m.receiver).send(len(data), at_s=leave_s)
        if delivery.arrival_s is None:
            out.lost += 1
            out.lost_to.append(m.receiver)
            continue
        peer.send(m.receiver, {"type": "data", "frame": frame, "round": round, "from": peer.row,
                               "arrival_s": delivery.arrival_s}, data)
    for row in live - {peer.row}:
        peer.send(row, {"type": "done", "frame": frame, "round": round, "from": peer.row, **out.to_dict(),
                        **(extra or {})})
    return out


def round_ns(seconds: float) -> int:
    return int(round(seconds * 1e9))


@dataclass
class Accepted:
    """What one receiver used from one round."""

    messages: list[Message] = field(default_factory=list)
    outcomes: Counter = field(default_factory=Counter)
    failed: set[int] = field(default_factory=set)
    arrivals_s: list[float] = field(default_factory=list)
    last_used_s: float = 0.0


def accept_round(got: Collected, *, gate: Gate, sensor_s: float, deadline_s: float) -> Accepted:
    """Gate and decode the data of ``got`` addressed to ``gate.receiver``; count lost (from the senders'
    done counts), late, gate drops and ``missing`` senders (no done: dead or stalled).

    A data envelope whose arrival time :func:`bm2cp.runtime.peer.clock_time` refuses (NaN, infinite or
    far off: :class:`~bm2cp.runtime.peer.Peer` never delivers one, a caller building ``got`` itself might) or
    precedes the sensor time, or whose sender is not an integer, is counted ``bad_envelope`` and its frame
    dropped; a done envelope that :func:`~bm2cp.runtime.peer.envelope_problem` refuses counts no losses.
    Nothing in ``got`` is raised on.
    """
    out = Accepted()
    for env in got.data:
        sender_field = env.head.get("from")
        if not clock_time(env.head.get("arrival_s")) or isinstance(sender_field, bool) \
                or not isinstance(sender_field, int):
            out.outcomes["bad_envelope"] += 1
            if isinstance(sender_field, int):
                out.failed.add(sender_field)
            continue
        arrival = float(env.head["arrival_s"])
        sender = int(env.head["from"])
        if arrival < sensor_s:  # delivered before the frame it was computed from was taken
            out.outcomes["bad_envelope"] += 1
            out.failed.add(sender)
            continue
        out.arrivals_s.append(arrival - sensor_s)
        if arrival - sensor_s > deadline_s:
            out.outcomes["late"] += 1
            out.failed.add(sender)
            continue
        decoded = gate.accept(env.payload, now_ns=round_ns(arrival))
        if decoded is None:
            out.outcomes[gate.last_drop] += 1
            out.failed.add(sender)
            continue
        if decoded.message.sender != sender:  # a frame whose header names another sender than its socket
            out.outcomes["wrong_sender"] += 1
            out.failed.add(sender)
            continue
        out.outcomes["delivered"] += 1
        out.messages.append(decoded.message)
        out.last_used_s = max(out.last_used_s, arrival - sensor_s)
    for sender, done in got.done.items():
        lost_to = done.get("lost_to", []) if envelope_problem(done) is None else []
        lost = sum(1 for r in lost_to if r == gate.receiver)
        if lost:
            out.outcomes["lost"] += lost
            out.failed.add(sender)
    for sender in got.silent:
        out.outcomes["missing"] += 1
        out.failed.add(sender)
    return out
