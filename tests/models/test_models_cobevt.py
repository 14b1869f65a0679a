"""CoBEVT (``bm2cp.models.fusion.cobevt``): window / grid attention against a per-window float64 reference,
padding of the map and of agents, the whole model with 1, 2 and 5 agents, the warp of a collaborator's cells,
and a tiny overfit."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import torch

from bm2cp.errors import ConfigError
from bm2cp.models.fusion.cobevt import CoBEVTFusion, WindowAttention3D, merge, partition
from bm2cp.models.zoo import build_model

from collab_probe import (
    assert_dense_messages, assert_learns, cell_of, collaborator_pose, ego_cell_of_collaborator_cell, fused_change,
)
from models_synth import SMALL, agents_batch, make_batch, make_sample, overfit_frames, packaged_experiment

#: SMALL (48 x 24 cells) with 24 channels, 3 heads of 8: keeps the attention tests fast.
NARROW = copy.deepcopy(SMALL)
NARROW["backbone"]["upsample_filters"] = [8, 8, 8]
NARROW["fusion"] = {"cobevt": {"dim_head": 8}}


def reference_attention(att: WindowAttention3D, x: torch.Tensor, keep: torch.Tensor, *, dilated: bool) -> torch.Tensor:
    """One attention step on (B, A, H, W, C), one window (or dilated grid group) at a time, with the relative
    position bias looked up from explicit (agent, row, column) offsets."""
    b, a, h, w, c = x.shape
    p, heads = att.window, att.heads
    table = att.bias_table.view(2 * att.max_agents - 1, 2 * p - 1, 2 * p - 1, heads)
    out = x.clone()
    for bi in range(b):
        for gy in range(h // p):
            for gx in range(w // p):
                cells = [((i * (h // p) + gy) if dilated else (gy * p + i), (j * (w // p) + gx) if dilated else (gx * p + j))
                         for i in range(p) for j in range(p)]
                toks = [(ag, i, j, r, col) for ag in range(a) for (i, j), (r, col) in
                        zip([(i, j) for i in range(p) for j in range(p)], cells)]
                t = torch.stack([x[bi, ag, r, col] for ag, _, _, r, col in toks])
                k_ok = torch.tensor([bool(keep[bi, ag, r, col]) for ag, _, _, r, col in toks])
                q, k, v = att.qkv(att.norm(t)).chunk(3, dim=-1)
                d = c // heads
                heads_out = []
                for hd in range(heads):
                    s = q[:, hd * d:(hd + 1) * d] @ k[:, hd * d:(hd + 1) * d].T / d ** 0.5
                    bias = torch.stack([torch.stack([table[u[0] - v_[0] + att.max_agents - 1, u[1] - v_[1] + p - 1,
                                                           u[2] - v_[2] + p - 1, hd] for v_ in toks]) for u in toks])
                    s = (s + bias).masked_fill(~k_ok[None], float("-inf"))
                    heads_out.append(torch.softmax(s, dim=1) @ v[:, hd * d:(hd + 1) * d])
                o = t + att.proj(torch.cat(heads_out, dim=1))
                for (ag, _, _, r, col), val in zip(toks, o):
                    out[bi, ag, r, col] = val
    return out


@pytest.mark.parametrize("dilated", [False, True])
def test_attention_matches_per_window_reference(dilated):
    torch.manual_seed(0)
    att = WindowAttention3D(channels=8, dim_head=4, window=2, max_agents=3, dropout=0.0).double().eval()
    with torch.no_grad():
        att.bias_table.normal_()  # a visible bias, so a wrong lookup shows
    x = torch.randn(2, 2, 4, 6, 8, dtype=torch.float64)
    keep = torch.rand(2, 2, 4, 6) > 0.3
    keep[:, 0] = True
    with torch.no_grad():
        t = partition(x, 2, dilated=dilated)
        k = partition(keep.unsqueeze(-1), 2, dilated=dilated).squeeze(-1)
        ours = merge(att(t, k), x.shape, 2, dilated=dilated)
        assert torch.allclose(ours, reference_attention(att, x, keep, dilated=dilated), atol=1e-10)
    assert torch.equal(merge(t, x.shape, 2, dilated=dilated), x)


def _fusion(**kw):
    torch.manual_seed(0)
    return CoBEVTFusion(channels=8, dim_head=4, window=4, depth=2, **kw).double().eval()


def test_map_padding_matches_a_divisible_map():
    """A 6 x 10 map is padded to 8 x 12; the padded cells are never keys, so the output on the real cells equals
    that of the 8 x 12 map whose extra cells are masked out (with any content)."""
    f = _fusion()
    g = torch.Generator().manual_seed(0)
    x = torch.randn(2, 8, 6, 10, generator=g, dtype=torch.float64)
    m = torch.ones(2, 1, 6, 10, dtype=torch.float64)
    big = torch.randn(2, 8, 8, 12, generator=g, dtype=torch.float64)
    big[:, :, :6, :10] = x
    mb = torch.zeros(2, 1, 8, 12, dtype=torch.float64)
    mb[:, :, :6, :10] = 1
    with torch.no_grad():
        out = f(x, m, torch.tensor([2]))
        assert out.shape == (1, 8, 6, 10) and torch.isfinite(out).all()
        # CoBEVTFusion takes the ego's mask as all ones: reproduce its keys on the big map by hand.
        bx = big.permute(0, 2, 3, 1)[None]
        keep = (mb[:, 0] > 0)[None]
        for block in f.blocks:
            bx = block(bx, keep)
        ref = f.out(f.norm(bx.mean(dim=1)[:, :6, :10])).permute(0, 3, 1, 2)
        assert torch.allclose(out, ref, atol=1e-10)


def test_other_samples_and_agents_without_data_change_nothing():
    f = _fusion()
    g = torch.Generator().manual_seed(1)
    x = torch.randn(2, 8, 8, 8, generator=g, dtype=torch.float64)
    m = (torch.rand(2, 1, 8, 8, generator=g) > 0.3).double()
    with torch.no_grad():
        alone = f(x, m, torch.tensor([2]))
        other = 1e3 * torch.randn(5, 8, 8, 8, generator=g, dtype=torch.float64)
        batched = f(torch.cat([x, other]), torch.cat([m, torch.ones(5, 1, 8, 8, dtype=torch.float64)]),
                    torch.tensor([2, 5]))
        assert torch.allclose(batched[0], alone[0], atol=1e-9)
        silent = f(torch.cat([x, other[:1]]), torch.cat([m, torch.zeros_like(m[:1])]), torch.tensor([3]))
        assert torch.allclose(silent, alone, atol=1e-9)
        with pytest.raises(ValueError, match="max_agents"):
            f(torch.cat([x, other]), torch.ones(7, 1, 8, 8, dtype=torch.float64), torch.tensor([7]))


@pytest.mark.parametrize("agents", [1, 2, 5])
def test_model_forward_backward(agents):
    torch.manual_seed(0)
    batch = agents_batch(agents, extent=(15.0, 6.5))
    model = build_model("cobevt", NARROW).train()
    out = model(batch)
    loss = model.loss(out, batch)
    assert torch.isfinite(loss.total) and loss.total > 0
    loss.total.backward()
    grads = {n: p.grad for n, p in model.fusion.named_parameters()}
    assert all(g is not None and torch.isfinite(g).all() and g.abs().sum() > 0 for g in grads.values())
    assert_dense_messages(model, out, agents=agents)


def test_collaborator_cells_land_on_the_ego_cells_in_view_only():
    """The grid attention mixes the whole map, but the collaborator's own token at the warped cell carries the
    change through its residuals into the agent mean: the largest change is at that ego cell."""
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=2, num_boxes=3, extent=(15.0, 6.5))])
    batch.to_ego[1] = collaborator_pose()
    model = build_model("cobevt", NARROW)
    grid = model.head.grid
    src = cell_of(grid, 2.0, -6.0)
    dst = ego_cell_of_collaborator_cell(grid, *src)
    change = fused_change(model, batch, row=1, cell=src)[0]
    assert change[dst] == change.max() and change[dst] > 5 * change.median()
    outside = cell_of(grid, 18.0, -6.0)  # -> ego (10, 19.6): beyond y_max 9.6
    assert (fused_change(model, batch, row=1, cell=outside) == 0).all()


def test_config_section_is_typed_and_strict():
    model = build_model("cobevt", {"scale": "lite"})
    assert len(model.fusion.blocks) == 1 and model.fusion.blocks[0].local_attention.heads == 3  # 96 / 32
    assert len(build_model("cobevt", {"scale": "full"}).fusion.blocks) == 3  # the field's depth
    assert model.fusion.blocks[0].local_attention.bias_table.shape == (9 * 7 * 7, 3)
    with pytest.raises(ConfigError, match="unknown key"):
        build_model("cobevt", {"fusion": {"cobevt": {"heads": 4}}})
    with pytest.raises(ConfigError, match="divisible"):
        build_model("cobevt", {"fusion": {"cobevt": {"dim_head": 40}}})


def test_overfits_synthetic_frames():
    torch.manual_seed(0)
    batch = overfit_frames()
    # One block (window + grid attention) without dropout: the same parts at a third of the cost.
    model = build_model("cobevt", {**NARROW, "fusion": {"cobevt": {"dim_head": 8, "depth": 1, "dropout": 0.0}}})
    assert_learns(model, batch, steps=70)


@pytest.mark.parametrize("name", ["lite-cobevt", "full-cobevt-opv2v", "full-cobevt-dair"])
def test_packaged_experiments_build(name):
    cfg = packaged_experiment(name, "cobevt")
    model = build_model(cfg.model.name, cfg.model.params)
    assert isinstance(model.fusion, CoBEVTFusion)
    assert cfg.data.cooperative.max_agents <= model.fusion.blocks[0].local_attention.max_agents
