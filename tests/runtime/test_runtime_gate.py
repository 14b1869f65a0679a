"""The receiver's gate: forged, replayed, stale, foreign-grid and malformed frames are dropped and counted."""

from __future__ import annotations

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
    assert gate.accept(_frame(codec, ts=600)[:-3], now_ns=650) is None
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
    assert dict(gate.dropped) == {"replay": 1, "bad_tag": 2, "unsigned": 1, "unknown_sender": 1, "grid": 1,
                                  "malformed": 1, "stale": 1}
