"""The receiver's gate: forged, replayed, stale, future, foreign-grid and malformed frames are dropped and counted;
with a fleet key the tag is verified before anything of the body is parsed (issue 30)."""

from __future__ import annotations

import pytest
import torch

from bm2cp.models.comm.message import pack_bev
from bm2cp.runtime.codec import Codec, WireHeader
from bm2cp.runtime.gate import Gate

KEY = b"fleet-key-0123456789abcdef"


def _frame(codec: Codec, *, sender: int = 1, ts: int = 100, key: bytes | None = KEY, grid: int = 7) -> bytes:
    msg = pack_bev(sender=sender, receiver=0, features=torch.ones(4, 3, 5), mask=torch.eye(3, 5)[None])
    return codec.encode(msg, WireHeader(timestamp_ns=ts, grid_id=grid), key=key)


def _gate(codec: Codec) -> Gate:
    return Gate(codec=codec, receiver=0, known_senders=frozenset({1, 2}), key=KEY, grid_id=7, bev_shape=(4, 3, 5))


def test_gate_accepts_signed_frames_and_drops_each_bad_kind() -> None:
    codec = Codec()
    gate = _gate(codec)
    assert gate.accept(_frame(codec, ts=100), now_ns=150) is not None
    assert gate.accept(_frame(codec, ts=100), now_ns=150) is None  # the same frame again
    assert gate.accept(_frame(codec, ts=200, key=b"another fleet"), now_ns=250) is None
    assert gate.accept(_frame(codec, ts=300, key=None), now_ns=350) is None
    assert gate.accept(_frame(codec, sender=9, ts=400), now_ns=450) is None
    assert gate.accept(_frame(codec, ts=500, grid=8), now_ns=550) is None
    assert gate.accept(_frame(codec, ts=600)[:-3], now_ns=650) is None  # cut short: its tag no longer matches
    assert gate.accept(_frame(codec, ts=10), now_ns=10 + gate.max_age_ns + 1) is None
    forged = bytearray(_frame(codec, ts=700))
    forged[30] ^= 1  # the sender's id field changed after signing: the CRC is recomputed by the forger
    import struct
    import zlib

    body = bytes(forged[:-36])
    forged = body + struct.pack("<I", zlib.crc32(body)) + bytes(forged[-32:])
    assert gate.accept(forged, now_ns=750) is None
    assert gate.accept(_frame(codec, ts=800), now_ns=850) is not None
    assert gate.accepted == 2
    assert dict(gate.dropped) == {"replay": 1, "bad_tag": 3, "unsigned": 1, "unknown_sender": 1, "grid": 1,
                                  "stale": 1}


# -- verify before decode (issue 30) ------------------------------------------------------------------------
def _hostile(dims: tuple[int, ...], *, kind: str = "points", nd_shape: int = 0, index_code: int = 0,
             key: bytes | None = None, ts: int = 100) -> bytes:
    """A frame with a valid CRC (and a valid tag under ``key``) whose header declares ``dims``, no body bytes:
    160 bytes unsigned for four dimensions."""
    import struct
    import zlib

    import numpy as np

    from bm2cp.runtime.auth import sign
    from bm2cp.runtime.codec import _HEADER, KIND_CODES, MAGIC, VERSION

    pose = np.eye(4)[:3].reshape(-1).tolist()
    head = _HEADER.pack(MAGIC, VERSION, KIND_CODES[kind], 1 if key else 0, 0, index_code, nd_shape,
                        len(dims) - nd_shape, 1, 0, ts, 7, *pose, 0, 0, 0)
    frame = head + struct.pack(f"<{len(dims)}I", *dims)
    frame += struct.pack("<I", zlib.crc32(frame))
    return frame + sign(key, frame) if key else frame


class _CountingCodec(Codec):
    """A codec that records every call of its (body) decoder."""

    calls: list = []

    def decode(self, frame: bytes):
        type(self).calls.append(len(frame))
        return super().decode(frame)


OVERFLOWING = [(2**32 - 1,) * 4, (2**16,) * 4, (2**32 - 1, 2**32 - 1, 0, 0), (2**31, 2**31, 4)]


@pytest.mark.parametrize("dims", OVERFLOWING)
def test_unsigned_overflowing_frame_is_dropped_unparsed_by_a_keyed_gate(dims) -> None:
    frame = _hostile(dims)
    if len(dims) == 4:
        assert len(frame) == 160
    _CountingCodec.calls = []
    gate = Gate(codec=_CountingCodec(), receiver=0, known_senders=frozenset({1}), key=KEY, grid_id=7)
    assert gate.accept(frame, now_ns=150) is None
    assert dict(gate.dropped) == {"unsigned": 1} and _CountingCodec.calls == []


