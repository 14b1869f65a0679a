"""Payload schema per message kind (issue 30): a well-formed frame whose payload does not fit its kind is
dropped by the gate as ``schema``; what the models send passes; NaN / infinite / far-off arrival times and
overflowing shape fields in a round are counted drops, never raised."""

from __future__ import annotations

import math

import pytest
import torch

from bm2cp.models.comm.message import Message, pack_bev
from bm2cp.runtime.codec import Codec, WireHeader
from bm2cp.runtime.gate import Gate
from bm2cp.runtime.peer import Collected, Envelope, _parse, envelope_problem
from bm2cp.runtime.rounds import accept_round
from bm2cp.runtime.schema import PAYLOAD_SCHEMAS, payload_problem
from bm2cp.runtime.codec import KIND_CODES

CODEC = Codec()


def _good() -> list[Message]:
    feats = torch.rand(4, 3, 5)
    return [
        pack_bev(sender=1, receiver=0, features=feats, mask=None),
        pack_bev(sender=1, receiver=0, features=feats, mask=torch.eye(3, 5)[None]),
        Message(sender=1, receiver=0, kind="points", values=torch.randn(5, 4)),
        Message(sender=1, receiver=0, kind="points", values=torch.zeros(0, 4)),
        Message(sender=1, receiver=0, kind="boxes", values=torch.randn(3, 8)),
        Message(sender=1, receiver=0, kind="depth", values=torch.tensor([3, 9], dtype=torch.int8),
                indices=torch.tensor([0, 5]), shape=(1, 3, 4)),
        Message(sender=1, receiver=0, kind="pose", values=torch.randn(2, 6)),
        Message(sender=1, receiver=0, kind="request", values=torch.randn(16)),
        Message(sender=1, receiver=0, kind="match", values=torch.tensor([0.7])),
    ]


_MISFITS = [
    Message(sender=1, receiver=0, kind="boxes", values=torch.randn(3, 2)),
    Message(sender=1, receiver=0, kind="boxes", values=torch.randn(3, 8, 1)),
    Message(sender=1, receiver=0, kind="boxes", values=torch.ones(3, 8, dtype=torch.int32)),
    Message(sender=1, receiver=0, kind="points", values=torch.randn(5, 3)),
    Message(sender=1, receiver=0, kind="points", values=torch.randn(20)),
    Message(sender=1, receiver=0, kind="pose", values=torch.randn(2, 7)),
    Message(sender=1, receiver=0, kind="match", values=torch.tensor([0.7, 0.2])),
    Message(sender=1, receiver=0, kind="request", values=torch.zeros(0)),
    Message(sender=1, receiver=0, kind="bev", values=torch.rand(3, 5)),  # dense bev must be (C, ny, nx)
    Message(sender=1, receiver=0, kind="bev", values=torch.rand(2, 3), indices=torch.tensor([0, 1]),
            shape=(4, 3, 5)),  # 3 channels into a 4-channel map
    Message(sender=1, receiver=0, kind="depth", values=torch.tensor([3, 9], dtype=torch.int8)),  # dense depth
    Message(sender=1, receiver=0, kind="depth", values=torch.tensor([True, False]), indices=torch.tensor([0, 5]),
            shape=(1, 3, 4)),
    Message(sender=1, receiver=0, kind="points", values=torch.randn(2, 4), indices=torch.tensor([0, 1]),
            shape=(1, 2, 4)),  # sparse points
]


def test_every_codec_kind_has_a_schema():
    assert set(PAYLOAD_SCHEMAS) == set(KIND_CODES)


@pytest.mark.parametrize("message", _good(), ids=lambda m: m.kind)
def test_what_the_models_send_fits_and_passes_the_gate(message):
    assert payload_problem(message) is None
    gate = Gate(codec=CODEC, receiver=0, known_senders=frozenset({1}))
    assert gate.accept(CODEC.encode(message, WireHeader(100, 7)), now_ns=150) is not None


