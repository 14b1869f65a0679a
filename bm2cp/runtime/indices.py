"""Sparse-cell index coding on the wire: zigzag-varint deltas or a bitmap, whichever is smaller.

Both are lossless. A bitmap costs ``ceil(slots / 8)`` bytes whatever the number of cells, so it wins for dense
selections; delta varints (LEB128, as in Protocol Buffers' varint encoding) cost 1-3 bytes per cell on a lite
or full BEV grid and win for sparse ones. A bitmap can only carry strictly increasing indices (the order
:func:`bm2cp.models.comm.message.pack_bev` produces); deltas carry any order.
"""

from __future__ import annotations

import enum

import numpy as np

from bm2cp.errors import BM2CPError


class IndexDecodeError(BM2CPError):
    """An index block is malformed (truncated varint, out-of-range index, wrong count)."""


class IndexCoding(enum.IntEnum):
    NONE = 0
    DELTA = 1
    BITMAP = 2


_MAX_VARINT_BYTES = 10  # a uint64 in 7-bit groups
_VARINT_LIMITS = np.array([1 << (7 * k) for k in range(1, _MAX_VARINT_BYTES)], dtype=np.uint64)


def encode_varints(values: np.ndarray) -> bytes:
    """(N,) uint64 -> LEB128 bytes (7 bits per byte, high bit set on every byte but a value's last)."""
    v = np.asarray(values, dtype=np.uint64)
    if v.size == 0:
        return b""
    nbytes = 1 + (v[:, None] >= _VARINT_LIMITS[None, :]).sum(axis=1)
    k = np.arange(_MAX_VARINT_BYTES, dtype=np.uint64)
    groups = (v[:, None] >> (np.uint64(7) * k[None, :])) & np.uint64(0x7F)
    more = k[None, :].astype(np.int64) < (nbytes[:, None] - 1)
    groups = groups | np.where(more, np.uint64(0x80), np.uint64(0))
    keep = k[None, :].astype(np.int64) < nbytes[:, None]
    return groups[keep].astype(np.uint8).tobytes()


def decode_varints(data: bytes, count: int) -> np.ndarray:
    """LEB128 bytes -> (count,) uint64; the bytes must hold exactly ``count`` complete values."""
    b = np.frombuffer(data, dtype=np.uint8)
    if count == 0:
        if b.size:
            raise IndexDecodeError(f"{b.size} index bytes for 0 indices")
        return np.zeros(0, dtype=np.uint64)
    last = (b & 0x80) == 0
    if b.size == 0 or not last[-1]:
        raise IndexDecodeError("truncated varint at the end of the index block")
    if int(last.sum()) != count:
        raise IndexDecodeError(f"index block holds {int(last.sum())} varints, the header says {count}")
    ends = np.flatnonzero(last)
    starts = np.concatenate([[0], ends[:-1] + 1])
    lengths = ends - starts + 1
    if int(lengths.max()) > _MAX_VARINT_BYTES:
        raise IndexDecodeError("varint longer than 10 bytes")
    group = np.repeat(np.arange(count), lengths)
    pos = np.arange(b.size) - starts[group]
    parts = (b & 0x7F).astype(np.uint64) << (np.uint64(7) * pos.astype(np.uint64))
    return np.add.reduceat(parts, starts)


def _zigzag(d: np.ndarray) -> np.ndarray:
    return ((d << 1) ^ (d >> 63)).astype(np.uint64)


def _unzigzag(z: np.ndarray) -> np.ndarray:
    return (z >> np.uint64(1)).astype(np.int64) ^ -(z & np.uint64(1)).astype(np.int64)


def encode_indices(indices: np.ndarray, *, slots: int) -> tuple[IndexCoding, bytes]:
    """(K,) int64 indices in ``[0, slots)`` -> the smaller of delta and (if strictly increasing) bitmap coding."""
    idx = np.asarray(indices, dtype=np.int64)
    deltas = np.diff(idx, prepend=np.int64(0))
    delta = encode_varints(_zigzag(deltas))
    increasing = idx.size == 0 or (bool(np.all(deltas[1:] > 0)) and idx[0] >= 0)
    if increasing and (slots + 7) // 8 < len(delta):
        mask = np.zeros(slots, dtype=bool)
        mask[idx] = True
        return IndexCoding.BITMAP, np.packbits(mask).tobytes()
    return IndexCoding.DELTA, delta


def decode_indices(coding: IndexCoding, data: bytes, *, count: int, slots: int) -> np.ndarray:
    """Inverse of :func:`encode_indices`: (count,) int64, each checked to lie in ``[0, slots)``."""
    if coding == IndexCoding.BITMAP:
        if len(data) != (slots + 7) // 8:
            raise IndexDecodeError(f"bitmap of {len(data)} bytes for {slots} cells")
        bits = np.unpackbits(np.frombuffer(data, dtype=np.uint8))
        idx = np.flatnonzero(bits[:slots]).astype(np.int64)
        if idx.size != count or bits[slots:].any():
            raise IndexDecodeError(f"bitmap marks {idx.size} cells (or padding bits), the header says {count}")
        return idx
    if coding == IndexCoding.DELTA:
        idx = np.cumsum(_unzigzag(decode_varints(data, count)))
        if idx.size and (idx.min() < 0 or idx.max() >= slots):
            raise IndexDecodeError(f"cell index outside [0, {slots})")
        return idx.astype(np.int64)
    raise IndexDecodeError(f"unknown index coding {int(coding)}")
