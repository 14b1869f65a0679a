"""Codec round trips on every message kind and value coding, index coding, and malformed frames."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from bm2cp.models.comm.message import Message, pack_bev
from bm2cp.runtime.codec import HEADER_BYTES, Codec, MalformedMessage, WireHeader, grid_id
from bm2cp.runtime.indices import IndexCoding, decode_indices, decode_varints, encode_indices, encode_varints
from bm2cp.runtime.values import Float16Values, Float32Values, Int8Values

CODINGS = [Float32Values(), Float16Values(), Int8Values()]


def _messages(seed: int = 0) -> list[Message]:
    g = torch.Generator().manual_seed(seed)
    feats = torch.relu(torch.randn(8, 6, 10, generator=g))
    mask = torch.rand(1, 6, 10, generator=g) < 0.3
    depth_idx = torch.tensor([0, 3, 17, 40], dtype=torch.int64)
    return [
        pack_bev(sender=1, receiver=0, features=feats, mask=mask.float()),  # sparse cells
        pack_bev(sender=2, receiver=0, features=feats, mask=None),  # dense map
        Message(sender=1, receiver=0, kind="points", values=torch.randn(50, 4, generator=g) * 30),
        Message(sender=1, receiver=0, kind="boxes", values=torch.randn(3, 8, generator=g)),
        Message(sender=1, receiver=2, kind="depth", values=torch.tensor([5, 7, 47, 0], dtype=torch.int8),
                indices=depth_idx, shape=(2, 4, 6)),
        Message(sender=1, receiver=0, kind="pose", values=torch.randn(4, 6, generator=g)),
        Message(sender=0, receiver=3, kind="request", values=torch.randn(32, generator=g)),
        Message(sender=3, receiver=0, kind="match", values=torch.tensor([0.25])),
        Message(sender=1, receiver=0, kind="boxes", values=torch.zeros(0, 8)),  # nothing detected
    ]


@pytest.mark.parametrize("coding", CODINGS, ids=lambda c: c.name)
def test_round_trip_every_kind(coding) -> None:
    pose = torch.eye(4)
    pose[:3, 3] = torch.tensor([10.5, -3.25, 1.9])
    pose[:2, :2] = torch.tensor([[0.6, -0.8], [0.8, 0.6]])
    header = WireHeader(timestamp_ns=123_456_789, grid_id=grid_id((-48, -24, -3, 48, 24, 1), (0.4, 0.4, 4)))
    codec = Codec(features=coding, geometry=coding)
    for msg in _messages():
        msg.transform = pose
        frame = codec.encode(msg, header)
        out = codec.decode(frame)
        got = out.message
        assert (got.sender, got.receiver, got.kind, got.shape) == (msg.sender, msg.receiver, msg.kind, msg.shape)
        assert out.header.timestamp_ns == header.timestamp_ns and out.header.grid_id == header.grid_id
        assert torch.equal(got.transform, pose)
        assert got.indices is None if msg.indices is None else torch.equal(got.indices, msg.indices)
        assert got.values.dtype == msg.values.dtype and got.values.shape == msg.values.shape
        if not msg.values.is_floating_point():
            assert torch.equal(got.values, msg.values)  # integer payloads are always exact
            continue
        v = msg.values.numpy()
        bound = coding.max_error(v, channel_axis=_axis(msg))
        assert (np.abs(got.values.numpy() - v) <= bound).all(), coding.name
        if coding.name == "fp32":
            assert torch.equal(got.values, msg.values)
        if coding.name == "int8":
            assert (got.values[msg.values == 0] == 0).all()  # exact zeros stay zeros (no L0 added)


def _axis(msg: Message):
    from bm2cp.runtime.codec import channel_axis

    return channel_axis(msg.kind, msg.values.dim(), msg.indices is None)


def test_geometry_keeps_fp32_while_features_are_int8() -> None:
    codec = Codec(features=Int8Values())
    boxes = Message(sender=1, receiver=0, kind="boxes", values=torch.tensor([[41.37, -7.9, 0.8, 4.5, 1.9, 1.6, 0.3,
                                                                                0.91]]))
    assert torch.equal(codec.decode(codec.encode(boxes, WireHeader(timestamp_ns=0, grid_id=0))).message.values,
                       boxes.values)


def test_int8_frame_is_smaller_than_fp16_and_fp32() -> None:
    msg = _messages()[0]
    header = WireHeader(timestamp_ns=0, grid_id=0)
    sizes = [len(Codec(features=c).encode(msg, header)) for c in CODINGS]
    k, c = msg.values.shape
    assert sizes[0] - sizes[1] == 2 * k * c and sizes[1] - sizes[2] == k * c - 4 * c  # values + int8's scales


def test_varints_round_trip_edges() -> None:
    v = np.array([0, 1, 127, 128, 16383, 16384, 2**35, 2**63 - 1, 2**64 - 1], dtype=np.uint64)
    data = encode_varints(v)
    assert len(data) == 1 + 1 + 1 + 2 + 2 + 3 + 6 + 9 + 10
    np.testing.assert_array_equal(decode_varints(data, v.size), v)


@pytest.mark.parametrize("n", [0, 1, 7, 300, 3000])
def test_indices_pick_the_smaller_coding(n: int) -> None:
    rng = np.random.default_rng(n)
    slots = 128 * 64
    idx = np.sort(rng.choice(slots, n, replace=False)).astype(np.int64)
    coding, data = encode_indices(idx, slots=slots)
    assert len(data) <= slots // 8
    assert coding == (IndexCoding.BITMAP if n == 3000 else IndexCoding.DELTA)
    np.testing.assert_array_equal(decode_indices(coding, data, count=n, slots=slots), idx)


def test_unsorted_indices_use_deltas() -> None:
    idx = np.array([50, 3, 9, 2], dtype=np.int64)
    coding, data = encode_indices(idx, slots=64)
    assert coding == IndexCoding.DELTA
    np.testing.assert_array_equal(decode_indices(coding, data, count=4, slots=64), idx)


def test_malformed_frames_are_rejected() -> None:
    codec = Codec()
    frame = codec.encode(_messages()[0], WireHeader(timestamp_ns=1, grid_id=2))
    with pytest.raises(MalformedMessage):
        codec.decode(frame[:-1])
    with pytest.raises(MalformedMessage):
        codec.decode(b"XXXX" + frame[4:])
    flipped = bytearray(frame)
    flipped[HEADER_BYTES + 20] ^= 0x10
    with pytest.raises(MalformedMessage) as err:
        codec.decode(bytes(flipped))
    assert err.value.reason == "crc"
    with pytest.raises(MalformedMessage):
        codec.decode(b"")


@pytest.mark.parametrize("nd_shape, dims", [
    (0, (2**32 - 1,) * 4),  # the product wraps to 0 in int64
    (0, (2**16,) * 4),  # 2^64: wraps to 0
    (0, (2**32 - 1, 2**32 - 1, 0, 0)),  # empty, but not addressable
    (0, (2**20, 2**20)),  # no overflow, far more than the frame holds
    (3, (2**32 - 1, 2**32 - 1, 2**32 - 1, 0, 4)),  # a sparse message's dense shape beyond MAX_DENSE_ELEMENTS
])
def test_dimension_products_are_checked_against_the_frame_before_allocation(nd_shape, dims) -> None:
    import struct
    import zlib

    from bm2cp.runtime.codec import _HEADER, MAGIC, VERSION

    pose = np.eye(4)[:3].reshape(-1).tolist()
    head = _HEADER.pack(MAGIC, VERSION, 1, 0, 0, 1 if nd_shape else 0, nd_shape, len(dims) - nd_shape, 1, 0, 5, 7,
                        *pose, 0, 0, 0)
    frame = head + struct.pack(f"<{len(dims)}I", *dims)
    frame += struct.pack("<I", zlib.crc32(frame))
    with pytest.raises(MalformedMessage, match="elements"):
        Codec().decode(frame)
