"""Every fusion strategy of the zoo: forward, backward, postprocess, messages and their sizes."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from bm2cp.errors import ConfigError
from bm2cp.models.comm.where2comm import Where2commCommunication
from bm2cp.models.comm.exchange import transform_points_torch
from bm2cp.models.fusion.attention import AttentionFusion, CellAttention
from bm2cp.models.fusion.collab import ConcatFusion, MaxFusion
from bm2cp.models.parts import AgentFeatures, BEVGridSpec
from bm2cp.models.zoo import available_models, build_model

from models_synth import TINY, make_batch, make_sample

METHODS = ["no_fusion", "late", "early", "fcooper", "concat", "attention", "where2comm"]
KIND = {"late": "boxes", "early": "points"}


@pytest.mark.parametrize("name", METHODS)
def test_forward_backward_postprocess(name, tiny_batch):
    torch.manual_seed(0)
    model = build_model(name, {"scale": "lite", **TINY})
    model.train()
    out = model(tiny_batch)
    loss = model.loss(out, tiny_batch)
    assert torch.isfinite(loss.total) and loss.total > 0
    loss.total.backward()
    grads = [p.grad for p in model.parameters() if p.grad is not None]
    assert grads and all(torch.isfinite(g).all() for g in grads)
    assert model.head.cls.weight.grad.abs().sum() > 0 and model.lidar_encoder.pfn.linear.weight.grad.abs().sum() > 0

    model.eval()
    with torch.no_grad():
        out = model(tiny_batch)
        dets = model.postprocess(out, tiny_batch)
    assert len(dets) == 2
    for d in dets:
        assert d.boxes.shape == (len(d), 7) and d.scores.shape == (len(d),) and len(d) <= 100
        assert (d.scores[:-1] >= d.scores[1:]).all() if len(d) > 1 else True
    # Messages: sample 0 has 2 collaborators (one with an empty cloud), sample 1 none.
    assert len(out.messages) == 2 and out.messages[1] == []
    if name == "no_fusion":
        assert out.messages[0] == []
    else:
        assert [m.sender for m in out.messages[0]] == [1, 2]
        assert all(m.kind == KIND.get(name, "bev") and m.receiver == 0 for m in out.messages[0])


def test_registry_lists_every_method():
    assert set(METHODS) <= set(available_models())


def test_message_sizes_match_selection(tiny_batch):
    torch.manual_seed(0)
    model = build_model("where2comm", TINY).eval()
    with torch.no_grad():
        out = model(tiny_batch)
    c = model.backbone.out_channels
    for j, m in zip((1, 2), out.messages[0]):
        k = int(out.comm_mask[j].sum())
        assert m.indices.shape == (k,) and m.values.shape == (k, c)
        assert m.num_elements == k * (c + 1) and m.num_bytes == k * c * 4 + k * 8
        assert torch.equal(m.sent_mask(), out.comm_mask[j])
    assert (out.comm_mask[[0, 3]] == 1).all()  # egos fuse all their own cells

    dense = build_model("attention", TINY).eval()
    with torch.no_grad():
        out = dense(tiny_batch)
    ny, nx = dense.head.grid.shape
    assert [m.num_elements for m in out.messages[0]] == [c * ny * nx] * 2


def test_early_sends_points_inside_ego_range(tiny_batch):
    model = build_model("early", TINY).eval()
    with torch.no_grad():
        out = model(tiny_batch)
    m = out.messages[0][0]
    ego_xyz = transform_points_torch(m.values, m.transform)[:, :3]
    lo, hi = torch.tensor(model.lidar_encoder.grid.pc_range[:3]), torch.tensor(model.lidar_encoder.grid.pc_range[3:])
    assert ((ego_xyz >= lo) & (ego_xyz < hi)).all()
    assert 0 < m.values.shape[0] <= tiny_batch.points[1].shape[0] and m.num_elements == m.values.numel()
    assert out.messages[0][1].num_elements == 0  # the agent with an empty cloud sends nothing


def test_no_fusion_ignores_collaborators(tiny_batch):
    torch.manual_seed(0)
    model = build_model("no_fusion", TINY).eval()
    rng = np.random.default_rng(0)
    alone = make_batch([make_sample(rng, num_agents=3, num_boxes=3, empty_agents=(2,))])
    alone.points[1] = torch.randn(500, 4) * 10  # different collaborator data
    ego_only = make_batch([([alone.points[0]], alone.to_ego[:1], alone.gt_boxes[0])])
    with torch.no_grad():
        a, b = model(alone).head.cls_logits, model(ego_only).head.cls_logits
    assert torch.allclose(a, b)


def test_collaborator_without_lidar_sends_nothing():
    rng = np.random.default_rng(3)
    batch = make_batch([make_sample(rng, num_agents=3, num_boxes=2, no_lidar_agents=(1,))])
    for name in ("fcooper", "where2comm", "early", "late"):
        model = build_model(name, TINY).eval()
        with torch.no_grad():
            out = model(batch)
            model.postprocess(out, batch)
        assert [m.sender for m in out.messages[0]] == [2]


def test_max_fusion_and_masks():
    f = torch.tensor([1.0, 5.0, 3.0, 7.0]).view(4, 1, 1, 1).expand(4, 2, 2, 3).clone()
    mask = torch.ones(4, 1, 2, 3)
    mask[2, :, 0, 0] = 0  # agent 2 holds no data at one cell
    fused = MaxFusion(channels=2)(f, mask, torch.tensor([3, 1]))
    assert fused.shape == (2, 2, 2, 3)
    assert (fused[0] == 5).all() and (fused[1] == 7).all()
    f[2] = 9.0
    fused = MaxFusion(channels=2)(f, mask, torch.tensor([3, 1]))
    assert fused[0, 0, 0, 0] == 5 and fused[0, 0, 1, 1] == 9
    assert ConcatFusion(channels=2)(f, mask, torch.tensor([3, 1])).shape == (2, 2, 2, 3)


def test_attention_ignores_masked_agents_and_has_heads():
    torch.manual_seed(0)
    att = AttentionFusion(channels=8, heads=4)
    f = torch.randn(3, 8, 4, 5)
    mask = torch.ones(3, 1, 4, 5)
    mask[2] = 0
    base = att(f, mask, torch.tensor([3]))
    f2 = f.clone()
    f2[2] = torch.randn(8, 4, 5) * 100  # a masked collaborator must not matter
    assert torch.allclose(att(f2, mask, torch.tensor([3])), base, atol=1e-5)
    two = att(f[:2], mask[:2], torch.tensor([2]))
    assert torch.allclose(two, base, atol=1e-5)
    # Reference: one cell by hand in float64 (LayerNorm of the q / k inputs, explicit per-head softmax).
    ca: CellAttention = att.attention
    x = f[:2, :, 1, 2].double()  # (A, C)
    lin = lambda conv, v: conv.weight[:, :, 0, 0].double() @ v + conv.bias.double()
    n = (x - x.mean(1, keepdim=True)) / torch.sqrt(x.var(1, unbiased=False, keepdim=True) + 1e-5)
    q, k = lin(ca.q, n[0]).view(4, 2), torch.stack([lin(ca.k, a) for a in n]).view(2, 4, 2)
    v = torch.stack([lin(ca.v, a) for a in x]).view(2, 4, 2)
    w = torch.softmax((q[None] * k).sum(-1) / np.sqrt(2), dim=0)  # (A, heads)
    ref = x[0] + lin(ca.out, (w[..., None] * v).sum(0).reshape(8))
    assert torch.allclose(two[0, :, 1, 2].double(), ref, atol=1e-5)


def test_attention_weights_do_not_depend_on_feature_scale():
    """The q / k inputs are normalised per cell: scaling every agent's features leaves the weights unchanged."""
    torch.manual_seed(0)
    att = CellAttention(channels=16, heads=4)
    x = torch.relu(torch.randn(2, 3, 16, 4, 5))
    mask = torch.ones(2, 3, 1, 4, 5)
    _, w = att.scores(x, mask)
    for scale in (0.5, 4.0):  # (LayerNorm's epsilon makes smaller scales differ slightly)
        assert torch.allclose(att.scores(x * scale, mask)[1], w, atol=1e-3)
    assert (w - 1 / 3).abs().mean() > 0.05  # and the weights at init are not uniform


