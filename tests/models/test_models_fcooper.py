"""F-Cooper (``fcooper`` / ``max``): max over pillar features before the backbone (the original's VFF, default)
or over backbone outputs (OpenCOOD's variant, ``fusion.fcooper_stage: backbone``)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from bm2cp.models.collaboration import NoCollaboration
from bm2cp.errors import ConfigError
from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.models.backbones.identity import IdentityBackbone
from bm2cp.models.backbones.resnet_bev import ResNetBEVBackbone
from bm2cp.models.comm.dense import DenseCommunication
from bm2cp.models.comm.occupied import OccupiedCommunication
from bm2cp.models.comm.receive import receive_bev
from bm2cp.models.fusion.collab import MaxFusion
from bm2cp.models.parts import AgentFeatures, BEVGridSpec
from bm2cp.models.zoo import build_model

from models_synth import TINY, make_batch, make_sample

BACKBONE = {"fusion": {"fcooper_stage": "backbone"}}


def test_default_fuses_pillars_before_the_backbone(tiny_batch):
    torch.manual_seed(0)
    model = build_model("fcooper", TINY)
    assert isinstance(model.backbone, IdentityBackbone) and isinstance(model.ego_backbone, ResNetBEVBackbone)
    assert isinstance(model.communication, OccupiedCommunication)
    assert model.fusion.out_channels == model.lidar_encoder.out_channels
    model.train()
    out = model(tiny_batch)
    loss = model.loss(out, tiny_batch)
    loss.total.backward()
    assert torch.isfinite(loss.total)
    assert model.lidar_encoder.pfn.linear.weight.grad.abs().sum() > 0
    assert model.ego_backbone.stages[0][0].conv1.weight.grad.abs().sum() > 0
    # The collaborators send their non-empty pillars: sparse messages counted like any BEV message.
    occ = model.lidar_encoder(tiny_batch.points).occupancy
    for m, row in zip(out.messages[0], (1, 2)):
        k = int(occ[row].sum())
        assert m.kind == "bev" and m.is_sparse and m.values.shape == (k, model.lidar_encoder.out_channels)
        assert m.num_elements == k * (model.lidar_encoder.out_channels + 1)
    assert out.messages[0][1].values.shape[0] == 0  # agent 2 has an empty cloud


def test_opencood_variant_fuses_backbone_outputs(tiny_batch):
    model = build_model("max", {**TINY, **BACKBONE})
    assert isinstance(model.backbone, ResNetBEVBackbone) and isinstance(model.ego_backbone, IdentityBackbone)
    assert isinstance(model.communication, DenseCommunication)
    assert model.fusion.out_channels == model.backbone.out_channels
    out = model(tiny_batch)
    assert out.messages[0][0].values.shape == (model.backbone.out_channels,) + model.head.grid.shape
    with pytest.raises(ConfigError, match="fcooper_stage"):
        build_model("max", {**TINY, "fusion": {"fcooper_stage": "voxels"}})


@pytest.mark.parametrize("params", [{}, BACKBONE], ids=["pillars", "backbone"])
def test_one_agent_equals_no_fusion(params):
    """With only the ego, both variants compute no_fusion's detector (same weights)."""
    torch.manual_seed(0)
    single = build_model("no_fusion", TINY).eval()
    model = build_model("fcooper", {**TINY, **params}).eval()
    weights = single.state_dict()
    if not params:  # the ResNet runs after the fusion
        weights = {("ego_" + k if k.startswith("backbone.") else k): v for k, v in weights.items()}
    model.load_state_dict(weights, strict=True)
    rng = np.random.default_rng(1)
    batch = make_batch([make_sample(rng, num_agents=1, num_boxes=3), make_sample(rng, num_agents=1, num_boxes=2)])
    with torch.no_grad():
        a, b = model(batch), single(batch)
    assert torch.allclose(a.head.cls_logits, b.head.cls_logits, atol=1e-5)
    assert torch.allclose(a.head.box_reg, b.head.box_reg, atol=1e-5)
    assert a.messages == [[], []]


def test_no_fusion_switch_of_a_pillar_fusion_model_runs_the_backbone(tiny_batch):
    """``bm2cp eval --fusion no_fusion`` on the default F-Cooper: the ego detects through the ego backbone."""
    model = build_model("fcooper", TINY).eval()
    model.set_collaboration(NoCollaboration())
    with torch.no_grad():
        out = model(tiny_batch)
    assert out.head.cls_logits.shape[-2:] == model.head.grid.shape


def test_pillar_max_is_warp_equivariant():
    """A collaborator that sees the ego's scene shifted by whole cells: the fused pillar map is the max of the
    ego's map and the collaborator's shifted back, on every cell it sent."""
    grid = BEVGridSpec(pc_range=(-4, -4, -3, 4, 4, 1), voxel_size=(1, 1, 4))
    g = torch.Generator().manual_seed(0)
    occ = (torch.rand(2, 1, 8, 8, generator=g) < 0.4).float()
    bev = torch.relu(torch.randn(2, 3, 8, 8, generator=g)) * occ
    feats = AgentFeatures(bev=bev, grid=grid, valid=torch.ones(2, dtype=torch.bool), occupancy=occ)
    to_ego = torch.stack([torch.eye(4), torch.as_tensor(pose_from_xyz_yaw(2.0, -1.0, 0.0, 0.0), dtype=torch.float32)])
    record_len = torch.tensor([2])
    comm = OccupiedCommunication()(feats, record_len=record_len, to_ego=to_ego)
    assert comm.messages[0][0].values.shape[0] == int(occ[1].sum())
    maps, mask = receive_bev(feats, comm, record_len)
    fused = MaxFusion(channels=3)(maps, mask, record_len)[0]
    # Collaborator cell (iy, ix) lands at ego cell (iy - 1, ix + 2).
    shifted, sent = torch.zeros(3, 8, 8), torch.zeros(1, 8, 8)
    shifted[:, :7, 2:], sent[:, :7, 2:] = bev[1, :, 1:, :6], occ[1, :, 1:, :6]
    expected = torch.where(sent > 0, torch.maximum(bev[0], shifted), bev[0])
    assert torch.allclose(fused, expected, atol=1e-6)
