"""The optimised collaborative / camera paths (sparse channels-last attention, gather warp on receive,
channels-last image encoder) against the reference implementations in ``benchmarks/reference_impl.py``:
same outputs, same losses and gradients."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import pytest
import torch
import torch.nn.functional as F

from bm2cp.models.camera.image_encoder import ImageEncoder
from bm2cp.models.fusion.attention import AttentionFusion, CellAttention
from bm2cp.models.fusion.warp import warp_bev, warp_cells
from bm2cp.models.parts import BEVGridSpec
from bm2cp.models.zoo import build_model

from bm2cp_testkit import make_batch, pose

_SPEC = importlib.util.spec_from_file_location(
    "reference_impl", Path(__file__).resolve().parents[2] / "benchmarks" / "reference_impl.py")
reference = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(reference)

GRID = BEVGridSpec(pc_range=(-8.0, -4.0, -3.0, 8.0, 4.0, 1.0), voxel_size=(0.8, 0.8, 4.0))  # 10 x 20 cells


def _run(model, batch):
    torch.manual_seed(0)  # the same dropout / random streams in both runs
    model.zero_grad(set_to_none=True)
    out = model(batch)
    loss = model.loss(out, batch)
    loss.total.backward()
    grads = {n: p.grad.clone() for n, p in model.named_parameters() if p.grad is not None}
    return out, loss, grads


@pytest.mark.parametrize("name", ["attention", "where2comm", "bm2cp"])
def test_training_step_and_outputs_match_reference(name):
    torch.manual_seed(0)
    model = build_model(name, {"scale": "lite"})
    batch = make_batch(record_len=(3, 2), num_points=4000, seed=2, gt_per_sample=3)
    state = {k: v.clone() for k, v in model.state_dict().items()}
    model.train()
    out, loss, grads = _run(model, batch)
    model.load_state_dict(state)  # BatchNorm running statistics as before the first run
    with reference.reference_code():
        ref_out, ref_loss, ref_grads = _run(model, batch)
    assert loss.total.item() == pytest.approx(ref_loss.total.item(), rel=1e-5)
    for k, v in ref_loss.terms.items():
        assert loss.terms[k] == pytest.approx(v, rel=1e-5, abs=1e-7), k
    torch.testing.assert_close(out.fused, ref_out.fused, rtol=1e-5, atol=1e-5)
    assert grads.keys() == ref_grads.keys()
    # Relative error of each gradient tensor (norm of the difference over the norm), floored at 1e-3 of the
    # model's largest gradient norm: a softmax is invariant to the attention key bias, so that gradient is
    # rounding noise in both runs.
    floor = 1e-3 * max(g.norm().item() for g in ref_grads.values())
    worst = {k: ((grads[k] - g).norm() / max(g.norm().item(), floor)).item() for k, g in ref_grads.items()}
    print(name, "worst relative gradient error", max(worst.values()))
    # float32 sums taken in another order: bm2cp's importance head, behind the backbone's batch norms, shows up
    # to 1.2e-5; the other tensors stay below 1e-5.
    assert max(worst.values()) < 3e-5, sorted(worst.items(), key=lambda kv: -kv[1])[:3]
    model.load_state_dict(state)
    model.eval()
    with torch.no_grad():
        dets = model.postprocess(model(batch), batch)
        with reference.reference_code():
            ref_dets = model.postprocess(model(batch), batch)
    for d, r in zip(dets, ref_dets):
        torch.testing.assert_close(d.boxes, r.boxes, rtol=1e-5, atol=1e-5)
        torch.testing.assert_close(d.scores, r.scores, rtol=1e-5, atol=1e-5)


def test_attention_fusion_attends_only_cells_a_collaborator_holds(monkeypatch):
    torch.manual_seed(0)
    fusion = AttentionFusion(channels=8, heads=4)
    features = torch.randn(5, 8, 4, 6)
    mask = (torch.rand(5, 1, 4, 6) > 0.6).float()
    mask[3] = 0.0  # a collaborator that sent nothing
    record_len = torch.tensor([3, 2])
    attended = []
    mix = CellAttention.mix
    monkeypatch.setattr(CellAttention, "mix", lambda self, x, keep: attended.append(x.shape[0]) or mix(self, x, keep))
    out = fusion(features, mask, record_len)
    shared = int((mask[1:3].amax(0) > 0).sum() + (mask[4] > 0).sum())  # sample 0: agents 1, 2; sample 1: agent 4
    assert attended == [shared]
    monkeypatch.undo()
    with reference.reference_code():
        ref = fusion(features, mask, record_len)
    torch.testing.assert_close(out, ref, rtol=1e-6, atol=1e-6)


def test_attention_fusion_without_collaborator_data():
    """Nothing received: every ego cell is ``x + out(v(x))`` (the softmax of the ego alone), no attention at all."""
    torch.manual_seed(0)
    fusion = AttentionFusion(channels=8, heads=2)
    features = torch.randn(3, 8, 3, 4)
    mask = torch.zeros(3, 1, 3, 4)
    out = fusion(features, mask, torch.tensor([2, 1]))
    with reference.reference_code():
        ref = fusion(features, mask, torch.tensor([2, 1]))
    torch.testing.assert_close(out, ref, rtol=1e-6, atol=1e-6)


def test_warp_cells_equals_grid_sample():
    torch.manual_seed(0)
    maps = torch.randn(4, 5, GRID.ny, GRID.nx, dtype=torch.float64, requires_grad=True)
    # Yawed, translated, an exact half-cell shift (taps on cell borders) and one map mostly outside the grid.
    t = torch.stack([pose(x, y, yaw).double()
                     for x, y, yaw in [(1.3, -0.4, 0.3), (0.4, 0.4, 0.0), (-3.0, 2.0, -2.1), (14.0, 0.0, 1.0)]])
    ref = warp_bev(maps, t, GRID)
    cells = maps.permute(0, 2, 3, 1).reshape(-1, 5)
    got = warp_cells(cells, t, GRID).permute(0, 3, 1, 2)
    torch.testing.assert_close(got, ref, rtol=1e-12, atol=1e-12)
    g = torch.randn_like(ref)
    (ref_grad,) = torch.autograd.grad((ref * g).sum(), maps)
    (got_grad,) = torch.autograd.grad((got * g).sum(), maps)
    torch.testing.assert_close(got_grad, ref_grad, rtol=1e-12, atol=1e-12)
    assert warp_cells(cells[:0], t[:0], GRID).shape == (0, GRID.ny, GRID.nx, 5)


def test_receive_warps_features_without_grid_sample(monkeypatch):
    model = build_model("where2comm", {"scale": "lite"}).eval()
    batch = make_batch(record_len=(3,), num_points=3000, seed=4)
    channels = []
    sample = F.grid_sample
    monkeypatch.setattr(F, "grid_sample", lambda x, *a, **k: channels.append(x.shape[1]) or sample(x, *a, **k))
    with torch.no_grad():
        model(batch)
    assert channels == [1]  # only the sent-cell mask is resampled (nearest); features go through warp_cells


def test_image_encoder_runs_channels_last():
    torch.manual_seed(0)
    enc = ImageEncoder(widths=(8, 16), head_channels=8, num_bins=6, out_channels=4).train()
    images = torch.randn(3, 3, 20, 36)
    layouts = []
    enc.trunk[0].register_forward_pre_hook(
        lambda m, a: layouts.append(a[0].is_contiguous(memory_format=torch.channels_last)))
    state = {k: v.clone() for k, v in enc.state_dict().items()}
    out = enc(images)
    (out.depth_logits.square().mean() + out.features.mean()).backward()
    grads = {n: p.grad.clone() for n, p in enc.named_parameters()}
    enc.load_state_dict(state)
    enc.zero_grad(set_to_none=True)
    with reference.reference_code():
        ref = enc(images)
    (ref.depth_logits.square().mean() + ref.features.mean()).backward()
    assert layouts == [True, False]
    torch.testing.assert_close(out.depth_logits, ref.depth_logits, rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(out.features, ref.features, rtol=1e-5, atol=1e-5)
    for n, p in enc.named_parameters():
        torch.testing.assert_close(grads[n], p.grad, rtol=1e-4, atol=1e-5 * max(p.grad.abs().max().item(), 1e-3))
    assert math.isfinite(float(out.features.detach().sum()))
