"""Replay through the runtime: exactly the model's own result on a perfect channel, the result without the
collaborators whose messages were lost or late otherwise."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from bm2cp.models.select import select_agents
from bm2cp.models.zoo import build_model
from bm2cp.runtime.codec import Codec
from bm2cp.runtime.replay import ChannelSettings, Replayer, summarise
from bm2cp.runtime.values import Int8Values
from tests.models.models_synth import TINY, add_front_cameras, make_batch, make_sample


def _frames(model, n: int = 2, agents: int = 3):
    rng = np.random.default_rng(7)
    out = []
    for k in range(n):
        batch = make_batch([make_sample(rng, num_agents=agents, num_boxes=3)])
        if model.camera_encoder is not None:
            batch = add_front_cameras(batch, seed=k)
        batch.samples = [SimpleNamespace(scenario="s0", timestamp=k, ego_id=10,
                                         agents=[SimpleNamespace(agent_id=10 + a) for a in range(agents)])]
        out.append(batch)
    return out


def _model(name: str):
    torch.manual_seed(0)
    return build_model(name, dict(TINY)).eval()


@pytest.mark.parametrize("name", ["where2comm", "attention", "late", "early", "bm2cp"])
def test_perfect_channel_gives_the_models_own_result(name: str) -> None:
    model = _model(name)
    batches = _frames(model)
    with torch.no_grad():
        expected = [model.postprocess(model(b), b)[0] for b in batches]
    results, logs = Replayer(model=model, codec=Codec(), channel=ChannelSettings(), key=b"k" * 32).run(batches, [0, 1])
    for r, e, log in zip(results, expected, logs):
        np.testing.assert_array_equal(r.boxes, e.boxes.numpy())
        np.testing.assert_array_equal(r.scores, e.scores.numpy())
        assert log.outcomes == {"delivered": log.messages} and log.collaborators_used == log.collaborators == 2
        assert log.bytes_on_wire > 0
    wire = summarise(logs)
    assert wire["delivered_fraction"] == 1.0 and wire["collaborators_used_fraction"] == 1.0


def test_lost_collaborators_are_left_out_as_missing_agents() -> None:
    model = _model("where2comm")
    batches = _frames(model, n=8)
    channel = ChannelSettings(loss=0.4, mtu=None, seed=3)
    results, logs = Replayer(model=model, codec=Codec(), channel=channel).run(batches, range(8))
    assert {log.collaborators_used for log in logs} >= {1, 2}  # some frames lost a collaborator, some did not
    for batch, r, log in zip(batches, results, logs):
        assert log.outcomes.get("lost", 0) + log.outcomes.get("delivered", 0) == log.messages
        ids = [a.agent_id for a in batch.samples[0].agents]
        rows = [0] + [j for j in range(1, len(ids)) if ids[j] not in log.missing]
        assert len(rows) - 1 == log.collaborators_used
        reduced = select_agents(batch, rows, record_len=[len(rows)])
        with torch.no_grad():
            expected = model.postprocess(model(reduced), reduced)[0]
        np.testing.assert_array_equal(r.boxes, expected.boxes.numpy())
        np.testing.assert_array_equal(r.scores, expected.scores.numpy())


def test_a_channel_too_slow_for_dense_maps_makes_them_late() -> None:
    model = _model("attention")  # two dense maps of about 0.6 MB per frame
    batches = _frames(model, n=3)
    _, slow = Replayer(model=model, codec=Codec(), channel=ChannelSettings(rate_mbps=27.0)).run(batches, range(3))
    _, fast = Replayer(model=model, codec=Codec(), channel=ChannelSettings(rate_mbps=1000.0)).run(batches, range(3))
    assert summarise(fast)["delivered_fraction"] == 1.0
    assert slow[0].outcomes == {"late": 2} and slow[-1].collaborators_used == 0
    # 27 Mbps moves 0.34 MB in 100 ms: the first map arrives after about 180 ms
    assert slow[0].arrivals_ms[0] == pytest.approx(slow[0].bytes_on_wire / 2 * 8 / 27e6 * 1e3, rel=0.01)


def test_int8_sends_fewer_bytes_and_stays_close() -> None:
    model = _model("attention")
    batches = _frames(model, n=1)
    r32, l32 = Replayer(model=model, codec=Codec(), channel=ChannelSettings()).run(batches, [0])
    r8, l8 = Replayer(model=model, codec=Codec(features=Int8Values()), channel=ChannelSettings()).run(batches, [0])
    assert l8[0].bytes_on_wire < 0.3 * l32[0].bytes_on_wire
    assert l32[0].bytes_on_wire <= l32[0].evaluator_bytes + 200 * l32[0].messages  # headers only on dense maps
    assert math.isclose(float(r8[0].scores.sum()), float(r32[0].scores.sum()), rel_tol=0.2)