def test_attention_temperature_divides_the_logits():
    """A temperature T turns softmax(l) into softmax(l / T): below 1 the preferred agent gains weight."""
    torch.manual_seed(0)
    att = CellAttention(channels=16, heads=4)
    x = torch.relu(torch.randn(2, 3, 16, 4, 5))
    mask = torch.ones(2, 3, 1, 4, 5)
    mask[1, 2] = 0.0
    logits, w = att.scores(x, mask)
    att.temperature = 0.5
    sharp_logits, sharp = att.scores(x, mask)
    kept = torch.isfinite(logits)
    assert torch.equal(kept, torch.isfinite(sharp_logits))
    torch.testing.assert_close(sharp_logits[kept], 2 * logits[kept])
    torch.testing.assert_close(sharp, torch.softmax(2 * logits, dim=1))
    assert (sharp.amax(dim=1) >= w.amax(dim=1) - 1e-6).all()
    with pytest.raises(ValueError, match="temperature"):
        CellAttention(channels=16, heads=4, temperature=0.0)
    model = build_model("attention", {**TINY, "fusion": {"attention_temperature": 0.25}})
    assert model.fusion.attention.temperature == 0.25


def routing_batch(seed: int, *, scale: float = 0.3, channels: int = 16, latent: int = 4, size: int = 6):
    """Agents (ego, informative, noise) at the same cells: the target is the first of a per-cell latent ``z``;
    the informative agent and the ego (more noisily) encode ``z``, the noise agent an independent latent, all
    as post-ReLU features of the same distribution, at about the lite backbone's per-channel scale."""
    g = torch.Generator().manual_seed(seed)
    proj = torch.randn(channels, latent, generator=torch.Generator().manual_seed(123)) / latent ** 0.5

    def encode(z: torch.Tensor, noise: float) -> torch.Tensor:
        x = torch.einsum("cr,brhw->bchw", proj, z) + noise * torch.randn(4, channels, size, size, generator=g)
        return torch.relu(x + 0.3) * scale

    z = torch.randn(4, latent, size, size, generator=g)
    other = torch.randn(4, latent, size, size, generator=g)
    x = torch.stack([encode(z, 1.0), encode(z, 0.1), encode(other, 0.1)], dim=1)
    return x, z[:, :1]


