"""The optimised LiDAR / head paths (voxeliser, pillar net, fused head convs, batched target assignment) against
the reference implementations in ``benchmarks/reference_impl.py``: same voxels, same losses and gradients."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
import torch

from bm2cp.data.voxelize import voxelize
from bm2cp.models.parts import BEVGridSpec
from bm2cp.models.zoo import build_model

from bm2cp_testkit import make_batch, random_points

_SPEC = importlib.util.spec_from_file_location(
    "reference_impl", Path(__file__).resolve().parents[2] / "benchmarks" / "reference_impl.py")
reference = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(reference)

LITE = BEVGridSpec(pc_range=(-51.2, -25.6, -3.0, 51.2, 25.6, 1.0), voxel_size=(0.8, 0.8, 4.0))
BIG = BEVGridSpec(pc_range=(-140.8, -40.0, -3.0, 140.8, 40.0, 1.0), voxel_size=(0.4, 0.4, 4.0))  # > 2^15 cells


def _clouds(seed: int) -> list:
    g = torch.Generator().manual_seed(seed)
    # Half of the points on a coarse lattice: many share voxels, sit on voxel borders or outside the range.
    lattice = (torch.randint(-70, 71, (3000, 3), generator=g) * torch.tensor([0.8, 0.4, 0.5]))
    lattice = torch.cat([lattice, torch.rand(3000, 1, generator=g)], 1)
    return [random_points(4000, seed=seed, extent=60.0), None, lattice, torch.zeros((0, 4)),
            random_points(2500, seed=seed + 1, extent=80.0)]


def _same(a, b) -> None:
    assert torch.equal(a.coords, b.coords)
    assert torch.equal(a.num_points, b.num_points)
    assert torch.equal(a.features, b.features)


@pytest.mark.parametrize("grid", [LITE, BIG])
@pytest.mark.parametrize("max_points,max_voxels", [(32, 32000), (3, 500)])
def test_voxelize_equals_reference(grid, max_points, max_voxels):
    clouds = _clouds(3)
    _same(voxelize(clouds, grid=grid, max_points=max_points, max_voxels=max_voxels),
          reference.voxelize(clouds, grid=grid, max_points=max_points, max_voxels=max_voxels))
    got = voxelize(clouds, grid=grid, max_points=max_points, max_voxels=max_voxels, mode="random",
                   generator=torch.Generator().manual_seed(5))
    ref = reference.voxelize(clouds, grid=grid, max_points=max_points, max_voxels=max_voxels, mode="random",
                             generator=torch.Generator().manual_seed(5))
    _same(got, ref)


def test_voxelize_all_points_outside():
    far = [torch.full((10, 4), 500.0), None]
    assert voxelize(far, grid=LITE, max_points=4, max_voxels=10).num_voxels == 0
    assert voxelize(far, grid=LITE, max_points=4, max_voxels=10, mode="random").num_voxels == 0


def _loss_and_grads(model, batch):
    torch.manual_seed(0)  # the same dropout / random streams in both runs
    model.zero_grad(set_to_none=True)
    loss = model.loss(model(batch), batch)
    loss.total.backward()
    grads = {n: p.grad.clone() for n, p in model.named_parameters() if p.grad is not None}
    return loss, grads


@pytest.mark.parametrize("name", ["no_fusion", "bm2cp"])
def test_training_step_matches_reference(name):
    torch.manual_seed(0)
    model = build_model(name, {"scale": "lite"})
    model.train()
    batch = make_batch(record_len=(3, 2), num_points=4000, seed=1, gt_per_sample=3)
    state = {k: v.clone() for k, v in model.state_dict().items()}
    loss, grads = _loss_and_grads(model, batch)
    model.load_state_dict(state)  # BatchNorm running statistics as before the first run
    with reference.reference_code():
        ref_loss, ref_grads = _loss_and_grads(model, batch)
    assert loss.total.item() == pytest.approx(ref_loss.total.item(), rel=1e-5)
    for k, v in ref_loss.terms.items():
        assert loss.terms[k] == pytest.approx(v, rel=1e-5, abs=1e-7), k
    assert grads.keys() == ref_grads.keys()
    # Relative to each gradient's largest entry, floored at 1e-3 of the model's largest: a softmax is invariant
    # to the attention key bias, so that gradient is zero up to rounding noise (~1e-9) in both runs. A conv
    # weight's gradient is a float32 sum over ~4e4 positions, whose order the fused head convolutions change:
    # the difference is rounding, measured at up to 6.1e-5 on an AMD EPYC (under 1e-5 on an Intel Xeon), hence
    # 2e-4 (the loss terms above still agree to 1e-5).
    floor = 1e-3 * max(g.abs().max().item() for g in ref_grads.values())
    worst = {k: ((grads[k] - g).abs().max() / max(g.abs().max().item(), floor)).item() for k, g in ref_grads.items()}
    assert max(worst.values()) < 2e-4, sorted(worst.items(), key=lambda kv: -kv[1])[:3]


def test_head_branches_run_as_one_convolution(monkeypatch):
    head = build_model("no_fusion", {"scale": "lite"}).head
    calls = []
    conv2d = torch.nn.functional.conv2d
    monkeypatch.setattr(torch.nn.functional, "conv2d", lambda *a, **k: calls.append(1) or conv2d(*a, **k))
    bev = torch.randn(1, head.cls.in_channels, *head.grid.shape)
    out = head(bev, head.grid)
    assert len(calls) == 1
    torch.testing.assert_close(out.box_reg, head.reg(bev), rtol=1e-6, atol=1e-6)
    torch.testing.assert_close(out.dir_logits, head.dir(bev), rtol=1e-6, atol=1e-6)