def test_flipped_tag_is_dropped_before_the_body_is_parsed() -> None:
    codec = _CountingCodec()
    _CountingCodec.calls = []
    gate = _gate(codec)
    frame = bytearray(_frame(codec, ts=100))
    frame[-1] ^= 0x01
    assert gate.accept(bytes(frame), now_ns=150) is None
    assert gate.accept(_hostile((2**32 - 1,) * 4, key=b"not the fleet key, 32 bytes long"), now_ns=150) is None
    assert dict(gate.dropped) == {"bad_tag": 2} and _CountingCodec.calls == []
    assert gate.accept(_frame(codec, ts=100), now_ns=150) is not None and len(_CountingCodec.calls) == 1


@pytest.mark.parametrize("dims", OVERFLOWING)
@pytest.mark.parametrize("key", [None, KEY], ids=["no-key", "key"])
def test_decode_errors_after_verification_are_counted_drops(dims, key) -> None:
    gate = Gate(codec=Codec(), receiver=0, known_senders=frozenset({1}), key=key, grid_id=7)
    # signed with the fleet key where the gate has one: the tag passes and the body's dimensions are refused
    assert gate.accept(_hostile(dims, key=key), now_ns=150) is None
    assert dict(gate.dropped) == {"malformed": 1}


def test_huge_dense_shape_of_a_sparse_frame_is_a_drop() -> None:
    gate = Gate(codec=Codec(), receiver=0, known_senders=frozenset({1}), key=KEY, grid_id=7)
    frame = _hostile((2**32 - 1, 2**32 - 1, 2**32 - 1, 0, 4), kind="bev", nd_shape=3, index_code=1, key=KEY)
    assert gate.accept(frame, now_ns=150) is None and dict(gate.dropped) == {"malformed": 1}


def test_random_headers_never_raise_out_of_the_gate() -> None:
    import random

    rng = random.Random(30)
    edges = [0, 1, 2, 3, 255, 2**15, 2**16, 2**31 - 1, 2**31, 2**32 - 1]
    for key in (None, KEY):
        gate = Gate(codec=Codec(), receiver=0, known_senders=frozenset({1}), key=key, grid_id=7)
        for _ in range(300):
            n = rng.randint(1, 8)
            dims = tuple(rng.choice(edges) for _ in range(n))
            frame = _hostile(dims, kind=rng.choice(["bev", "points", "boxes", "depth"]), nd_shape=rng.randint(0, n),
                             index_code=rng.randint(0, 2), key=key)
            decoded = gate.accept(frame, now_ns=150)  # a frame of no body bytes may be a valid empty message
            assert decoded is None or decoded.message.values.numel() == 0
        assert gate.accepted + sum(gate.dropped.values()) == 300 and gate.dropped["malformed"] > 250


def test_a_hostile_frame_in_a_round_is_counted_not_raised() -> None:
    from bm2cp.runtime.peer import Collected, Envelope
    from bm2cp.runtime.rounds import accept_round

    gate = Gate(codec=Codec(), receiver=0, known_senders=frozenset({1}), key=KEY, grid_id=7)
    got = Collected(data=[Envelope(head={"type": "data", "from": 1, "arrival_s": 0.01}, payload=p)
                          for p in (_hostile((2**16,) * 4), _hostile((2**16,) * 4, key=KEY))])
    out = accept_round(got, gate=gate, sensor_s=0.0, deadline_s=0.1)
    assert out.messages == [] and dict(out.outcomes) == {"unsigned": 1, "malformed": 1} and out.failed == {1}


# -- the timestamp window (issue 30) ------------------------------------------------------------------------
def test_a_frame_stamped_far_ahead_never_moves_the_replay_window() -> None:
    codec = Codec()
    gate = Gate(codec=codec, receiver=0, known_senders=frozenset({1, 2}), grid_id=7)  # no key
    assert gate.accept(_frame(codec, ts=1_000, key=None), now_ns=1_050) is not None
    assert gate.accept(_frame(codec, ts=2**64 - 1, key=None), now_ns=2_050) is None
    assert gate.last_drop == "future"
    assert gate.accept(_frame(codec, ts=2_000, key=None), now_ns=2_050) is not None  # the genuine next frame
    assert gate.accept(_frame(codec, ts=2_000 + gate.max_ahead_ns + 1, key=None), now_ns=2_000) is None
    assert gate.accept(_frame(codec, ts=2_000 + gate.max_ahead_ns, key=None), now_ns=2_000) is not None  # edge
    assert dict(gate.dropped) == {"future": 2} and gate.accepted == 3


def test_stale_frames_do_not_move_the_window_and_the_runtime_sets_it_from_the_deadline() -> None:
    from bm2cp.runtime.gate import timestamp_window

    codec = Codec()
    gate = Gate(codec=codec, receiver=0, known_senders=frozenset({1}), grid_id=7, **timestamp_window(0.05))
    assert (gate.max_age_ns, gate.max_ahead_ns) == (500_000_000, 50_000_000)
    now = 10**12
    assert gate.accept(_frame(codec, ts=now - gate.max_age_ns - 1, key=None), now_ns=now) is None
    assert gate.accept(_frame(codec, ts=now - gate.max_age_ns, key=None), now_ns=now) is not None
    assert dict(gate.dropped) == {"stale": 1}
