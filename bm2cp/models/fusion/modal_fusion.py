"""BM2CP modal fusion of LiDAR and camera BEV features per agent (paper Sec. 3.3, Table 3a).

Cells (= voxels: pillars and the single camera Z cell give one Z layer) are categorised by which sensor
sensed them (:mod:`modal_categories`), from the encoders' occupancies of *valid* agents only. The camera's
occupancy may be any coverage (depth mass or frustum): only ``occupancy > 0`` is used, and a covered cell with
zero camera features fuses exactly as a LiDAR-only one (the residual below).

Each strategy is a class (Table 3a's rows), sharing the categorisation of :class:`CategorisedModalFusion`:

- :class:`BiasedModalFusion` (BM2CP, LiDAR-guided): hybrid ``v~_H = v_L + W_C (ReLU(Conv(v_L)) * v_C)`` (1x1 convolutions: the
  paper fuses "cells from the same position"); camera-only ``A * v_C`` with the LiDAR-guided
  :class:`CameraVoxelFilter` (soft in training, hard at test); LiDAR-only and normal cells: identity.
- :class:`EqualModalFusion` (the ablation's symmetric fusion, our reading): hybrid ``v~_H = v_L + W_C v_C`` with no LiDAR gating,
  camera-only cells unfiltered, LiDAR-only identity.
- :class:`SumModalFusion` (no modal fusion, our reading of "No"): ``v_L + v_C`` in every cell.

Residual hybrid (our choice): the paper's ``Conv([ReLU(Conv(v_L)) * v_C, v_L])`` (Fig. 3a) is linear in its
input, ``W_C (g * v_C) + W_L v_L + b``; we fix ``W_L = I`` and ``b = 0`` (a residual in the sense of He et al.
2016), so with ``v_C = 0`` the hybrid output is exactly ``v_L``. The paper's missing-sensor workflow passes a
camera-less agent's LiDAR cells by identity; with the replacing form those cells would be out of distribution for
everything after the fusion, with the residual they are the same features the hybrid cells start from.

Missing sensors need no special path: an agent without camera has no camera / hybrid cells (its LiDAR cells pass
by identity), one without LiDAR has only camera and normal cells, which pass unfiltered (no LiDAR tokens).
The output's ``modality`` holds every cell's category for the preference map.
"""

from __future__ import annotations

import abc

import torch
from torch import nn

from bm2cp.models.fusion.modal_categories import voxel_categories
from bm2cp.models.fusion.modal_filter import CameraVoxelFilter
from bm2cp.models.parts import AgentFeatures, CameraFeatures, CameraFilterResult, CellModality, ModalFusion


def _zeros_like_other(other: AgentFeatures, channels: int) -> AgentFeatures:
    a, _, ny, nx = other.bev.shape
    return AgentFeatures(
        bev=other.bev.new_zeros(a, channels, ny, nx),
        grid=other.grid,
        valid=torch.zeros_like(other.valid),
        occupancy=other.occupancy.new_zeros(a, 1, ny, nx),
    )


class CategorisedModalFusion(ModalFusion, abc.ABC):
    """LiDAR + camera BEV (same grid, same channels) -> fused BEV with per-cell modality; subclasses fuse the
    categorised cells (:meth:`_fuse`).

    Args:
        channels: channels of both inputs and of the output.
    """

    def __init__(self, *, channels: int) -> None:
        super().__init__()
        self.out_channels = channels

    def forward(self, lidar: AgentFeatures | None, camera: CameraFeatures | None) -> AgentFeatures:
        if lidar is None and camera is None:
            raise ValueError("modal fusion needs at least one of the LiDAR and camera features")
        if lidar is None:
            lidar = _zeros_like_other(camera, self.out_channels)
        if camera is None:
            camera = _zeros_like_other(lidar, self.out_channels)
        for name, f in (("LiDAR", lidar), ("camera", camera)):
            if f.channels != self.out_channels:
                raise ValueError(
                    f"{name} features have {f.channels} channels, modal fusion expects {self.out_channels}"
                )
        if lidar.bev.shape[-2:] != camera.bev.shape[-2:]:
            raise ValueError(f"LiDAR grid {tuple(lidar.bev.shape[-2:])} != camera grid {tuple(camera.bev.shape[-2:])}")
        occ_l = (lidar.occupancy > 0) & lidar.valid.view(-1, 1, 1, 1)
        occ_c = (camera.occupancy > 0) & camera.valid.view(-1, 1, 1, 1)
        cat = voxel_categories(occ_l, occ_c)  # (A, 1, ny, nx)
        v_l = lidar.bev * occ_l.to(lidar.bev.dtype)
        v_c = camera.bev * occ_c.to(camera.bev.dtype)
        fused, filtered = self._fuse(v_l, v_c, occ_l, cat)
        return AgentFeatures(
            bev=fused,
            grid=lidar.grid,
            valid=lidar.valid | camera.valid,
            occupancy=torch.maximum(occ_l, occ_c).to(fused.dtype),
            modality=cat,
            camera_filter=None if filtered is None else CameraFilterResult(
                weight=filtered[0], scored=filtered[1], grid=lidar.grid),
        )

    @abc.abstractmethod
    def _fuse(
        self, v_l: torch.Tensor, v_c: torch.Tensor, occ_l: torch.Tensor, cat: torch.Tensor
    ) -> tuple[torch.Tensor, tuple[torch.Tensor, torch.Tensor] | None]:
        """Masked LiDAR / camera maps (A, C, ny, nx), the LiDAR occupancy and the cell categories -> fused map,
        and for a strategy that filters camera-only cells its (weight, scored cells) maps (A, 1, ny, nx)."""