def test_attention_learns_to_weight_the_informative_agent():
    """A short training of attention + linear read-out moves the weight from uniform to the informative agent."""
    torch.manual_seed(0)
    att = CellAttention(channels=16, heads=4)
    read = torch.nn.Conv2d(16, 1, 1)
    opt = torch.optim.Adam([*att.parameters(), *read.parameters()], lr=3e-3)
    x_eval, _ = routing_batch(1000)
    mask = torch.ones(4, 3, 1, 6, 6)

    def weights() -> tuple[float, float]:
        with torch.no_grad():
            w = att.scores(x_eval, mask)[1]
        return float(w[:, 1].mean()), float(w[:, 2].mean())

    before = weights()
    for step in range(200):
        x, target = routing_batch(step)
        loss = torch.nn.functional.mse_loss(read(att(x, mask)), target)
        opt.zero_grad()
        loss.backward()
        opt.step()
    informative, noise = weights()
    assert abs(before[0] - 1 / 3) < 0.05 and abs(before[1] - 1 / 3) < 0.05
    assert informative > 0.45 and informative > 2.5 * noise, (before, (informative, noise))


def test_where2comm_selection_rules():
    comm = Where2commCommunication(threshold=0.5, smooth_kernel=0).eval()
    grid = BEVGridSpec(pc_range=(-2, -2, -3, 2, 2, 1), voxel_size=(1, 1, 4))
    conf = torch.zeros(3, 1, 4, 4)
    conf[1, 0, 1, 2] = 0.9
    conf[2, 0, 3, 3] = 0.7
    feats = AgentFeatures(bev=torch.randn(3, 5, 4, 4), grid=grid, valid=torch.tensor([True, True, False]),
                          occupancy=torch.ones(3, 1, 4, 4))
    out = comm(feats, record_len=torch.tensor([3]), to_ego=torch.eye(4).expand(3, 4, 4), confidence=conf)
    assert (out.mask[0] == 1).all() and out.mask[1].sum() == 1 and out.mask[2].sum() == 0
    (m,) = out.messages[0]
    assert m.sender == 1 and m.indices.tolist() == [1 * 4 + 2]
    assert torch.equal(m.values[0], feats.bev[1, :, 1, 2])
    comm.train()
    out = comm(feats, record_len=torch.tensor([3]), to_ego=torch.eye(4).expand(3, 4, 4), confidence=conf)
    assert out.mask[1, 0, 1, 2] == 1 or out.mask[1].sum() == 0  # top-K keeps the most confident cell first


