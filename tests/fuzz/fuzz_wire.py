"""Fuzz targets of the runtime's frame decoder (:mod:`bm2cp.runtime.codec`): mutated frames of every message
kind, signed and not, in every value coding. A frame either decodes into a consistent message or raises
:class:`~bm2cp.runtime.codec.MalformedMessage`. And of the receiver's gate with a fleet key
(:class:`~bm2cp.runtime.gate.Gate`): a frame is accepted as a consistent message or dropped, never raised on."""

from __future__ import annotations

import random
import struct
import zlib
from pathlib import Path

import torch

from bm2cp.models.comm.message import Message, pack_bev
from bm2cp.runtime.auth import TAG_BYTES, sign
from bm2cp.runtime.codec import FLAG_SIGNED, HEADER_BYTES, Codec, Decoded, WireHeader
from bm2cp.runtime.gate import Gate
from bm2cp.runtime.values import Float16Values, Float32Values, Int8Values
from fuzz_core import Target, mutate_bytes

_CODEC = Codec()
#: The header's flags byte (magic 4 bytes, version u16, kind u8, then flags): bit 0 says the frame is signed.
_FLAGS_BYTE = 7


def _seed_messages() -> list[Message]:
    g = torch.Generator().manual_seed(0)
    feats = torch.relu(torch.randn(4, 6, 8, generator=g))
    t = torch.eye(4)
    t[:2, 3] = torch.tensor([3.5, -1.25])
    return [
        pack_bev(sender=1, receiver=0, features=feats, mask=(torch.rand(1, 6, 8, generator=g) < 0.3).float(),
                 transform=t),
        pack_bev(sender=1, receiver=0, features=feats, mask=(torch.rand(1, 6, 8, generator=g) < 0.9).float()),
        pack_bev(sender=2, receiver=0, features=feats, mask=None, transform=t),
        Message(sender=1, receiver=0, kind="boxes", values=torch.randn(3, 8, generator=g), transform=t),
        Message(sender=1, receiver=0, kind="points", values=torch.randn(20, 4, generator=g)),
        Message(sender=1, receiver=2, kind="depth", values=torch.tensor([3, 9, 47], dtype=torch.int8),
                indices=torch.tensor([0, 5, 11]), shape=(1, 3, 4)),
        Message(sender=0, receiver=1, kind="request", values=torch.randn(16, generator=g)),
        Message(sender=1, receiver=0, kind="match", values=torch.tensor([0.7])),
    ]


def _seeds() -> list[bytes]:
    out = []
    for i, m in enumerate(_seed_messages()):
        coding = (Float32Values(), Float16Values(), Int8Values())[i % 3]
        codec = Codec(features=coding, geometry=coding)
        out.append(codec.encode(m, WireHeader(timestamp_ns=10**9 * i, grid_id=7), key=b"k" * 32 if i % 2 else None))
    return out


def _check(d: Decoded) -> None:
    m = d.message
    assert m.values.shape[0] == (m.indices.shape[0] if m.indices is not None else m.values.shape[0])
    if m.indices is not None:
        slots = int(torch.tensor(m.shape).prod()) // max(1, int(torch.tensor(m.values.shape[1:]).prod()))
        assert m.indices.numel() == 0 or (0 <= int(m.indices.min()) and int(m.indices.max()) < slots)
    if m.values.is_floating_point():
        assert torch.isfinite(m.values).all()
    assert m.transform.shape == (4, 4) and torch.isfinite(m.transform).all()


def _with_crc(frame: bytes, signed: bool) -> bytes:
    """The frame with its CRC recomputed (as a forger or a buggy sender would), tag bytes kept."""
    body = frame[: len(frame) - 4 - (TAG_BYTES if signed else 0)] if len(frame) > 4 + TAG_BYTES else frame[:-4]
    tail = frame[len(body) + 4:]
    return body + struct.pack("<I", zlib.crc32(body)) + tail


def wire_target(work: Path) -> Target:
    def mutate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
        out = mutate_bytes(seed, rng, pool)
        # Half the inputs get a valid CRC, so the decoder's own checks (lengths, kinds, shapes, indices,
        # values) are reached, not only the checksum.
        if rng.random() >= 0.5:
            return out
        return _with_crc(out, signed=bool(len(out) > _FLAGS_BYTE and out[_FLAGS_BYTE] & FLAG_SIGNED))

    return Target(name="wire-frame", seeds=_seeds(), mutate=mutate, parse=_CODEC.decode, check=_check)


# -- the receiver's gate with a fleet key (issue 30) --------------------------------------------------------
GATE_KEY = b"fleet-key-for-fuzzing-0123456789"
_DIM_EDGES = (0, 1, 2, 255, 2**15, 2**16, 2**31 - 1, 2**31, 2**32 - 1)


def _gate_seeds() -> list[bytes]:
    return [_CODEC.encode(m, WireHeader(timestamp_ns=10**9 * i, grid_id=7), key=GATE_KEY)
            for i, m in enumerate(_seed_messages())]


def _gate_mutate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    """A signed seed mutated (bytes, or its dimension words set to overflowing values), its CRC recomputed and
    then signed with the fleet key, with another key, or not at all: so both the refusal before the tag and
    the decoder behind a valid tag are reached."""
    out = bytearray(mutate_bytes(seed, rng, pool) if rng.random() < 0.5 else seed)
    if len(out) >= HEADER_BYTES and rng.random() < 0.3:
        # no body at all: dimensions whose product is 0, or wraps to 0 in 64 bits, declared with 0 value bytes
        nd_shape, nd_values = rng.randint(0, 3), rng.randint(1, 5)
        out[10], out[11] = nd_shape, nd_values
        struct.pack_into("<III", out, HEADER_BYTES - 12, 0, 0, 0)
        dims = [rng.choice(_DIM_EDGES) for _ in range(nd_shape + nd_values)]
        if rng.random() < 0.5:
            dims[rng.randrange(len(dims))] = 0
        out = out[:HEADER_BYTES] + struct.pack(f"<{len(dims)}I", *dims) + bytes(4 + TAG_BYTES)
    elif len(out) >= HEADER_BYTES and rng.random() < 0.7:
        for i in range(min(out[10] + out[11], (len(out) - HEADER_BYTES) // 4)):
            if rng.random() < 0.6:
                struct.pack_into("<I", out, HEADER_BYTES + 4 * i, rng.choice(_DIM_EDGES))
    core = bytes(out[: max(0, len(out) - 4 - TAG_BYTES)])
    how = rng.choice(("key", "other", "none", "keep"))
    if how == "keep" or len(core) < HEADER_BYTES:
        return bytes(out)
    core = core[:7] + bytes([core[7] & ~1 | (how != "none")]) + core[8:]
    core += struct.pack("<I", zlib.crc32(core))
    return core + (sign(GATE_KEY if how == "key" else b"another-key-0123456789abcdef0123", core)
                   if how != "none" else b"")


def _gate_accept(frame: bytes):
    gate = Gate(codec=_CODEC, receiver=0, known_senders=frozenset(range(4)), key=GATE_KEY, grid_id=7)
    return gate.accept(frame, now_ns=4 * 10**9)


def gate_target(work: Path) -> Target:
    """``Gate.accept`` with a fleet key: it returns a checked message or None (a counted drop), never raises."""
    return Target(name="gate-frame", seeds=_gate_seeds(), mutate=_gate_mutate, parse=_gate_accept,
                  check=lambda d: None if d is None else _check(d))