def _blend(v_l: torch.Tensor, fused_h: torch.Tensor, fused_c: torch.Tensor, cat: torch.Tensor) -> torch.Tensor:
    """Hybrid cells from ``fused_h``, camera-only ones from ``fused_c``, LiDAR-only ones ``v_l``, normal ones 0."""
    h, c, l = ((cat == int(m)).to(v_l.dtype) for m in (CellModality.HYBRID, CellModality.CAMERA, CellModality.LIDAR))
    return h * fused_h + c * fused_c + l * v_l


class BiasedModalFusion(CategorisedModalFusion):
    """BM2CP's LiDAR-guided fusion (module docstring).

    Args:
        channels: as :class:`CategorisedModalFusion`.
        num_heads, token_grid, filter_threshold: the camera filter's settings (:class:`CameraVoxelFilter`).
    """

    def __init__(self, *, channels: int, num_heads: int = 4, token_grid: tuple[int, int] = (8, 16),
                 filter_threshold: float = 0.5) -> None:
        super().__init__(channels=channels)
        self.gate = nn.Conv2d(channels, channels, 1)
        self.hybrid = nn.Conv2d(channels, channels, 1, bias=False)  # W_C: no bias, so f(v_L, 0) = 0
        self.filter = CameraVoxelFilter(channels=channels, num_heads=num_heads, token_grid=token_grid,
                                        threshold=filter_threshold)

    def _fuse(self, v_l: torch.Tensor, v_c: torch.Tensor, occ_l: torch.Tensor, cat: torch.Tensor) -> torch.Tensor:
        fused_h = v_l + self.hybrid(torch.relu(self.gate(v_l)) * v_c)
        # Only camera-only cells that hold a camera feature are filtered: the frustum covers many cells no
        # lifted pixel reaches (zero features, about 90 % of them at lite), where any weight gives the same 0
        # and the same (zero) gradient, and the filter's cost is linear in the cells it scores.
        lifted = (cat == int(CellModality.CAMERA)) & (v_c != 0).any(dim=1, keepdim=True)
        weight, mask = self.filter(lidar=v_l, lidar_occupied=occ_l, camera=v_c, camera_only=lifted)
        scored = lifted & occ_l.flatten(1).any(dim=1).view(-1, 1, 1, 1)  # agents with LiDAR tokens
        return _blend(v_l, fused_h, mask * v_c, cat), (weight, scored)


class EqualModalFusion(CategorisedModalFusion):
    """Table 3a's symmetric fusion: hybrid ``v_L + W_C v_C``, camera-only cells unfiltered."""

    def __init__(self, *, channels: int) -> None:
        super().__init__(channels=channels)
        self.hybrid = nn.Conv2d(channels, channels, 1, bias=False)

    def _fuse(self, v_l: torch.Tensor, v_c: torch.Tensor, occ_l: torch.Tensor, cat: torch.Tensor) -> torch.Tensor:
        return _blend(v_l, v_l + self.hybrid(v_c), v_c, cat), None


class SumModalFusion(CategorisedModalFusion):
    """Table 3a's "no modal fusion": ``v_L + v_C`` in every cell."""

    def _fuse(self, v_l: torch.Tensor, v_c: torch.Tensor, occ_l: torch.Tensor, cat: torch.Tensor) -> torch.Tensor:
        return v_l + v_c, None
