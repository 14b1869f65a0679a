"""The detector split per agent (models/agent_split.py) computes what the joint forward computes."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from bm2cp.models.agent_split import (
    check_splittable, collaborator_messages, depth_messages, ego_output, ego_transmit, without_sensors,
)
from bm2cp.models.select import select_agents
from bm2cp.models.zoo import build_model
from tests.models.models_synth import TINY, add_front_cameras, make_batch, make_sample


def _setup(name: str, agents: int = 3, seed: int = 0):
    torch.manual_seed(0)
    model = build_model(name, dict(TINY)).eval()
    batch = make_batch([make_sample(np.random.default_rng(seed), num_agents=agents, num_boxes=3)])
    if model.camera_encoder is not None:
        batch = add_front_cameras(batch, seed=seed)
    return model, batch


def _split_run(model, batch, present=None):
    n = int(batch.record_len[0])
    depth = [m for row in range(n) for m in depth_messages(model, batch, row)]
    sent = [m for row in range(1, n) for m in collaborator_messages(model, batch, row, depth)]
    own = ego_transmit(model, batch, depth)
    out, view = ego_output(model, batch, own, list(range(1, n)) if present is None else present, sent + depth)
    return model.postprocess(out, view)[0], sent, depth


def _same_messages(got, expected):
    key = lambda m: (m.sender, m.receiver, m.kind)  # noqa: E731
    got, expected = sorted(got, key=key), sorted(expected, key=key)
    assert [key(m) for m in got] == [key(m) for m in expected]
    for g, e in zip(got, expected):
        assert (g.indices is None) == (e.indices is None)
        if g.indices is not None:
            assert torch.equal(g.indices, e.indices)
        torch.testing.assert_close(g.values, e.values, rtol=1e-5, atol=1e-5)
        torch.testing.assert_close(g.transform, e.transform)


@pytest.mark.parametrize("name", ["no_fusion", "early", "late", "attention", "where2comm", "v2vnet", "bm2cp"])
def test_agents_computed_alone_send_and_detect_what_the_joint_forward_does(name: str) -> None:
    model, batch = _setup(name)
    with torch.no_grad():
        joint_sent = model.transmit(batch)
        expected = model.postprocess(model.receive(batch, joint_sent), batch)[0]
        got, sent, depth = _split_run(model, batch)
    _same_messages(sent + depth, joint_sent.messages[0])
    if name == "bm2cp":
        assert {m.kind for m in depth} == {"depth"} and len(depth) > 0  # the first round carried depth
    np.testing.assert_allclose(got.boxes.numpy(), expected.boxes.numpy(), rtol=1e-4, atol=1e-4)
    np.testing.assert_allclose(got.scores.numpy(), expected.scores.numpy(), rtol=1e-4, atol=1e-4)


def test_a_missing_collaborator_is_the_model_without_that_agent() -> None:
    model, batch = _setup("bm2cp", agents=4, seed=2)
    with torch.no_grad():
        kept = select_agents(batch, [0, 2, 3], record_len=[3])
        expected = model.postprocess(model(kept), kept)[0]
        # Agent 1 is gone: it sends nothing in either round and its row is not fused.
        n = 4
        depth = [m for row in (0, 2, 3) for m in depth_messages(model, batch, row) if m.receiver != 1]
        sent = [m for row in (2, 3) for m in collaborator_messages(model, batch, row, depth)]
        out, view = ego_output(model, batch, ego_transmit(model, batch, depth), [2, 3], sent)
        got = model.postprocess(out, view)[0]
    assert n == int(batch.record_len[0])
    np.testing.assert_allclose(got.boxes.numpy(), expected.boxes.numpy(), rtol=1e-4, atol=1e-4)
    np.testing.assert_allclose(got.scores.numpy(), expected.scores.numpy(), rtol=1e-4, atol=1e-4)


def test_a_collaborator_reads_none_of_the_egos_sensors() -> None:
    model, batch = _setup("bm2cp")
    view = without_sensors(batch, [0])
    assert view.points[0] is None and not bool(view.has_lidar[0]) and not bool(view.has_camera[0])
    assert float(view.cameras.images[0].abs().sum()) == 0.0 and torch.equal(view.to_ego, batch.to_ego)
    assert batch.points[0] is not None  # the input is not changed
    # Changing the ego's points and images does not change what a collaborator sends it.
    other = without_sensors(batch, [])
    other.points[0] = other.points[0] + 1.0
    other.cameras.images[0] += 0.5
    with torch.no_grad():
        a = collaborator_messages(model, batch, 1)
        b = collaborator_messages(model, other, 1)
    _same_messages(a, b)


def test_when2com_is_refused_and_rows_are_checked() -> None:
    model, batch = _setup("when2com")
    with pytest.raises(ValueError, match="handshake"):
        check_splittable(model)
    check_splittable(_setup("where2comm")[0])
    with pytest.raises(ValueError, match="ego"):
        collaborator_messages(_setup("attention")[0], batch, 0)
