"""Lift-Splat camera encoder of BM2CP with cooperative depth, for any number of cameras per agent.

Per valid camera: the :class:`ImageEncoder` gives depth logits (D bins) and C-channel features at stride ``s``;
the depth distribution is the softmax of the logits, except at feature pixels with a projected LiDAR depth
(:class:`CooperativeDepth`), where it is replaced by a one-hot at the projected bin (the paper's "no extra
operation is required" for projected pixels: the LiDAR depth is taken as certain). Each (pixel, bin) is lifted
to the 3-D point at the bin's centre depth on the pixel's ray (:mod:`frustum`) and carries
``p(bin) * feature(pixel)`` into the BEV cell of its agent's grid, in that agent's own LiDAR frame
(:mod:`splat`). The single camera Z cell spans ``z_range``, by default the detection grid's z range (the paper's
camera voxels share the LiDAR voxel space, Sec. 3.2), so frustum points above or below the detected volume add
nothing.

Coverage (``occupancy``, what makes a cell a "camera voxel" for the modal fusion) is geometric: a cell is
covered when the vertical segment at its centre over ``z_range`` meets some valid camera's viewing frustum
(optical depth in ``[d_min, d_max]``, inside the image; :func:`frustum_coverage`), whatever the predicted
depth. The paper's camera voxels are the voxels the camera frustum lifts into (Sec. 3.2); a threshold on the
predicted depth mass instead turns cells the camera sees, but whose depth puts little mass there, into
LiDAR-only cells. The continuous test is used rather than the cells the frustum's bin-centre samples hit: at
lite (stride 8, 48 LID bins) far cells fall between the samples of neighbouring rays and bins, and these
samples reach only about as many LiDAR cells in view as the depth-mass threshold did. A covered cell that no
sample reaches has a zero camera feature (the camera says nothing about it, as for a near-zero depth mass).

Normalisation: a cell's feature is the sum of its lifted features divided by the number of distinct rays
(camera, feature pixel) that reach it, i.e. the mean over the rays that see the cell of that ray's
``p(depth in cell) * feature``. The plain Lift-Splat sum grows with how many frustum samples fall in a cell (near
cells collect many rays and many fine LID bins), so its scale spans orders of magnitude across the grid. A
mass-weighted mean (sum / sum of p) would remove the depth: along a single ray it is the pixel's feature on
every cell the ray crosses, and its gradient scales as 1 / mass. The ray mean keeps ``p`` as the cell's evidence,
is bounded by the largest pixel feature, and divides by a constant of the geometry (no gradient through it).

Invalid cameras (``CameraBatch.valid`` False) are not encoded at all. The depth-loss targets
(:class:`CooperativeDepthResult` ``target``) travel with the features; the loss itself is
:class:`bm2cp.models.camera.depth_loss.DepthLoss`. The depth messages of the cooperative depth are the features'
``messages`` (the detector adds them to the model output).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F

from bm2cp.data.sample import Batch
from bm2cp.models.camera.depth_bins import BinMode, DepthBins
from bm2cp.models.camera.frustum import frustum_coverage, frustum_points
from bm2cp.models.camera.image_encoder import ImageEncoder
from bm2cp.models.camera.splat import cell_index, scatter_cells
from bm2cp.models.comm.message import Message
from bm2cp.models.depth.cooperative import CooperativeDepth, DepthSources
from bm2cp.models.parts import BEVGridSpec, CameraEncoder, CameraFeatures


@dataclass
class BM2CPCameraFeatures(CameraFeatures):
    """:class:`CameraFeatures` plus the cooperative-depth products.

    Attributes:
        depth_source: optional (A_tot, N_cam, h, w) int8 per-pixel source (0 predicted, 1 own, 2 nearby).
        depth_target: optional (A_tot, N_cam, h, w) int64 depth-loss target bin, -1 where none (and on invalid
            cameras, whose ``depth_logits`` are zeros).
    """

    depth_source: torch.Tensor | None = None
    depth_target: torch.Tensor | None = None


class LiftSplatEncoder(CameraEncoder):
    """Images (+ own / nearby LiDAR for depth) -> camera BEV per agent on ``grid``.

    Args:
        grid: the BEV grid (must equal the LiDAR encoder's); only its x / y extent and cell size are used.
        out_channels: camera BEV channels (equal to the LiDAR channels for the modal fusion).
        num_bins, d_min, d_max, bin_mode: depth discretisation (field: 48 LID bins over [2, 50] m on OPV2V).
        widths, blocks_per_stage, head_channels: image encoder size (stride ``2 ** len(widths)``).
        z_range: z extent of the single camera Z cell in the agent's LiDAR frame; ``None``: the grid's z range.
        depth_sources: which projected depths lift the features (:class:`DepthSources`; default BM2CP's
            cooperative depth from every agent).
    """

    def __init__(
        self,
        *,
        grid: BEVGridSpec,
        out_channels: int,
        num_bins: int = 48,
        d_min: float = 2.0,
        d_max: float = 50.0,
        bin_mode: BinMode = "LID",
        widths: tuple[int, ...] = (32, 64, 96),
        blocks_per_stage: int = 1,
        head_channels: int = 64,
        z_range: tuple[float, float] | None = None,
        depth_sources: DepthSources | None = None,
    ) -> None:
        super().__init__()
        self.grid = grid
        self.out_channels = out_channels
        self.bins = DepthBins(d_min=d_min, d_max=d_max, num_bins=num_bins, mode=bin_mode)
        self.encoder = ImageEncoder(
            widths=tuple(widths), blocks_per_stage=blocks_per_stage, head_channels=head_channels,
            num_bins=num_bins, out_channels=out_channels,
        )
        self.depth = CooperativeDepth(bins=self.bins, sources=depth_sources)
        z_lo, z_hi = (grid.pc_range[2], grid.pc_range[5]) if z_range is None else z_range
        if not z_lo < z_hi:
            raise ValueError(f"camera z_range: need z_min < z_max, got {z_lo}, {z_hi}")
        self.z_range = (float(z_lo), float(z_hi))
        ny, nx = grid.shape
        ys = grid.pc_range[1] + (torch.arange(ny, dtype=torch.float64) + 0.5) * grid.voxel_size[1]
        xs = grid.pc_range[0] + (torch.arange(nx, dtype=torch.float64) + 0.5) * grid.voxel_size[0]
        yy, xx = torch.meshgrid(ys, xs, indexing="ij")
        # (ny * nx, 2) cell centres (x, y), row-major like the BEV maps.
        self.register_buffer("cell_centres", torch.stack([xx, yy], dim=-1).reshape(-1, 2).float(), persistent=False)

    def _empty(self, batch: Batch) -> BM2CPCameraFeatures:
        a_tot = int(batch.has_camera.shape[0])
        ny, nx = self.grid.shape
        device = batch.to_ego.device
        return BM2CPCameraFeatures(
            bev=torch.zeros(a_tot, self.out_channels, ny, nx, device=device),
            grid=self.grid,
            valid=torch.zeros(a_tot, dtype=torch.bool, device=device),
            occupancy=torch.zeros(a_tot, 1, ny, nx, device=device),
            depth_bins=self.bins.edges,
            messages=[[] for _ in range(batch.batch_size)],
        )

    def depth_messages(self, batch: Batch, sender: int) -> list[list[Message]]:
        """The depth messages batch row ``sender`` sends the other agents of its sample from its own LiDAR
        alone (the other rows' cameras and poses are what they broadcast; their sensors are not read): the
        messages of :meth:`forward` whose sender is that row."""
        cams = batch.cameras
        if cams is None or batch.points[sender] is None or not bool(batch.has_lidar[sender]):
            return [[] for _ in range(batch.batch_size)]
        valid = cams.valid & batch.has_camera.to(cams.valid.device)[:, None]
        _, _, _, height, width = cams.images.shape
        only = torch.zeros_like(batch.has_lidar)
        only[sender] = True
        coop = self.depth(
            points=[p if a == sender else None for a, p in enumerate(batch.points)], has_lidar=only,
            to_ego=batch.to_ego, record_len=batch.record_len, intrinsics=cams.intrinsics,
            cam_to_lidar=cams.cam_to_lidar, cam_valid=valid, image_size=(height, width),
            feature_size=self.encoder.feature_size(height, width), stride=self.encoder.stride,
        )
        return coop.messages

    def forward(self, batch: Batch, *, received_depth: list[list[Message]] | None = None) -> BM2CPCameraFeatures:
        cams = batch.cameras
        if cams is None:
            return self._empty(batch)
        valid = cams.valid & batch.has_camera.to(cams.valid.device)[:, None]
        if not bool(valid.any()):
            return self._empty(batch)
        a_tot, n_cam, _, height, width = cams.images.shape
        h, w = self.encoder.feature_size(height, width)
        stride = self.encoder.stride
        sel = torch.nonzero(valid.reshape(-1), as_tuple=False).reshape(-1)  # valid cameras, flat (a * N_cam + n)
        images = cams.images.reshape(a_tot * n_cam, 3, height, width)
        out = self.encoder(images if sel.numel() == a_tot * n_cam else images.index_select(0, sel))
        logits, feats = out.depth_logits, out.features  # (M, D, h, w), (M, C, h, w)

        coop = self.depth(
            points=batch.points, has_lidar=batch.has_lidar, to_ego=batch.to_ego, record_len=batch.record_len,
            intrinsics=cams.intrinsics, cam_to_lidar=cams.cam_to_lidar, cam_valid=valid,
            image_size=(height, width), feature_size=(h, w), stride=stride, received=received_depth,
        )
        proj = coop.bins.reshape(a_tot * n_cam, h, w).index_select(0, sel)  # (M, h, w)

        prob = torch.softmax(logits, dim=1)
        one_hot = F.one_hot(proj.clamp(min=0), self.bins.num_bins).permute(0, 3, 1, 2).to(prob.dtype)
        prob = torch.where((proj >= 0)[:, None], one_hot, prob)

        intrinsics = cams.intrinsics.reshape(-1, 3, 3).index_select(0, sel)
        cam_to_lidar = cams.cam_to_lidar.reshape(-1, 4, 4).index_select(0, sel)
        agent = torch.div(sel, n_cam, rounding_mode="floor")
        bev, _ = self._lift_splat(
            prob=prob, feats=feats, intrinsics=intrinsics, cam_to_lidar=cam_to_lidar, agent=agent,
            num_agents=a_tot, stride=stride,
        )
        seen = frustum_coverage(
            intrinsics=intrinsics, cam_to_lidar=cam_to_lidar, image_size=(height, width),
            depth_range=(self.bins.d_min, self.bins.d_max), cell_centres=self.cell_centres, z_range=self.z_range,
        )  # (M, ny * nx)
        ny, nx = self.grid.shape
        occupancy = seen.new_zeros(a_tot, ny * nx, dtype=bev.dtype).index_add_(0, agent, seen.to(bev.dtype)) > 0
        full_logits = logits.new_zeros(a_tot * n_cam, *logits.shape[1:]).index_copy(0, sel, logits)
        return BM2CPCameraFeatures(
            bev=bev,
            grid=self.grid,
            valid=valid.any(dim=1),
            occupancy=occupancy.view(a_tot, 1, ny, nx).to(bev.dtype),
            depth_logits=full_logits.view(a_tot, n_cam, *logits.shape[1:]),
            depth_bins=self.bins.edges,
            depth_source=coop.source,
            depth_target=torch.where(valid[:, :, None, None], coop.target, torch.full_like(coop.target, -1)),
            messages=coop.messages,
        )

    def _lift_splat(
        self,
        *,
        prob: torch.Tensor,
        feats: torch.Tensor,
        intrinsics: torch.Tensor,
        cam_to_lidar: torch.Tensor,
        agent: torch.Tensor,
        num_agents: int,
        stride: int,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """prob (M, D, h, w), feats (M, C, h, w) -> ray-mean BEV (A, C, ny, nx) and rays per cell (A, 1, ny, nx).

        The ray count is geometry only (no gradient); cells no ray reaches are zero in both.
        """
        m, d, h, w = prob.shape
        c = feats.shape[1]
        pts = frustum_points(
            intrinsics=intrinsics.float(), cam_to_lidar=cam_to_lidar.float(), depths=self.bins.centers,
            h=h, w=w, stride=stride,
        ).reshape(-1, 3)  # (M * D * h * w, 3), geometry needs no gradient
        grid = self.grid
        cam_of_point = torch.div(torch.arange(pts.shape[0], device=pts.device), d * h * w, rounding_mode="floor")
        flat = cell_index(points=pts, group=agent.index_select(0, cam_of_point), grid=grid, z_range=self.z_range)
        # A straight ray meets a cell's (convex) box in one segment and the bin centres increase in depth, so a
        # ray's samples in one cell are consecutive bins: the ray enters a cell where its cell differs from the
        # previous bin's. Counting entries counts the distinct rays per cell.
        by_ray = flat.view(m, d, h * w)
        entry = torch.ones_like(by_ray, dtype=torch.bool)
        entry[:, 1:] = by_ray[:, 1:] != by_ray[:, :-1]
        kept = torch.nonzero(flat >= 0, as_tuple=False).reshape(-1)
        # Only kept frustum points are materialised as (P, C) features; pixel of point = (cam, row, col).
        cam_of = cam_of_point.index_select(0, kept)
        pix_of = cam_of * (h * w) + kept % (h * w)
        p = prob.reshape(-1).index_select(0, kept)  # flat (cam, bin, row, col) order matches pts
        weighted = feats.permute(0, 2, 3, 1).reshape(m * h * w, c).index_select(0, pix_of) * p[:, None]
        # The entry indicator rides the same scatter as one extra (gradient-free) channel.
        weighted = torch.cat([weighted, entry.reshape(-1).index_select(0, kept).to(weighted.dtype)[:, None]], dim=1)
        out = scatter_cells(flat=flat.index_select(0, kept), features=weighted, num_groups=num_agents, grid=grid)
        total, rays = out[:, :c], out[:, c:].detach()
        return total / rays.clamp(min=1.0), rays
