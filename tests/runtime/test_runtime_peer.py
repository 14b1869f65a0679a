"""ZeroMQ endpoints on loopback (runtime/peer.py): envelopes, rounds kept for later, malformed input counted."""

from __future__ import annotations

import pytest
import zmq

from bm2cp.runtime.peer import Peer


@pytest.fixture
def pair():
    a, b = Peer(row=0), Peer(row=1)
    a.connect(1, b.address)
    b.connect(0, a.address)
    yield a, b
    a.close()
    b.close()


def test_a_round_is_collected_until_every_sender_is_done_and_later_rounds_wait(pair):
    a, b = pair
    b.send(0, {"type": "data", "frame": 0, "round": 2, "from": 1, "arrival_s": 0.01}, b"later")
    b.send(0, {"type": "data", "frame": 0, "round": 1, "from": 1, "arrival_s": 0.02}, b"x" * 10)
    b.send(0, {"type": "done", "frame": 0, "round": 1, "from": 1, "messages": 1})
    got = a.collect(frame=0, round=1, expected={1}, wait_s=5.0)
    assert [e.payload for e in got.data] == [b"x" * 10] and set(got.done) == {1} and not got.silent
    b.send(0, {"type": "done", "frame": 0, "round": 2, "from": 1})
    got2 = a.collect(frame=0, round=2, expected={1}, wait_s=5.0)
    assert [e.payload for e in got2.data] == [b"later"] and set(got2.done) == {1}


def test_a_silent_or_dead_sender_is_reported_without_waiting_forever(pair):
    a, _ = pair
    got = a.collect(frame=3, round=1, expected={1}, wait_s=0.2)
    assert got.silent == {1} and not got.data
    got = a.collect(frame=3, round=1, expected={1}, wait_s=60.0, alive=lambda r: False)
    assert got.silent == {1}


def test_malformed_envelopes_are_dropped_and_counted(pair):
    a, b = pair
    raw = b.context.socket(zmq.PUSH)
    raw.setsockopt(zmq.LINGER, 0)
    raw.connect(a.address)
    for parts in ([b"not json", b""], [b"[1, 2]", b""], [b'{"type": "data", "frame": "0"}', b""],
                  [b'{"type": "data", "frame": 0, "round": 1, "from": 1}', b""], [b"only one part"],
                  [b"\xff\xfe", b""]):
        raw.send_multipart(parts)
    raw.send_multipart([b'{"type": "done", "frame": 0, "round": 1, "from": 1}', b""])
    got = a.collect(frame=0, round=1, expected={1}, wait_s=5.0)
    raw.close(0)
    assert set(got.done) == {1} and a.malformed == 6


def test_only_loopback_addresses():
    p = Peer(row=0)
    try:
        assert p.address.startswith("tcp://127.0.0.1:")
        with pytest.raises(ValueError, match="loopback"):
            p.connect(1, "tcp://10.0.0.1:5555")
    finally:
        p.close()