@pytest.mark.parametrize("message", _MISFITS, ids=lambda m: f"{m.kind}{tuple(m.values.shape)}")
def test_a_misfit_payload_is_dropped_as_schema(message):
    assert payload_problem(message) is not None
    gate = Gate(codec=CODEC, receiver=0, known_senders=frozenset({1}))
    assert gate.accept(CODEC.encode(message, WireHeader(100, 7)), now_ns=150) is None
    assert dict(gate.dropped) == {"schema": 1}


def _round(arrival, frame: bytes) -> Collected:
    return Collected(data=[Envelope(head={"type": "data", "frame": 0, "round": 1, "from": 1, "arrival_s": arrival},
                                    payload=frame)])


@pytest.mark.parametrize("arrival", [math.nan, math.inf, -math.inf, 1e300, -1e300, 10**400, -0.5, "0.01", None,
                                     True])
def test_a_bad_arrival_time_is_a_counted_drop(arrival):
    frame = CODEC.encode(_good()[2], WireHeader(0, 7))
    gate = Gate(codec=CODEC, receiver=0, known_senders=frozenset({1}))
    out = accept_round(_round(arrival, frame), gate=gate, sensor_s=0.0, deadline_s=0.1)
    assert dict(out.outcomes) == {"bad_envelope": 1} and out.failed == {1} and not out.messages
    assert accept_round(_round(0.01, frame), gate=gate, sensor_s=0.0, deadline_s=0.1).outcomes == {"delivered": 1}


@pytest.mark.parametrize("text", [
    b'{"type": "data", "frame": 0, "round": 1, "from": 1, "arrival_s": NaN}',
    b'{"type": "data", "frame": 0, "round": 1, "from": 1, "arrival_s": Infinity}',
    b'{"type": "data", "frame": 0, "round": 1, "from": 1, "arrival_s": -1e999}',
    b'{"type": "data", "frame": 0, "round": 1, "from": 1, "arrival_s": 1' + b"0" * 400 + b"}",
    b'{"type": "done", "frame": 0, "round": 1, "from": 1, "lost_to": 5}',
    b'{"type": "done", "frame": 0, "round": 1, "from": 1, "elements": -1}',
    b'{"type": "done", "frame": 0, "round": 1, "from": 1, "bytes": 1.5}',
    b'{"type": "done", "frame": 0, "round": 1, "from": 1, "depth_outcomes": {"late": "x"}}',
])
def test_the_peer_drops_envelopes_whose_fields_do_not_fit(text):
    assert _parse([text, b""]) is None


def test_a_genuine_done_envelope_fits():
    head = {"type": "done", "frame": 0, "round": 1, "from": 1, "messages": 2, "lost": 0, "bytes": 300,
            "elements": 40, "evaluator_bytes": 160, "lost_to": [], "depth_outcomes": {"delivered": 1},
            "compute_ms": 1.5}
    assert envelope_problem(head) is None


def test_overflowing_shape_fields_in_a_round_are_counted_drops():
    import struct
    import zlib

    import numpy as np

    from bm2cp.runtime.codec import _HEADER, MAGIC, VERSION

    frames = []
    for dims in ((2**32 - 1,) * 4, (2**31, 2**31, 0), (0, 2**32 - 1, 2**32 - 1)):
        head = _HEADER.pack(MAGIC, VERSION, KIND_CODES["boxes"], 0, 0, 0, 0, len(dims), 1, 0, 100, 7,
                            *np.eye(4)[:3].reshape(-1).tolist(), 0, 0, 0)
        frame = head + struct.pack(f"<{len(dims)}I", *dims)
        frames.append(frame + struct.pack("<I", zlib.crc32(frame)))
    gate = Gate(codec=CODEC, receiver=0, known_senders=frozenset({1}))
    got = Collected(data=[Envelope(head={"type": "data", "frame": 0, "round": 1, "from": 1, "arrival_s": 0.01},
                                   payload=f) for f in frames])
    out = accept_round(got, gate=gate, sensor_s=0.0, deadline_s=0.1)
    assert sum(out.outcomes.values()) == 3 and "delivered" not in out.outcomes
