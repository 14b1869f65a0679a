"""When2com (``bm2cp.models.comm.when2com`` + ``bm2cp.models.fusion.when2com``): the handshake against a float64
reference, test-time pruning and what it sends, the fusion's weighted sum, the whole model with 1, 2 and 5
agents, agents without features and padding, the warp of a collaborator's cells, and a tiny overfit."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import torch

from bm2cp.errors import ConfigError
from bm2cp.models.comm.when2com import When2comCommunication
from bm2cp.models.fusion.when2com import When2comFusion
from bm2cp.models.parts import AgentContext, AgentFeatures, BEVGridSpec
from bm2cp.models.zoo import build_model

from collab_probe import assert_learns, cell_of, collaborator_pose, ego_cell_of_collaborator_cell, fused_change
from models_synth import SMALL, agents_batch, make_batch, make_sample, overfit_frames, packaged_experiment

GRID = BEVGridSpec(pc_range=(-6.4, -3.2, -3.0, 6.4, 3.2, 1.0), voxel_size=(0.8, 0.8, 4.0))  # 16 x 8 cells
SMALL_W2C = {**SMALL, "fusion": {"when2com": {"encoder_channels": [16, 8], "encoder_strides": [2, 2],
                                              "mlp_hidden": [32], "key_size": 16}}}


def _comm(**kw) -> When2comCommunication:
    torch.manual_seed(0)
    args = dict(channels=6, map_shape=GRID.shape, query_size=4, key_size=8, mlp_hidden=(12,),
                encoder_channels=(8, 4), encoder_strides=(1, 2))
    return When2comCommunication(**(args | kw)).double()


def _features(agents: int, *, valid=None, seed=0) -> AgentFeatures:
    g = torch.Generator().manual_seed(seed)
    bev = torch.relu(torch.randn(agents, 6, GRID.ny, GRID.nx, generator=g, dtype=torch.float64))
    valid = torch.ones(agents, dtype=torch.bool) if valid is None else torch.tensor(valid)
    return AgentFeatures(bev=bev * valid.view(-1, 1, 1, 1), grid=GRID, valid=valid,
                         occupancy=torch.ones(agents, 1, GRID.ny, GRID.nx, dtype=torch.float64))


def _run(comm, feats, record_len):
    return comm(feats, record_len=torch.tensor(record_len), to_ego=torch.eye(4).repeat(feats.num_agents, 1, 1),
                confidence=None)


def test_handshake_matches_float64_reference():
    comm = _comm().eval()
    feats = _features(4, valid=[True, True, False, True])
    out = _run(comm, feats, [4])
    with torch.no_grad():
        code = comm.encoder(feats.bev).flatten(1)
        keys, query = comm.key_net(code), comm.query_net(code[:1])[0]
        scores = keys @ (comm.general.weight @ query + comm.general.bias)  # s_j = k_j^T W q_0
        att = torch.softmax(scores[[0, 1, 3]], dim=0)
    expect = torch.zeros(4, dtype=torch.float64)
    expect[[0, 1, 3]] = att * (att > 0.2)
    assert torch.allclose(out.agent_weights, expect, atol=1e-12)
    msgs = out.messages[0]
    requests = [m for m in msgs if m.kind == "request"]
    matches = [m for m in msgs if m.kind == "match"]
    assert [(m.sender, m.receiver) for m in requests] == [(0, 1), (0, 3)]  # the invalid agent 2 is not asked
    assert all(torch.equal(m.values, query) for m in requests)
    assert [(m.sender, m.receiver) for m in matches] == [(1, 0), (3, 0)]
    assert torch.allclose(torch.cat([m.values for m in matches]), scores[[1, 3]], atol=1e-12)
    assert all(m.num_elements == 4 for m in requests) and all(m.num_elements == 1 for m in matches)


def test_pruned_collaborators_send_no_map_and_are_not_counted():
    comm = _comm()
    with torch.no_grad():
        comm.general.weight.mul_(40.0)  # a peaked softmax: some agents far below 0.2, one above
    feats = _features(5, seed=3)
    rl = [5]
    comm.eval()
    comm.prune_threshold = 0.0
    soft = _run(comm, feats, rl).agent_weights
    comm.prune_threshold = 0.2
    out = _run(comm, feats, rl)
    kept = [j for j in range(1, 5) if soft[j] > 0.2]
    pruned = [j for j in range(1, 5) if soft[j] <= 0.2]
    assert kept and pruned  # the seed gives both
    assert torch.allclose(out.agent_weights, soft * (soft > 0.2))
    bev = [m for m in out.messages[0] if m.kind == "bev"]
    assert [m.sender for m in bev] == kept
    assert (out.mask[pruned] == 0).all() and (out.mask[[0] + kept] == 1).all()
    c, ny, nx = feats.bev.shape[1:]
    # requests, matches, maps
    assert sum(m.num_elements for m in out.messages[0]) == 4 * (4 + 1) + len(kept) * c * ny * nx
    comm.train()  # training stays soft and every collaborator sends
    trained = _run(comm, feats, rl)
    assert [m.sender for m in trained.messages[0] if m.kind == "bev"] == [1, 2, 3, 4]
    assert torch.allclose(trained.agent_weights.sum(), torch.tensor(1.0, dtype=torch.float64))


def test_fusion_is_the_weighted_sum_per_sample():
    g = torch.Generator().manual_seed(0)
    x = torch.randn(5, 3, 4, 6, generator=g, dtype=torch.float64)
    w = torch.tensor([0.5, 0.3, 0.2, 1.0, 0.0], dtype=torch.float64)
    ctx = AgentContext(is_infrastructure=torch.zeros(5, dtype=torch.bool), time_delay=torch.zeros(5, dtype=torch.long),
                       agent_weights=w)
    out = When2comFusion(channels=3)(x, torch.ones(5, 1, 4, 6, dtype=torch.float64), torch.tensor([3, 2]), context=ctx)
    assert torch.allclose(out[0], 0.5 * x[0] + 0.3 * x[1] + 0.2 * x[2]) and torch.allclose(out[1], x[3])
    with pytest.raises(ValueError, match="weights"):
        When2comFusion(channels=3)(x, torch.ones(5, 1, 4, 6), torch.tensor([5]),
                                   context=AgentContext(is_infrastructure=ctx.is_infrastructure, time_delay=ctx.time_delay))


@pytest.mark.parametrize("agents", [1, 2, 5])
def test_model_forward_backward(agents):
    torch.manual_seed(0)
    batch = agents_batch(agents, extent=(15.0, 6.5))
    model = build_model("when2com", SMALL_W2C).train()
    out = model(batch)
    loss = model.loss(out, batch)
    assert torch.isfinite(loss.total) and loss.total > 0
    loss.total.backward()
    comm_grads = {n: p.grad for n, p in model.communication.named_parameters()}
    if agents > 1:  # the weights depend on keys and queries only through a softmax over two or more agents
        # The key net's last bias b adds q^T W b to every agent's score alike, which the softmax cancels: its
        # true gradient is 0 (float rounding leaves 0 or ~1e-9), so it is left out of the check.
        shift_invariant = {"key_net.2.bias"}
        assert isinstance(model.communication.key_net[-1], torch.nn.Linear) and len(model.communication.key_net) == 3
        assert all(g is not None and torch.isfinite(g).all() and g.abs().sum() > 0
                   for n, g in comm_grads.items() if n not in shift_invariant)
    handshake = [(kind, sender) for j in range(1, agents) for kind, sender in (("request", 0), ("match", j))]
    maps = [("bev", j) for j in range(1, agents)]  # training: every collaborator sends
    assert [(m.kind, m.sender) for m in out.messages[0]] == handshake + maps and out.messages[1] == []


def test_agents_without_features_and_other_samples_change_nothing():
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    s0 = make_sample(rng, num_agents=3, num_boxes=3, extent=(15.0, 6.5), no_lidar_agents=(2,))
    s1 = make_sample(rng, num_agents=4, num_boxes=2, extent=(15.0, 6.5))
    model = build_model("when2com", SMALL_W2C).eval()
    fused = []
    model.fusion.register_forward_hook(lambda mod, args, out: fused.append(out))
    with torch.no_grad():
        alone = model(make_batch([s0]))
        both = model(make_batch([s0, s1]))
    assert [m.sender for m in alone.messages[0] if m.kind == "match"] == [1]  # agent 2 has no LiDAR
    assert all(m.receiver != 2 and m.sender != 2 for m in alone.messages[0])
    assert torch.allclose(fused[1][0], fused[0][0], atol=1e-5)


def test_collaborator_cells_land_on_the_ego_cells():
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=2, num_boxes=3, extent=(15.0, 6.5))])
    batch.to_ego[1] = collaborator_pose()
    model = build_model("when2com", {**SMALL_W2C, "fusion": {"when2com": {
        **SMALL_W2C["fusion"]["when2com"], "prune_threshold": 0.0}}})  # keep the link to see its cells
    grid = model.head.grid
    src = cell_of(grid, 2.0, -6.0)
    change = fused_change(model, batch, row=1, cell=src)[0]
    dst = ego_cell_of_collaborator_cell(grid, *src)
    assert change[dst] == change.max() and change[dst] > 5 * change.median()


def test_config_section_is_typed_and_strict():
    model = build_model("when2com", {"scale": "lite"})
    assert model.communication.code_size == 16 * 8 * 16  # 64 x 128 map, three stride-2 convs, 16 channels
    assert model.communication.prune_threshold == 0.2
    with pytest.raises(ConfigError, match="unknown key"):
        build_model("when2com", {"fusion": {"when2com": {"threshold": 0.3}}})
    with pytest.raises(ConfigError, match="equal lengths"):
        build_model("when2com", {"fusion": {"when2com": {"encoder_strides": [1, 2]}}})


def test_overfits_synthetic_frames():
    torch.manual_seed(0)
    batch = overfit_frames()
    model = build_model("when2com", copy.deepcopy(SMALL_W2C))
    assert_learns(model, batch, steps=80)


@pytest.mark.parametrize("name", ["lite-when2com", "full-when2com-opv2v", "full-when2com-dair"])
def test_packaged_experiments_build(name):
    cfg = packaged_experiment(name, "when2com")
    assert cfg.model.name == "when2com"
    if name.startswith("lite"):  # the full models hold the field's 100 M+ weight MLPs: built on a GPU only
        model = build_model(cfg.model.name, cfg.model.params)
        assert isinstance(model.fusion, When2comFusion)