def test_receiver_uses_only_what_was_sent():
    """Changing a collaborator's features on cells it did not send changes nothing the ego fuses."""
    from bm2cp.geometry.poses import pose_from_xyz_yaw
    from bm2cp.models.comm.receive import receive_bev

    grid = BEVGridSpec(pc_range=(-8, -4, -3, 8, 4, 1), voxel_size=(0.8, 0.8, 4))
    torch.manual_seed(0)
    conf = torch.rand(2, 1, grid.ny, grid.nx)
    bev = torch.randn(2, 4, grid.ny, grid.nx)
    to_ego = torch.stack([torch.eye(4), torch.tensor(pose_from_xyz_yaw(1.3, -0.4, 0, 0.3), dtype=torch.float32)])
    comm = Where2commCommunication(threshold=0.6, smooth_kernel=0).eval()

    def fused(b):
        feats = AgentFeatures(bev=b, grid=grid, valid=torch.tensor([True, True]), occupancy=torch.ones(2, 1, grid.ny, grid.nx))
        out = comm(feats, record_len=torch.tensor([2]), to_ego=to_ego, confidence=conf)
        return receive_bev(feats, out, torch.tensor([2])), out

    (maps, mask), out = fused(bev)
    unsent = conf[1, 0] <= 0.6
    changed = bev.clone()
    changed[1][:, unsent] = 1e3
    (maps2, mask2), _ = fused(changed)
    assert torch.equal(maps, maps2) and torch.equal(mask, mask2)
    assert 0 < int(out.mask[1].sum()) < grid.nx * grid.ny and mask[1].sum() > 0


def test_late_merge_moves_received_boxes_into_the_ego_frame():
    import math

    from bm2cp.geometry.poses import pose_from_xyz_yaw
    from bm2cp.models.comm.exchange import merge_boxes
    from bm2cp.models.comm.message import Message
    from bm2cp.models.parts import Detections

    grid = BEVGridSpec(pc_range=(-51.2, -25.6, -3, 51.2, 25.6, 1), voxel_size=(0.8, 0.8, 4))
    ego = Detections(boxes=torch.tensor([[5.0, 12.0, -1.0, 3.9, 1.6, 1.5, math.pi / 2 + 0.05]]), scores=torch.tensor([0.6]))
    sent = torch.tensor([[10.0, 0.0, -1.0, 4.0, 1.7, 1.5, 0.0, 0.9], [0.0, -3.0, -1.0, 4.0, 1.7, 1.5, 0.2, 0.5]])
    t = torch.tensor(pose_from_xyz_yaw(5.0, 2.0, 0.0, math.pi / 2), dtype=torch.float32)
    msg = Message(sender=1, receiver=0, kind="boxes", values=sent, transform=t)
    assert msg.num_elements == 16 and msg.num_bytes == 64
    out = merge_boxes(ego, [msg], grid=grid, nms_iou=0.15, max_out=100)
    # (10, 0) rotated by 90 deg -> (0, 10), + (5, 2) -> (5, 12): it overlaps the ego's box and wins by score.
    assert len(out) == 2
    assert torch.allclose(out.boxes[0], torch.tensor([5.0, 12.0, -1.0, 4.0, 1.7, 1.5, math.pi / 2]), atol=1e-5)
    assert torch.allclose(out.boxes[1, :2], torch.tensor([8.0, 2.0]), atol=1e-5)
    assert torch.allclose(out.scores, torch.tensor([0.9, 0.5]))


TINY_CAMERA = {"camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 12}}


@pytest.mark.parametrize("source", ["fused_alone", "features"])
@pytest.mark.parametrize("name,extra", [("where2comm", {}), ("bm2cp", TINY_CAMERA)])
def test_confidence_input(name, extra, source, tiny_batch):
    torch.manual_seed(0)
    section = "preference" if name == "bm2cp" else "comm"
    choice = {"importance": "detection_head"} if name == "bm2cp" else {}  # bm2cp's own head reads no head scores
    model = build_model(name, {**TINY, **extra, section: {"confidence_input": source, **choice}}).eval()
    with torch.no_grad():  # make the attention's residual branch matter, as after training
        model.fusion.attention.out.weight.mul_(20.0)
    seen = {}
    forward = model.communication.forward

    def spy(features, **kwargs):
        seen["confidence"], seen["bev"] = kwargs["confidence"], features.bev
        return forward(features, **kwargs)

    model.communication.forward = spy
    with torch.no_grad():
        model(tiny_batch)
        bev = seen["bev"]
        a = bev.shape[0]
        alone = model.fusion(bev, torch.ones(a, 1, *bev.shape[2:]), torch.ones(a, dtype=torch.long))
        own = model.head(bev, model.head.grid).confidence()
        fused = model.head(alone, model.head.grid).confidence()
    expected, other = (fused, own) if source == "fused_alone" else (own, fused)
    assert torch.allclose(seen["confidence"], expected, atol=1e-6)
    assert not torch.allclose(seen["confidence"], other, atol=1e-3)


@pytest.mark.parametrize("name,section", [("where2comm", "comm"), ("bm2cp", "preference")])
def test_confidence_input_is_checked(name, section):
    with pytest.raises(ConfigError, match="confidence_input"):
        build_model(name, {**TINY, section: {"confidence_input": "head"}})
