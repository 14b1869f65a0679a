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
the broadcast poses); float32 transforms travel exactly in the float64 field.

Decoding is in two steps so that a receiver holding the fleet key can verify before it decodes:
:func:`read_header` reads the fixed header alone (magic, version, flags; nothing that depends on the body),
after which :class:`bm2cp.runtime.gate.Gate` checks the tag, and only then :meth:`Codec.decode` parses the body.
Every length and every dimension product is computed in exact integers and checked against the frame's
actual byte length before anything is allocated (a value block of ``prod(dims)`` elements must be exactly
its bytes; the dense shape of a sparse message is bounded by ``MAX_DENSE_ELEMENTS``), so a decode's memory
is bounded by the frame's size. :meth:`Codec.decode` raises :class:`MalformedMessage` and nothing else, for
any bytes.
"""

from __future__ import annotations

import math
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
# The dense shape a sparse message scatters into is not paid for by the frame's bytes (that is the point of
# sparsity), so it is bounded by a constant: the largest map a packaged model sends, a full OPV2V grid of
# 704 x 192 cells with a few hundred channels, is below 2^26 elements; 2^28 fp32 values are 1 GiB.
MAX_DENSE_ELEMENTS = 1 << 28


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


@dataclass(frozen=True)
class FixedHeader:
    """The fixed-size header of a frame, read without looking at its body (:func:`read_header`)."""

    kind_code: int
    flags: int
    value_code: int
    index_code: int
    nd_shape: int
    nd_values: int
    sender: int
    receiver: int
    timestamp_ns: int
    grid_id: int
    pose_rows: tuple[float, ...]
    count: int
    index_len: int
    value_len: int

    @property
    def signed(self) -> bool:
        return bool(self.flags & FLAG_SIGNED)


def read_header(frame: bytes) -> FixedHeader:
    """The fixed header of ``frame`` (its first ``HEADER_BYTES``): magic and version checked, nothing else of
    the frame read. Raises :class:`MalformedMessage` (reason ``malformed`` or ``version``)."""
    if len(frame) < HEADER_BYTES + 4:
        raise MalformedMessage(f"{len(frame)} bytes, shorter than a header")
    (magic, version, kind_code, flags, value_code, index_code, nd_shape, nd_values, sender, receiver, ts, gid,
     *rest) = _HEADER.unpack_from(frame)
    if magic != MAGIC:
        raise MalformedMessage("bad magic")
    if version != VERSION:
        raise MalformedMessage(f"version {version}, this codec reads {VERSION}", reason="version")
    count, index_len, value_len = rest[12:]
    return FixedHeader(kind_code=kind_code, flags=flags, value_code=value_code, index_code=index_code,
                       nd_shape=nd_shape, nd_values=nd_values, sender=sender, receiver=receiver, timestamp_ns=ts,
                       grid_id=gid, pose_rows=tuple(rest[:12]), count=count, index_len=index_len,
                       value_len=value_len)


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
        if message.level:
            raise ValueError(f"the wire format carries no backbone level: cannot encode a level-{message.level} "
                             "bev message (the multi-scale shortcut's dense upper levels)")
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
        """A frame -> :class:`Decoded`; any bytes that are not a valid frame raise :class:`MalformedMessage`
        (and nothing else). The tag is not verified here: :class:`bm2cp.runtime.gate.Gate` verifies it first."""
        try:
            return self._decode(frame)
        except MalformedMessage:
            raise
        except (ValueError, OverflowError, TypeError, IndexError, struct.error) as exc:
            # _decode checks every size in exact integers first; this keeps the contract for anything numpy or
            # torch might still refuse.
            raise MalformedMessage(f"{type(exc).__name__}: {exc}") from None

    def _decode(self, frame: bytes) -> Decoded:
        h = read_header(frame)
        if h.kind_code not in KINDS_BY_CODE or h.index_code not in (0, 1, 2) or h.nd_shape > _MAX_NDIM \
                or h.nd_values > _MAX_NDIM or h.flags & ~FLAG_SIGNED:
            raise MalformedMessage("unknown kind, index coding, flags or too many dimensions")
        body_start = HEADER_BYTES + 4 * (h.nd_shape + h.nd_values)
        end = body_start + h.index_len + h.value_len
        if len(frame) != end + 4 + (TAG_BYTES if h.signed else 0):
            raise MalformedMessage(f"frame of {len(frame)} bytes, the header describes {end + 4}"
                                   + (f" + a {TAG_BYTES}-byte tag" if h.signed else ""))
        if struct.unpack_from("<I", frame, end)[0] != zlib.crc32(frame[:end]):
            raise MalformedMessage("CRC mismatch", reason="crc")
        dims = struct.unpack_from(f"<{h.nd_shape + h.nd_values}I", frame, HEADER_BYTES)
        shape, vshape = tuple(dims[:h.nd_shape]), tuple(dims[h.nd_shape:])
        _check_dims(vshape, limit=len(frame), what="values")
        _check_dims(shape, limit=MAX_DENSE_ELEMENTS, what="dense shape")
        pose = np.eye(4)
        pose[:3] = np.asarray(h.pose_rows, dtype=np.float64).reshape(3, 4)
        if not _plausible_pose(pose):
            raise MalformedMessage("the pose is not a rigid transform within 100 km")
        kind: MessageKind = KINDS_BY_CODE[h.kind_code]  # type: ignore[assignment]
        values = self._values(frame[body_start + h.index_len:end], h.value_code, kind, vshape,
                              sparse=h.index_code != 0)
        indices = None
        try:
            if h.index_code != IndexCoding.NONE:
                if not shape or not vshape or vshape[0] != h.count:
                    raise MalformedMessage("sparse message without a dense shape, or count != values rows")
                idx = decode_indices(IndexCoding(h.index_code),
                                     frame[body_start:body_start + h.index_len], count=h.count,
                                     slots=_slots(shape, vshape))
                indices = torch.from_numpy(idx)
            elif h.count or h.index_len:
                raise MalformedMessage("index bytes on a dense message")
            message = Message(sender=h.sender, receiver=h.receiver, kind=kind, values=torch.from_numpy(values),
                              indices=indices, shape=shape, transform=torch.from_numpy(pose).float())
        except (IndexDecodeError, ValueError) as exc:
            raise MalformedMessage(str(exc)) from None
        return Decoded(header=WireHeader(timestamp_ns=h.timestamp_ns, grid_id=h.grid_id), message=message,
                       signed=h.signed, num_bytes=len(frame))

    def _values(self, data: bytes, code: int, kind: str, shape: tuple[int, ...], *, sparse: bool) -> np.ndarray:
        try:
            if code in RAW_DTYPES:
                dtype = RAW_DTYPES[code]
                if len(data) != dtype.itemsize * math.prod(shape):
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


def _check_dims(dims: tuple[int, ...], *, limit: int, what: str) -> None:
    """Dimensions whose extent (the product with zeros counted as 1, i.e. what numpy needs to address the
    array, also an empty one) is at most ``limit``; exact integers, so no product overflows."""
    extent = math.prod(max(d, 1) for d in dims)
    if extent > limit:
        raise MalformedMessage(f"{what} {dims} spans {extent} elements, more than the {limit} allowed")


_MAX_TRANSLATION_M = 1e5  # the datasets' bound on poses (bm2cp.data.opv2v_fields): V2X range is < 1 km


def _plausible_pose(pose: np.ndarray) -> bool:
    """A finite rotation (orthonormal within 1e-4, det +1) and a translation within 100 km."""
    if not np.isfinite(pose).all() or np.abs(pose[:3, 3]).max() > _MAX_TRANSLATION_M:
        return False
    r = pose[:3, :3].astype(np.float64)
    if np.abs(r).max() > 1.0 + 1e-4:  # an orthonormal matrix's entries lie in [-1, 1] (and r.T @ r cannot overflow)
        return False
    return bool(np.abs(r.T @ r - np.eye(3)).max() < 1e-4 and np.linalg.det(r) > 0)


def channel_axis(kind: str, ndim: int, dense: bool) -> int | None:
    """The axis a per-channel scale runs over: 0 for a dense (C, ny, nx) map, else the last axis of (K, C)
    cells / (N, 4) points / (K, 8) boxes; None (one scale) for 1-D values."""
    if ndim < 2:
        return None
    return 0 if kind == "bev" and dense else ndim - 1


def _slots(shape: tuple[int, ...], values_shape: tuple[int, ...]) -> int:
    """Addressable cells of a sparse message: the dense size over the per-cell size (bev: ny * nx)."""
    per_cell = math.prod(values_shape[1:])
    total = math.prod(shape)
    if per_cell <= 0 or total % per_cell:
        raise MalformedMessage(f"values of {values_shape} do not tile the dense shape {shape}")
    return total // per_cell
