"""Zoo, configs and the PointPillars parts against slow references."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from bm2cp.data.voxelize import voxelize
from bm2cp.errors import ConfigError
from bm2cp.models.lidar.pillars import PillarEncoder
from bm2cp.models.parts import BEVGridSpec
from bm2cp.models.zoo import build_model


def test_full_scale_matches_the_field_configuration():
    model = build_model("where2comm", {"scale": "full"})
    enc = model.lidar_encoder
    assert (enc.grid.nx, enc.grid.ny) == (704, 192) and enc.out_channels == 64
    assert (enc.max_points, enc.max_pillars_train, enc.max_pillars_test) == (32, 32000, 70000)
    bb = model.backbone
    assert [len(s) for s in bb.stages] == [3, 4, 5] and bb.stride == 2 and bb.out_channels == 256
    assert model.head.grid.shape == (96, 352) and model.head.num_anchors == 2
    assert torch.allclose(model.head.anchors[1], torch.tensor([-140.8 + 0.4, -38.4 + 0.4, -1, 3.9, 1.6, 1.56, math.pi / 2]))
    assert model.communication.threshold == 0.01 and model.head.nms_iou == 0.15


def test_lite_grid_is_the_interface_grid():
    model = build_model("fcooper", {})
    assert model.lidar_encoder.grid.shape == (64, 128) and model.head.grid.shape == (64, 128)


def test_bad_names_and_keys_raise_config_errors():
    with pytest.raises(ConfigError, match="unknown model"):
        build_model("no_such_method", {})
    with pytest.raises(ConfigError, match="unknown key"):
        build_model("early", {"head": {"bogus": 1}})
    with pytest.raises(ConfigError, match="scale"):
        build_model("early", {"scale": "huge"})
    with pytest.raises(ConfigError, match="backbone"):
        build_model("early", {"backbone": {"upsample_strides": [1, 2, 2]}})


def test_pillar_features_match_reference():
    """PFN input augmentation (offsets to mean and pillar centre), linear, BN (train stats), ReLU, max."""
    grid = BEVGridSpec(pc_range=(-2.0, -2.0, -3.0, 2.0, 2.0, 1.0), voxel_size=(1.0, 1.0, 4.0))
    torch.manual_seed(0)
    enc = PillarEncoder(grid=grid, out_channels=6, max_points=4).train()
    pts = torch.tensor([[0.2, 0.3, -1.0, 0.5], [0.7, 0.1, 0.0, 0.1], [-1.5, 1.2, -2.0, 0.9],
                        [-1.2, 1.9, 0.5, 0.3], [-1.9, 1.5, -0.5, 0.2]])
    out = enc([pts, None])
    assert out.bev.shape == (2, 6, 4, 4) and out.valid.tolist() == [True, False]
    assert (out.bev[1] == 0).all() and out.occupancy[1].sum() == 0
    assert out.occupancy[0, 0].nonzero().tolist() == [[2, 2], [3, 0]]
    # Reference in float64.
    rows = []
    for sel, (ix, iy) in (([0, 1], (2, 2)), ([2, 3, 4], (0, 3))):
        p = pts[sel].double()
        centre = torch.tensor([-2 + ix + 0.5, -2 + iy + 0.5, -1.0], dtype=torch.float64)
        rows.append(torch.cat([p, p[:, :3] - p[:, :3].mean(0), p[:, :3] - centre], 1))
    x = torch.cat(rows) @ enc.pfn.linear.weight.double().T
    x = (x - x.mean(0)) / torch.sqrt(x.var(0, unbiased=False) + 1e-3)
    x = torch.relu(x * enc.pfn.norm.weight.double() + enc.pfn.norm.bias.double())
    assert torch.allclose(out.bev[0, :, 2, 2].double(), x[:2].max(0).values, atol=1e-5)
    assert torch.allclose(out.bev[0, :, 3, 0].double(), x[2:].max(0).values, atol=1e-5)


def test_pillar_cap_in_eval_mode():
    grid = BEVGridSpec(pc_range=(-8.0, -8.0, -3.0, 8.0, 8.0, 1.0), voxel_size=(1.0, 1.0, 4.0))
    enc = PillarEncoder(grid=grid, out_channels=4, max_pillars_train=5, max_pillars_test=7).eval()
    pts = torch.from_numpy(np.random.default_rng(0).uniform(-8, 8, (400, 4)).astype(np.float32))
    assert int(enc([pts]).occupancy.sum()) == 7
    assert voxelize([pts], grid=grid, max_points=32, max_voxels=10**6).num_voxels > 7


def test_camera_only_composition_is_expressible():
    """A model without a LiDAR encoder: the parts compose, and agents without a camera send nothing."""
    from bm2cp.data.sample import Batch
    from bm2cp.models.backbones.resnet_bev import ResNetBEVBackbone
    from bm2cp.models.comm.dense import DenseCommunication
    from bm2cp.models.collaboration import FeatureFusion, NoCollaboration
    from bm2cp.models.detector import CollaborativeDetector
    from bm2cp.models.fusion.collab import MaxFusion
    from bm2cp.models.heads.anchor_head import AnchorHead
    from bm2cp.models.parts import CameraEncoder, CameraFeatures

    grid = BEVGridSpec(pc_range=(-12.8, -6.4, -3.0, 12.8, 6.4, 1.0), voxel_size=(0.8, 0.8, 4.0))

    class LearnedMapCamera(CameraEncoder):
        """Test double: a learned BEV map for every agent with a camera."""

        def __init__(self) -> None:
            super().__init__()
            self.grid, self.out_channels = grid, 8
            self.map = torch.nn.Parameter(torch.randn(8, grid.ny, grid.nx))

        def forward(self, batch: Batch) -> CameraFeatures:
            on = batch.has_camera.float().view(-1, 1, 1, 1)
            return CameraFeatures(bev=self.map[None] * on, grid=grid, valid=batch.has_camera,
                                  occupancy=on.expand(-1, 1, grid.ny, grid.nx))

    backbone = ResNetBEVBackbone(in_channels=8, layers=[1, 1], strides=[1, 2], filters=[8, 8],
                                 upsample_strides=[1, 2], upsample_filters=[8, 8], shrink_channels=None)
    model = CollaborativeDetector(
        lidar_encoder=None, camera_encoder=LearnedMapCamera(), backbone=backbone,
        head=AnchorHead(in_channels=16, grid=grid),
        collaboration=FeatureFusion(communication=DenseCommunication(), fusion=MaxFusion(channels=16)),
    )
    assert model.modalities == "camera"
    batch = Batch(record_len=torch.tensor([3]), to_ego=torch.eye(4).expand(3, 4, 4).clone(), points=[None] * 3,
                  cameras=None, has_lidar=torch.zeros(3, dtype=torch.bool),
                  has_camera=torch.tensor([True, False, True]), gt_boxes=[torch.tensor([[1.0, 0.5, -1.0, 3.9, 1.6, 1.5, 0.2]])])
    out = model(batch)
    model.loss(out, batch).total.backward()
    assert model.camera_encoder.map.grad.abs().sum() > 0
    assert [m.sender for m in out.messages[0]] == [2]
    assert len(model.postprocess(out, batch)) == 1
    with pytest.raises(ValueError, match="LiDAR or a camera"):
        CollaborativeDetector(lidar_encoder=None, backbone=backbone, head=model.head, collaboration=NoCollaboration())
