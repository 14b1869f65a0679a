"""PointPillars LiDAR encoder: in-model pillar voxelisation, pillar feature net, scatter to a BEV map.

Pillar feature net (Lang et al. 2019, as the field configures it): each point ``(x, y, z, i)`` is augmented with
its offset to the pillar's point mean ``(dx_m, dy_m, dz_m)`` and to the pillar centre ``(dx_c, dy_c, dz_c)``
(absolute xyz kept) -> 10 features; one linear (no bias) + BatchNorm + ReLU to C channels; max over the points.
Choice: BatchNorm statistics and the max use only real points (the original pads pillars with zero points
that still enter BN and the max); the result differs only by that padding artefact.
"""

from __future__ import annotations

from typing import Literal, Sequence

import torch
from torch import nn

from bm2cp.data.voxelize import Voxels, voxelize
from bm2cp.models.parts import AgentFeatures, BEVGridSpec, LidarEncoder

#: Points' raw features (x, y, z, intensity) + offsets to mean (3) + offsets to pillar centre (3).
PILLAR_INPUT_FEATURES = 10


class PillarFeatureNet(nn.Module):
    """(V, P, 4) grouped points -> (V, C) pillar features."""

    def __init__(self, *, grid: BEVGridSpec, out_channels: int = 64, bn_momentum: float = 0.01) -> None:
        super().__init__()
        self.grid = grid
        self.linear = nn.Linear(PILLAR_INPUT_FEATURES, out_channels, bias=False)
        self.norm = nn.BatchNorm1d(out_channels, eps=1e-3, momentum=bn_momentum)
        self.out_channels = out_channels

    def forward(self, voxels: Voxels) -> torch.Tensor:
        f = voxels.features
        v, p, nf = f.shape
        if v == 0:
            return f.new_zeros((0, self.out_channels))
        # Work on the real points only (flattened, grouped by pillar), never on the (V, P, C) padded tensor.
        real = torch.arange(p, device=f.device)[None, :] < voxels.num_points[:, None]  # (V, P)
        flat = torch.nonzero(real.reshape(-1)).reshape(-1)
        vid = torch.div(flat, p, rounding_mode="floor")
        pts = f.reshape(v * p, nf).index_select(0, flat)  # (K, F)
        n = voxels.num_points.to(f.dtype)
        mean = pts.new_zeros((v, 3)).index_add_(0, vid, pts[:, :3]) / n[:, None]
        lo = torch.tensor(self.grid.pc_range[:3], device=f.device, dtype=f.dtype)
        vs = torch.tensor(self.grid.voxel_size, device=f.device, dtype=f.dtype)
        centre = lo + (voxels.coords[:, [3, 2, 1]].to(f.dtype) + 0.5) * vs  # (ix, iy, iz) -> metres
        xyz = pts[:, :3]
        aug = torch.cat([pts[:, :4], xyz - mean.index_select(0, vid), xyz - centre.index_select(0, vid)], dim=-1)
        x = torch.relu(self.norm(self.linear(aug)))  # (K, C): BN over real points only
        # Max over each pillar's run of points (every pillar has one). A segment max: its backward costs a
        # fraction of scatter_reduce's (measured), and both split the gradient evenly between tied points.
        return torch.segment_reduce(x, "max", lengths=voxels.num_points, axis=0, unsafe=True)


class PillarEncoder(LidarEncoder):
    """Points of every agent -> (A_tot, C, ny, nx) pillar BEV map in the agent's own frame.

    Args:
        grid: pillar grid (``nz`` must be 1).
        out_channels: C (64 in the field's configuration).
        max_points: points per pillar (32).
        max_pillars_train, max_pillars_test: pillars per agent (32000 / 70000).
        sample_train: point / pillar selection in training (``"random"`` or ``"first"``); test uses ``"first"``.
        bn_momentum: BatchNorm momentum of the pillar feature net.
    """

    def __init__(
        self,
        *,
        grid: BEVGridSpec,
        out_channels: int = 64,
        max_points: int = 32,
        max_pillars_train: int = 32000,
        max_pillars_test: int = 70000,
        sample_train: Literal["first", "random"] = "first",
        bn_momentum: float = 0.01,
    ) -> None:
        super().__init__()
        if grid.nz != 1:
            raise ValueError(f"a pillar grid has one z cell, got nz={grid.nz} for {grid}")
        self.grid = grid
        self.out_channels = out_channels
        self.max_points = max_points
        self.max_pillars_train = max_pillars_train
        self.max_pillars_test = max_pillars_test
        self.sample_train = sample_train
        self.pfn = PillarFeatureNet(grid=grid, out_channels=out_channels, bn_momentum=bn_momentum)

    def forward(self, points: Sequence[torch.Tensor | None]) -> AgentFeatures:
        device = self.pfn.linear.weight.device
        voxels = voxelize(
            [None if p is None else p.to(device) for p in points],
            grid=self.grid,
            max_points=self.max_points,
            max_voxels=self.max_pillars_train if self.training else self.max_pillars_test,
            mode=self.sample_train if self.training else "first",
        )
        feats = self.pfn(voxels)
        a, ny, nx = len(points), self.grid.ny, self.grid.nx
        flat_idx = voxels.coords[:, 0] * (ny * nx) + voxels.coords[:, 2] * nx + voxels.coords[:, 3]
        canvas = feats.new_zeros((a * ny * nx, self.out_channels)).index_copy(0, flat_idx, feats)
        bev = canvas.reshape(a, ny, nx, self.out_channels).permute(0, 3, 1, 2).contiguous()
        occ = feats.new_zeros(a * ny * nx)
        occ[flat_idx] = 1.0
        valid = torch.tensor([p is not None for p in points], dtype=torch.bool, device=device)
        return AgentFeatures(bev=bev, grid=self.grid, valid=valid, occupancy=occ.reshape(a, 1, ny, nx))
