"""Versioned binary frames for every message kind the models produce (BEV cells, depth, dense features, points,
boxes, pose boxes, When2com's request / match).

Layout (little endian)::

    header   magic "BM2X" | version u16 | kind u8 | flags u8 | value code u8 | index coding u8
             | shape ndim u8 | values ndim u8 | sender u32 | receiver u32 | timestamp_ns u64 | grid id u32
             | pose 12 x f64 (the top 3 rows of the 4x4 sender -> receiver LiDAR transform) | count u32
             | index bytes u32 | value bytes u32
    body     shape dims u32[] | values dims u32[] | index block | value block
    trailer  CRC-32 (zlib) of header + body | HMAC-SHA256 tag of all before it (when flags bit 0 is set)

The pose is the message's ``transform``, the relative pose every method shares (the sender computes it from
the broadcast poses); float32 transforms travel exactly in the float64 field. Every length in the header is
checked against the frame before anything is allocated, so a decode's memory is bounded
by the frame's size; any inconsistency raises :class:`MalformedMessage`.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field

import numpy as np
import torch

from bm2cp.errors import BM2CPError
from bm2cp.models.comm.message import Message, MessageKind
from bm2cp.runtime.auth import TAG_BYTES, sign
from bm2cp.runtime.indices import IndexCoding, IndexDecodeError, decode_indices, encode_indices
from bm2cp.runtime.values import (
    FLOAT_CODINGS, RAW_CODES, RAW_DTYPES, Float32Values, ValueCoding, ValueDecodeError,
)

MAGIC = b"BM2X"
VERSION = 1
_HEADER = struct.Struct("<4sHBBBBBBIIQI12dIII")
HEADER_BYTES = _HEADER.size
FLAG_SIGNED = 1
_MAX_NDIM = 8
KIND_CODES: dict[str, int] = {k: i + 1 for i, k in enumerate(
    ("bev", "points", "boxes", "depth", "pose", "request", "match"))}
KINDS_BY_CODE = {c: k for k, c in KIND_CODES.items()}
_FEATURE_KINDS = frozenset({"bev", "depth", "request", "match"})


class MalformedMessage(BM2CPError):
    """A frame that is not a valid message of this codec (truncated, bad magic / version / CRC, inconsistent)."""

    def __init__(self, problem: str, *, reason: str = "malformed") -> None:
        self.reason = reason
        super().__init__(problem)


@dataclass(frozen=True)
class WireHeader:
    """What travels with every message besides its payload and its pose.

    Attributes:
        timestamp_ns: the sensor time of the frame the message was computed from (nanoseconds).
        grid_id: :func:`grid_id` of the sender's BEV grid (a receiver refuses cells on another grid).
    """

    timestamp_ns: int
    grid_id: int


@dataclass
class Decoded:
    """A decoded frame: its header, the message (``transform`` from the pose field; the identity when the
    sender gave none) and whether it carried an authentication tag."""

    header: WireHeader
    message: Message
    signed: bool
    num_bytes: int


def grid_id(pc_range: tuple[float, ...], voxel_size: tuple[float, ...]) -> int:
    """A 32-bit id of a BEV grid (CRC-32 of its float64 range and voxel size)."""
    return zlib.crc32(np.asarray(tuple(pc_range) + tuple(voxel_size), dtype="<f8").tobytes())


@dataclass(frozen=True)
class Codec:
    """Encoder / decoder of message frames.

    Args:
        features: coding of float feature payloads (bev, float depth, When2com's query and score).
        geometry: coding of float geometric payloads (points, boxes, pose boxes), fp32 by default because an
            int8 box centre over a 100 m range is off by up to 0.4 m.
    """

    features: ValueCoding = field(default_factory=Float32Values)
    geometry: ValueCoding = field(default_factory=Float32Values)

    def coding_for(self, kind: str) -> ValueCoding:
        return self.features if kind in _FEATURE_KINDS else self.geometry

    def encode(self, message: Message, header: WireHeader, *, key: bytes | None = None) -> bytes:
        """One frame for ``message``; ``key`` signs it (HMAC-SHA256)."""
        values = message.values.detach().cpu().numpy()
        index_code, index_bytes, count = IndexCoding.NONE, b"", 0
        if message.indices is not None:
            count = int(message.indices.numel())
            index_code, index_bytes = encode_indices(message.indices.cpu().numpy(), slots=_slots(message.shape, values.shape))
        if values.dtype in RAW_CODES:
            value_code = RAW_CODES[values.dtype]
            value_bytes = np.ascontiguousarray(values, dtype=values.dtype.newbyteorder("<")).tobytes()
        else:
            coding = self.coding_for(message.kind)
            value_code = coding.code
            value_bytes = coding.encode(values.astype(np.float32), channel_axis=channel_axis(message.kind, values.ndim,
                                                                                               message.indices is None))
        pose = np.eye(4) if message.transform is None else message.transform.detach().cpu().double().numpy()
        head = _HEADER.pack(
            MAGIC, VERSION, KIND_CODES[message.kind], FLAG_SIGNED if key is not None else 0, value_code,
            int(index_code), len(message.shape), values.ndim, message.sender, message.receiver, header.timestamp_ns,
            header.grid_id, *pose[:3].reshape(-1).tolist(), count, len(index_bytes), len(value_bytes),
        )
        dims = struct.pack(f"<{len(message.shape) + values.ndim}I", *message.shape, *values.shape)
        frame = head + dims + index_bytes + value_bytes
        frame += struct.pack("<I", zlib.crc32(frame))
        return frame + sign(key, frame) if key is not None else frame

    def decode(self, frame: bytes) -> Decoded:
        """A frame -> :class:`Decoded` (tag not verified here: see :class:`bm2cp.runtime.auth.Gate`)."""
        if len(frame) < HEADER_BYTES + 4:
            raise MalformedMessage(f"{len(frame)} bytes, shorter than a header")
        (magic, version, kind_code, flags, value_code, index_code, nd_shape, nd_values, sender, receiver, ts, gid,
         *rest) = _HEADER.unpack_from(frame)
        pose_rows, (count, index_len, value_len) = rest[:12], rest[12:]
        if magic != MAGIC:
            raise MalformedMessage("bad magic")
        if version != VERSION:
            raise MalformedMessage(f"version {version}, this codec reads {VERSION}", reason="version")
        if kind_code not in KINDS_BY_CODE or index_code not in (0, 1, 2) or nd_shape > _MAX_NDIM or nd_values > _MAX_NDIM or flags & ~FLAG_SIGNED:
            raise MalformedMessage("unknown kind, index coding, flags or too many dimensions")
        signed = bool(flags & FLAG_SIGNED)
        body_start = HEADER_BYTES + 4 * (nd_shape + nd_values)
        end = body_start + index_len + value_len
        if len(frame) != end + 4 + (TAG_BYTES if signed else 0):
            raise MalformedMessage(f"frame of {len(frame)} bytes, the header describes {end + 4}"
                                   + (f" + a {TAG_BYTES}-byte tag" if signed else ""))
        if struct.unpack_from("<I", frame, end)[0] != zlib.crc32(frame[:end]):
            raise MalformedMessage("CRC mismatch", reason="crc")
        dims = struct.unpack_from(f"<{nd_shape + nd_values}I", frame, HEADER_BYTES)
        shape, vshape = tuple(dims[:nd_shape]), tuple(dims[nd_shape:])
        pose = np.eye(4)
        pose[:3] = np.asarray(pose_rows, dtype=np.float64).reshape(3, 4)
        if not _plausible_pose(pose):
            raise MalformedMessage("the pose is not a rigid transform within 100 km")
        kind: MessageKind = KINDS_BY_CODE[kind_code]  # type: ignore[assignment]
        values = self._values(frame[body_start + index_len:end], value_code, kind, vshape, sparse=index_code != 0)
        indices = None
        try:
            if index_code != IndexCoding.NONE:
                if not shape or not vshape or vshape[0] != count:
                    raise MalformedMessage("sparse message without a dense shape, or count != values rows")
                idx = decode_indices(IndexCoding(index_code),
                                     frame[body_start:body_start + index_len], count=count,
                                     slots=_slots(shape, vshape))
                indices = torch.from_numpy(idx)
            elif count or index_len:
                raise MalformedMessage("index bytes on a dense message")
            message = Message(sender=sender, receiver=receiver, kind=kind, values=torch.from_numpy(values),
                              indices=indices, shape=shape, transform=torch.from_numpy(pose).float())
        except (IndexDecodeError, ValueError) as exc:
            raise MalformedMessage(str(exc)) from None
        return Decoded(header=WireHeader(timestamp_ns=ts, grid_id=gid), message=message, signed=signed,
                       num_bytes=len(frame))

    def _values(self, data: bytes, code: int, kind: str, shape: tuple[int, ...], *, sparse: bool) -> np.ndarray:
        try:
            if code in RAW_DTYPES:
                dtype = RAW_DTYPES[code]
                if len(data) != dtype.itemsize * int(np.prod(shape)):
                    raise MalformedMessage(f"{len(data)} value bytes for {shape} {dtype}")
                return np.frombuffer(data, dtype=dtype.newbyteorder("<")).astype(dtype).reshape(shape)
            if code not in FLOAT_CODINGS:
                raise MalformedMessage(f"unknown value code {code}")
            values = FLOAT_CODINGS[code].decode(data, shape=shape, channel_axis=channel_axis(kind, len(shape), not sparse))
            if not np.isfinite(values).all():  # no encoder writes them (ValueEncodeError)
                raise MalformedMessage("non-finite message values")
            return values
        except ValueDecodeError as exc:
            raise MalformedMessage(str(exc)) from None


_MAX_TRANSLATION_M = 1e5  # the datasets' bound on poses (bm2cp.data.opv2v_fields): V2X range is < 1 km


def _plausible_pose(pose: np.ndarray) -> bool:
    """A finite rotation (orthonormal within 1e-4, det +1) and a translation within 100 km."""
    if not np.isfinite(pose).all() or np.abs(pose[:3, 3]).max() > _MAX_TRANSLATION_M:
        return False
    r = pose[:3, :3]
    return bool(np.abs(r.T @ r - np.eye(3)).max() < 1e-4 and np.linalg.det(r) > 0)


def channel_axis(kind: str, ndim: int, dense: bool) -> int | None:
    """The axis a per-channel scale runs over: 0 for a dense (C, ny, nx) map, else the last axis of (K, C)
    cells / (N, 4) points / (K, 8) boxes; None (one scale) for 1-D values."""
    if ndim < 2:
        return None
    return 0 if kind == "bev" and dense else ndim - 1


def _slots(shape: tuple[int, ...], values_shape: tuple[int, ...]) -> int:
    """Addressable cells of a sparse message: the dense size over the per-cell size (bev: ny * nx)."""
    per_cell = int(np.prod(values_shape[1:])) if len(values_shape) > 1 else 1
    total = int(np.prod(shape))
    if per_cell <= 0 or total % per_cell:
        raise MalformedMessage(f"values of {values_shape} do not tile the dense shape {shape}")
    return total // per_cell
