"""V2X-ViT (``bm2cp.models.fusion.v2xvit``): HMSA and window attention against float64 per-cell / per-window
references, the delay encoding, vehicle vs RSU projections, the delay's effect, padding and silent agents, the
whole model with 1, 2 and 5 agents, the warp of a collaborator's cells, and a tiny overfit."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import torch

from bm2cp.errors import ConfigError
from bm2cp.models.fusion.v2xvit import (HeteroAgentAttention, MultiScaleWindowAttention, V2XViTFusion,
                                        WindowAttention, delay_encoding)
from bm2cp.models.parts import AgentContext
from bm2cp.models.zoo import build_model

from collab_probe import assert_learns, cell_of, collaborator_pose, ego_cell_of_collaborator_cell, fused_change
from models_synth import SMALL, agents_batch, make_batch, make_sample, overfit_frames, packaged_experiment

#: SMALL (48 x 24 cells) with 24 channels and a narrow V2X-ViT: keeps the model tests fast.
NARROW = copy.deepcopy(SMALL)
NARROW["backbone"]["upsample_filters"] = [8, 8, 8]
NARROW["fusion"] = {"v2xvit": {"depth": 1, "heads": 2, "dim_head": 8, "windows": [2, 4, 8], "window_heads": [2, 2, 1],
                               "window_dim_heads": [4, 8, 16], "dropout": 0.0}}


def reference_hmsa(att: HeteroAgentAttention, x, keep, types):
    """HMSA one cell and one receiving agent at a time, with the edge type looked up per pair."""
    b, l, h, w, c = x.shape
    m, d = att.heads, att.dim_head
    out = torch.zeros_like(x)
    for bi in range(b):
        for yi in range(h):
            for xi in range(w):
                tok = x[bi, :, yi, xi]
                ts = [int(t) for t in types[bi]]
                q = [att.q[ts[j]](tok[j]).view(m, d) for j in range(l)]
                k = [att.k[ts[j]](tok[j]).view(m, d) for j in range(l)]
                v = [att.v[ts[j]](tok[j]).view(m, d) for j in range(l)]
                for i in range(l):
                    heads = []
                    for hd in range(m):
                        s = torch.stack([q[i][hd] @ att.w_att[2 * ts[i] + ts[j], hd] @ k[j][hd] for j in range(l)])
                        s = (s / math.sqrt(d)).masked_fill(~keep[bi, :, yi, xi], float("-inf"))
                        a = torch.softmax(s, 0)
                        heads.append(sum(a[j] * (v[j][hd] @ att.w_msg[2 * ts[i] + ts[j], hd]) for j in range(l)))
                    out[bi, i, yi, xi] = att.out[ts[i]](torch.cat(heads))
    return out


def test_hmsa_matches_per_cell_reference():
    torch.manual_seed(0)
    att = HeteroAgentAttention(channels=6, heads=2, dim_head=3, dropout=0.0).double().eval()
    x = torch.randn(2, 3, 2, 3, 6, dtype=torch.float64)
    keep = torch.rand(2, 3, 2, 3) > 0.4
    keep[:, 0] = True
    types = torch.tensor([[0, 1, 1], [0, 0, 1]])
    with torch.no_grad():
        assert torch.allclose(att(x, keep, types), reference_hmsa(att, x, keep, types), atol=1e-10)
        vehicles = torch.zeros_like(types)
        assert torch.allclose(att(x, keep, vehicles), reference_hmsa(att, x, keep, vehicles), atol=1e-10)


def reference_window(att: WindowAttention, x):
    """One window at a time over its real cells only (padding is never a key), bias from explicit offsets."""
    n, h, w, c = x.shape
    p, m, d = att.window, att.heads, att.dim_head
    table = att.bias_table.view(2 * p - 1, 2 * p - 1)
    out = torch.zeros_like(x)
    for ni in range(n):
        for y0 in range(0, h, p):
            for x0 in range(0, w, p):
                cells = [(y, xx) for y in range(y0, min(y0 + p, h)) for xx in range(x0, min(x0 + p, w))]
                t = torch.stack([x[ni, y, xx] for y, xx in cells])
                q, k, v = att.qkv(t).view(len(cells), 3, m, d).unbind(1)
                bias = torch.stack([torch.stack([table[a[0] - b_[0] + p - 1, a[1] - b_[1] + p - 1] for b_ in cells])
                                    for a in cells])
                heads = [torch.softmax(q[:, hd] @ k[:, hd].T / math.sqrt(d) + bias, 1) @ v[:, hd] for hd in range(m)]
                o = att.out(torch.cat(heads, 1))
                for (y, xx), val in zip(cells, o):
                    out[ni, y, xx] = val
    return out


@pytest.mark.parametrize("shape", [(4, 8), (5, 7)])
def test_window_attention_matches_per_window_reference(shape):
    torch.manual_seed(0)
    att = WindowAttention(channels=6, heads=2, dim_head=3, window=4, dropout=0.0).double().eval()
    with torch.no_grad():
        att.bias_table.normal_()  # a visible bias, so a wrong lookup shows
        x = torch.randn(2, *shape, 6, dtype=torch.float64)
        assert torch.allclose(att(x), reference_window(att, x), atol=1e-10)


def test_split_attention_merges_the_branches_per_channel():
    torch.manual_seed(0)
    ms = MultiScaleWindowAttention(channels=4, windows=[2, 4], heads=[1, 2], dim_heads=[4, 2], dropout=0.0).double()
    x = torch.randn(3, 4, 6, 4, dtype=torch.float64)
    with torch.no_grad():
        ys = [branch(x) for branch in ms.branches]
        gate = torch.softmax(ms.split((ys[0] + ys[1]).mean(dim=(1, 2))).view(3, 2, 4), dim=1)
        expect = ys[0] * gate[:, 0, None, None] + ys[1] * gate[:, 1, None, None]
        assert torch.allclose(ms(x), expect, atol=1e-12)


def test_delay_encoding_is_the_scaled_sinusoid():
    enc = delay_encoding(torch.tensor([0.0, 4.0], dtype=torch.float64), 6)
    for row, pos in zip(enc, (0.0, 4.0)):
        for i in range(3):
            freq = 10000.0 ** (-2 * i / 6)
            assert math.isclose(row[2 * i].item(), math.sin(pos * freq) / math.sqrt(6), abs_tol=1e-12)
            assert math.isclose(row[2 * i + 1].item(), math.cos(pos * freq) / math.sqrt(6), abs_tol=1e-12)


def _fusion(**kw) -> V2XViTFusion:
    torch.manual_seed(0)
    args = dict(channels=8, depth=2, heads=2, dim_head=4, windows=(2, 4), window_heads=(2, 1), window_dim_heads=(4, 8),
                dropout=0.0)
    return V2XViTFusion(**(args | kw)).double().eval()


def _ctx(infra, delay):
    return AgentContext(is_infrastructure=torch.tensor(infra), time_delay=torch.tensor(delay))


def _inputs(a=2, seed=0):
    g = torch.Generator().manual_seed(seed)
    return torch.randn(a, 8, 4, 6, generator=g, dtype=torch.float64), torch.ones(a, 1, 4, 6, dtype=torch.float64)


def test_vehicle_and_rsu_take_different_projections():
    f = _fusion()
    x, m = _inputs()
    rl = torch.tensor([2])
    with torch.no_grad():
        vehicle = f(x, m, rl, context=_ctx([False, False], [0, 0]))
        rsu = f(x, m, rl, context=_ctx([False, True], [0, 0]))
        assert (vehicle - rsu).abs().max() > 1e-3
        for layer in f.layers:  # infrastructure weights := vehicle weights, every edge := vehicle-vehicle
            att = layer.agents
            for group in (att.q, att.k, att.v, att.out):
                group[1].load_state_dict(group[0].state_dict())
            att.w_att[1:] = att.w_att[0]
            att.w_msg[1:] = att.w_msg[0]
        assert torch.allclose(f(x, m, rl, context=_ctx([False, True], [0, 0])), vehicle, atol=1e-12)


def test_delay_changes_the_output_through_the_encoding():
    f = _fusion()
    x, m = _inputs()
    rl = torch.tensor([2])
    with torch.no_grad():
        now = f(x, m, rl, context=_ctx([False, False], [0, 0]))
        late = f(x, m, rl, context=_ctx([False, False], [0, 3]))
        assert (now - late).abs().max() > 1e-3
        f.dpe.weight.zero_()
        f.dpe.bias.zero_()
        assert torch.allclose(f(x, m, rl, context=_ctx([False, False], [0, 0])),
                              f(x, m, rl, context=_ctx([False, False], [0, 3])), atol=1e-12)


def test_other_samples_and_silent_agents_change_nothing():
    f = _fusion()
    x, m = _inputs(2)
    m[1, :, :2] = 0.0  # the collaborator sees half the map
    with torch.no_grad():
        alone = f(x, m, torch.tensor([2]), context=_ctx([False, True], [0, 1]))
        other, om = _inputs(3, seed=1)
        batched = f(torch.cat([x, 1e3 * other]), torch.cat([m, om]), torch.tensor([2, 3]),
                    context=_ctx([False, True, False, True, False], [0, 1, 0, 2, 2]))
        assert torch.allclose(batched[0], alone[0], atol=1e-9)
        silent = f(torch.cat([x, other[:1]]), torch.cat([m, torch.zeros_like(m[:1])]), torch.tensor([3]),
                   context=_ctx([False, True, True], [0, 1, 4]))
        assert torch.allclose(silent, alone, atol=1e-9)


@pytest.mark.parametrize("agents", [1, 2, 5])
def test_model_forward_backward(agents):
    torch.manual_seed(0)
    batch = agents_batch(agents, extent=(15.0, 6.5))
    if agents > 1:
        batch.is_infrastructure[agents - 1] = True
        batch.time_delay[1:agents] = 2
    params = copy.deepcopy(NARROW)
    params["fusion"]["v2xvit"]["depth"] = 2  # an RSU's own output reaches the ego through a second layer
    model = build_model("v2xvit", params).train()
    out = model(batch)
    loss = model.loss(out, batch)
    assert torch.isfinite(loss.total) and loss.total > 0
    loss.total.backward()
    grads = {n: p.grad for n, p in model.fusion.named_parameters()}
    if agents == 1:  # no RSU: its projections are unused; one agent per cell: HMSA's softmax is constant
        unused = ("agents.v.1.", "agents.out.1.", "w_att", "agents.q.", "agents.k.")
    else:  # the last layer's output is read at the ego only: an RSU receiver's query / output go nowhere
        unused = ("layers.1.agents.q.1.", "layers.1.agents.out.1.")
    assert all(grads[n] is None or grads[n].abs().sum() == 0 for n in grads if any(u in n for u in unused))
    grads = {n: g for n, g in grads.items() if not any(u in n for u in unused)}
    assert all(g is not None and torch.isfinite(g).all() and g.abs().sum() > 0 for g in grads.values()), \
        [n for n, g in grads.items() if g is None or g.abs().sum() == 0]
    assert [m.sender for m in out.messages[0]] == list(range(1, agents)) and out.messages[1] == []


def test_detector_passes_the_batch_types_and_delays():
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=2, num_boxes=3, extent=(15.0, 6.5))])
    model = build_model("v2xvit", NARROW).eval()
    with torch.no_grad():
        base = model(batch).head.cls_logits
        batch.is_infrastructure[1] = True
        rsu = model(batch).head.cls_logits
        batch.time_delay[1] = 2
        late = model(batch).head.cls_logits
    assert (base - rsu).abs().max() > 1e-4 and (rsu - late).abs().max() > 1e-4


def test_collaborator_cells_land_on_the_ego_cells():
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=2, num_boxes=3, extent=(15.0, 6.5))])
    batch.to_ego[1] = collaborator_pose()
    model = build_model("v2xvit", NARROW)
    grid = model.head.grid
    src = cell_of(grid, 2.0, -6.0)
    change = fused_change(model, batch, row=1, cell=src)[0]
    dst = ego_cell_of_collaborator_cell(grid, *src)
    assert change[dst] == change.max() and change[dst] > 5 * change.median()


def test_config_section_is_typed_and_strict():
    model = build_model("v2xvit", {"scale": "lite"})
    layer = model.fusion.layers[0]
    assert len(model.fusion.layers) == 1 and layer.agents.heads * layer.agents.dim_head == 96
    assert [b.window for b in layer.windows.branches] == [4, 16]  # lite: the CPU cost (pointpillars_lite.yaml)
    assert [b.heads * b.dim_head for b in layer.windows.branches] == [48, 48]
    full = build_model("v2xvit", {"scale": "full"}).fusion
    assert len(full.layers) == 3 and [b.window for b in full.layers[0].windows.branches] == [4, 8, 16]
    with pytest.raises(ConfigError, match="unknown key"):
        build_model("v2xvit", {"fusion": {"v2xvit": {"window": 4}}})
    with pytest.raises(ConfigError, match="equal"):
        build_model("v2xvit", {"fusion": {"v2xvit": {"windows": [4, 8, 16]}}})


def test_overfits_synthetic_frames():
    torch.manual_seed(0)
    batch = overfit_frames()
    batch.is_infrastructure[1::2] = True
    batch.time_delay[1::2] = 1
    model = build_model("v2xvit", copy.deepcopy(NARROW))
    assert_learns(model, batch, steps=55)


@pytest.mark.parametrize("name", ["lite-v2xvit", "full-v2xvit-opv2v", "full-v2xvit-dair"])
def test_packaged_experiments_build(name):
    cfg = packaged_experiment(name, "v2xvit")
    model = build_model(cfg.model.name, cfg.model.params)
    assert isinstance(model.fusion, V2XViTFusion)
