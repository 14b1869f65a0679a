"""V2VNet (``bm2cp.models.fusion.v2vnet``): the GNN against a pairwise float64 reference, agents of other
samples and agents without data, the whole model with 1, 2 and 5 agents, the warp of a collaborator's cells,
and a tiny overfit."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import torch

from bm2cp.errors import ConfigError
from bm2cp.models.fusion.v2vnet import V2VNetFusion
from bm2cp.models.zoo import build_model

from collab_probe import (
    assert_dense_messages, assert_learns, cell_of, collaborator_pose, ego_cell_of_collaborator_cell, fused_change,
)
from models_synth import (
    SMALL, TINY, agents_batch, fusion_inputs, make_batch, make_sample, overfit_frames, packaged_experiment,
)

#: SMALL (48 x 24 cells) with 24 channels: the GRU's convolutions dominate the cost, 4x less than at 48.
NARROW = copy.deepcopy(SMALL)
NARROW["backbone"]["upsample_filters"] = [8, 8, 8]


def reference(f: V2VNetFusion, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
    """OpenCOOD's loop (every receiver i, every sender j, Conv3x3([h_j; h_i]) * M_j), masked mean, a true GRU
    for every node each round, per-cell linear on the ego's state."""
    outs, start = [], 0
    for n in record_len.tolist():
        h = list(features[start:start + n])
        m = mask[start:start + n].clone()
        m[0] = 1.0
        for _ in range(f.rounds):
            new = []
            for i in range(n):
                msgs = [f.message(torch.cat([h[j], h[i]])[None])[0] * m[j] for j in range(n)]
                agg = torch.stack(msgs).sum(0) / m.sum(0)
                g = f.gru
                r, z = torch.sigmoid(g.gates(torch.cat([agg, h[i]])[None])[0]).chunk(2)
                c = torch.tanh(g.candidate(torch.cat([agg, r * h[i]])[None])[0])
                new.append((1 - z) * h[i] + z * c)
            h = new
        outs.append(f.out(h[0][None])[0])
        start += n
    return torch.stack(outs)


@pytest.mark.parametrize("rounds", [1, 2, 3])
def test_matches_pairwise_reference(rounds):
    torch.manual_seed(0)
    f = V2VNetFusion(channels=6, rounds=rounds).double()
    x, m, rl = fusion_inputs([3, 1, 2], height=7, width=9)
    with torch.no_grad():
        assert torch.allclose(f(x, m, rl), reference(f, x, m, rl), atol=1e-10)


def test_other_samples_and_agents_without_data_change_nothing():
    torch.manual_seed(0)
    f = V2VNetFusion(channels=6).double()
    x, m, _ = fusion_inputs([2], height=7, width=9)
    with torch.no_grad():
        alone = f(x, m, torch.tensor([2]))
        g, gm, _ = fusion_inputs([5], height=7, width=9, seed=1)
        batched = f(torch.cat([x, 1e3 * g]), torch.cat([m, gm]), torch.tensor([2, 5]))
        assert torch.allclose(batched[0], alone[0], atol=1e-10)
        # A collaborator that sent nothing (mask 0 everywhere) with garbage features is ignored.
        silent = f(torch.cat([x, 1e3 * g[:1]]), torch.cat([m, torch.zeros_like(m[:1])]), torch.tensor([3]))
        assert torch.allclose(silent, alone, atol=1e-10)
        # The ego's mask is taken as all ones whatever is passed.
        m0 = m.clone()
        m0[0] = 0
        assert torch.allclose(f(x, m0, torch.tensor([2])), alone, atol=1e-10)


@pytest.mark.parametrize("agents", [1, 2, 5])
def test_model_forward_backward(agents):
    torch.manual_seed(0)
    batch = agents_batch(agents)
    model = build_model("v2vnet", {"scale": "lite", **TINY}).train()
    out = model(batch)
    loss = model.loss(out, batch)
    assert torch.isfinite(loss.total) and loss.total > 0
    loss.total.backward()
    grads = {n: p.grad for n, p in model.fusion.named_parameters()}
    assert all(g is not None and torch.isfinite(g).all() and g.abs().sum() > 0 for g in grads.values())
    assert_dense_messages(model, out, agents=agents)


def test_collaborator_cells_land_on_the_ego_cells_in_view_only():
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=2, num_boxes=3)])
    batch.to_ego[1] = collaborator_pose()
    model = build_model("v2vnet", {"scale": "lite", **TINY})
    grid = model.head.grid
    src = cell_of(grid, 2.0, -6.0)
    dst = ego_cell_of_collaborator_cell(grid, *src)
    change = fused_change(model, batch, row=1, cell=src)[0]
    assert change[dst] > 0
    # Receptive field: 2 rounds x (message conv + GRU gate conv + candidate conv), 3x3 each: 6 cells.
    iy, ix = torch.meshgrid(torch.arange(grid.ny), torch.arange(grid.nx), indexing="ij")
    far = torch.maximum((iy - dst[0]).abs(), (ix - dst[1]).abs()) > 6
    assert (change[far] == 0).all() and (change[~far] > 0).sum() > 20
    # A collaborator cell that falls outside the ego's range changes nothing.
    outside = cell_of(grid, 28.0, -6.0)  # -> ego (10, 29.6): beyond y_max 16
    assert (fused_change(model, batch, row=1, cell=outside) == 0).all()


def test_config_section_is_typed_and_strict():
    model = build_model("v2vnet", {"scale": "lite", **TINY, "fusion": {"v2vnet": {"rounds": 3}}})
    assert model.fusion.rounds == 3
    assert build_model("v2vnet", {"scale": "full"}).fusion.rounds == 2
    with pytest.raises(ConfigError, match="unknown key"):
        build_model("v2vnet", {"fusion": {"v2vnet": {"iterations": 2}}})
    with pytest.raises(ConfigError, match="rounds"):
        build_model("v2vnet", {"fusion": {"v2vnet": {"rounds": 0}}})


def test_overfits_synthetic_frames():
    torch.manual_seed(0)
    batch = overfit_frames()
    model = build_model("v2vnet", NARROW)
    assert_learns(model, batch, steps=70)


@pytest.mark.parametrize("name", ["lite-v2vnet", "full-v2vnet-opv2v", "full-v2vnet-dair"])
def test_packaged_experiments_build(name):
    cfg = packaged_experiment(name, "v2vnet")
    model = build_model(cfg.model.name, cfg.model.params)
    # lite: K = 1 (pointpillars_lite.yaml, the CPU cost); full: the field's K = 2
    assert isinstance(model.fusion, V2VNetFusion) and model.fusion.rounds == (1 if name.startswith("lite") else 2)
