"""LiDAR-guided filter of camera-only voxels (paper Sec. 3.3, Eq. 5): soft in training, hard at test.

The paper's guidance ``A = [MHA(V^l, V^c, V^c) > 0.5]`` keeps a camera-only voxel when the LiDAR context attends
to it. Reading (global attention over every LiDAR voxel is quadratic in cells, so it is made tractable):

- *Queries* are LiDAR tokens: the LiDAR BEV features average-pooled over occupied cells into a fixed
  ``token_grid`` (``T = ty * tx`` tokens, each the mean of the non-empty LiDAR cells of its window, placed at their
  centroid; windows without LiDAR are masked out). Cost ``O(T * K)`` for ``K`` camera-only cells.
- *Keys* are the camera-only voxel features; *values* are those features themselves (``{v~_C} = A * V^c``).
- Score of head ``h``: ``s_h(t, k) = q_ht . k_hk / sqrt(d_h) + b_h(p_k - p_t)``. The paper names no positional
  information; the MHA it cites (Vaswani et al. 2017) has positional encodings, and without them a camera voxel's
  weight could not depend on *where* the LiDAR is. ``b_h`` is a learned relative-position bias (Shaw et al. 2018)
  in a Fourier basis, ``b_h(d) = sum_f g_hf cos(w_f d)`` per BEV axis (``w_f = pi 2^f`` on coordinates
  normalised to [0, 1]; ``f < 1 + ceil(log2 t)`` so the finest period is two token windows).
- A camera voxel's attention under head ``h`` is the soft maximum over the LiDAR tokens,
  ``l_hk = logsumexp_t s_h(t, k) - log T_valid``, and the heads are mixed by a learned linear map into one weight
  ``w_k = sigmoid(sum_h m_h l_hk + b)`` in [0, 1].
- Training multiplies the camera voxel by ``w`` (every parameter gets a gradient, the camera encoder included
  in proportion to ``w``); evaluation applies the paper's hard ``w > threshold``.

Initialisation (a LiDAR-guided prior that training refines): the key projection starts at zero, so the first
scores are the position bias alone; ``g`` starts uniform with peak ``b_h(0) = log T``, so a camera voxel at a
LiDAR token scores as much as all ``T`` tokens at zero bias together (``l ~ log 2``), one far from every token
``l ~ 0``; heads are averaged (``m_h = 1/H``) and ``b = 0`` (zero attention sits on the 0.5 threshold).

Learning signal: the detection loss, through the soft weight (the paper's only one), and, when
``modal.filter_loss_weight`` is set (the presets), a class-balanced BCE of the weight on the GT footprint
(:mod:`bm2cp.models.fusion.filter_loss`, our addition: through detection alone the weights stay at their
prior). The positional bias is what lets the task loss teach the filter at all (without it a seeded synthetic
task, tests/models/test_bm2cp_modal.py, keeps near and far noise alike).

An agent without LiDAR tokens (no LiDAR, or nothing in range) keeps its camera voxels unchanged: the identity
mapping of the paper's missing-sensor workflow. Camera-only agents are padded to the batch's most cells, so the
whole batch is one product (no per-agent loop).
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn


#: Score of a token window without LiDAR: exp(-1e4) is exactly 0 in float16, float32 and float64, and the score
#: stays finite so that no 0 * inf reaches the backward pass.
_MASKED_SCORE = -1.0e4


def fourier_frequencies(tokens_along_axis: int) -> int:
    """Number of frequencies ``pi 2^f`` whose finest period is two token windows of the axis."""
    return 1 + math.ceil(math.log2(max(int(tokens_along_axis), 1)))


def fourier_features(pos: torch.Tensor, freqs: tuple[int, int]) -> torch.Tensor:
    """pos (..., 2) as (y, x) in [0, 1] -> (..., 2 * (fy + fx)): cos then sin of ``pi 2^f`` times each axis."""
    ang = [pos[..., i : i + 1] * (math.pi * 2.0 ** torch.arange(n, device=pos.device, dtype=pos.dtype))
           for i, n in enumerate(freqs)]
    ang = torch.cat(ang, dim=-1)
    return torch.cat([ang.cos(), ang.sin()], dim=-1)


class CameraVoxelFilter(nn.Module):
    """Per camera-only cell a weight in [0, 1] from multi-head attention of LiDAR tokens, and its mask.

    Args:
        channels: feature channels of both modalities.
        num_heads: attention heads (``channels`` must divide by it).
        token_grid: (ty, tx) pooled LiDAR token grid.
        threshold: keep threshold of the weight at evaluation (paper: 0.5).
    """

    def __init__(
        self, *, channels: int, num_heads: int = 4, token_grid: tuple[int, int] = (8, 16), threshold: float = 0.5
    ) -> None:
        super().__init__()
        if channels % num_heads:
            raise ValueError(f"channels {channels} not divisible by num_heads {num_heads}")
        self.num_heads, self.head_dim = num_heads, channels // num_heads
        self.token_grid = (int(token_grid[0]), int(token_grid[1]))
        self.threshold = float(threshold)
        self.freqs = (fourier_frequencies(self.token_grid[0]), fourier_frequencies(self.token_grid[1]))
        self.q = nn.Linear(channels, channels)
        self.k = nn.Linear(channels, channels)
        self.position_gain = nn.Parameter(torch.empty(num_heads, sum(self.freqs)))  # g_hf
        self.mix = nn.Linear(num_heads, 1)
        nn.init.zeros_(self.k.weight)
        nn.init.zeros_(self.k.bias)
        t = self.token_grid[0] * self.token_grid[1]
        nn.init.constant_(self.position_gain, math.log(t) / sum(self.freqs) if t > 1 else 1.0)
        nn.init.constant_(self.mix.weight, 1.0 / num_heads)
        nn.init.zeros_(self.mix.bias)

    @staticmethod
    def cell_positions(ny: int, nx: int, like: torch.Tensor) -> torch.Tensor:
        """(2, ny, nx) cell centres (y, x) normalised to [0, 1] of the grid."""
        ys = (torch.arange(ny, device=like.device, dtype=like.dtype) + 0.5) / ny
        xs = (torch.arange(nx, device=like.device, dtype=like.dtype) + 0.5) / nx
        return torch.stack(torch.meshgrid(ys, xs, indexing="ij"))

    def lidar_tokens(
        self, lidar: torch.Tensor, occupied: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """lidar (A, C, ny, nx), occupied (A, 1, ny, nx) -> tokens (A, T, C), centroids (A, T, 2), validity (A, T)."""
        occ = occupied.to(lidar.dtype)
        frac = F.adaptive_avg_pool2d(occ, self.token_grid).clamp(min=1e-6)
        tokens = F.adaptive_avg_pool2d(lidar * occ, self.token_grid) / frac
        pos = self.cell_positions(*lidar.shape[-2:], like=lidar).unsqueeze(0)
        centroid = F.adaptive_avg_pool2d(pos * occ, self.token_grid) / frac
        valid = F.adaptive_avg_pool2d(occ, self.token_grid).flatten(1) > 0
        return tokens.flatten(2).transpose(1, 2), centroid.flatten(2).transpose(1, 2), valid

    def position_features(
        self, cell_pos: torch.Tensor, token_pos: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """cell_pos (A, K, 2), token_pos (A, T, 2) -> (A, H, K, 2F) and (A, H, T, 2F) whose dot product is the bias.

        ``(g_h * phi(p_k)) . phi(p_t) = sum_f g_hf cos(w_f (p_k - p_t))``: cos and sin of one frequency share
        ``g_hf`` (``cos a cos b + sin a sin b = cos(a - b)``), so the bias joins the feature scores in one product.
        """
        gain = self.position_gain.repeat(1, 2)[None, :, None, :]  # (1, H, 1, 2F)
        fk = fourier_features(cell_pos, self.freqs)[:, None] * gain
        ft = fourier_features(token_pos, self.freqs)[:, None].expand(-1, self.num_heads, -1, -1)
        return fk, ft

    def forward(
        self, *, lidar: torch.Tensor, lidar_occupied: torch.Tensor, camera: torch.Tensor, camera_only: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Weights and masks on the camera-only cells.

        Args:
            lidar: (A, C, ny, nx) LiDAR BEV; lidar_occupied: (A, 1, ny, nx) bool.
            camera: (A, C, ny, nx) camera BEV; camera_only: (A, 1, ny, nx) bool cells to filter.

        Returns:
            weight (A, 1, ny, nx) in [0, 1] (1 off the camera-only cells and for agents without LiDAR tokens) and
            mask (A, 1, ny, nx): ``weight`` in training, hard ``weight > threshold`` (0 / 1) in evaluation.
        """
        a, c, ny, nx = camera.shape
        weight = camera.new_ones(a, ny * nx)
        cells = camera_only.reshape(a, ny * nx)
        tokens, token_pos, token_ok = self.lidar_tokens(lidar, lidar_occupied)
        n_tok = token_ok.sum(1)
        counts = cells.sum(1)
        k_max = int(counts.max()) if a else 0
        if k_max > 0 and bool((n_tok > 0).any()):
            # Pad every agent to its batch's most camera-only cells: a stable sort puts each agent's cells first.
            order = torch.argsort((~cells).to(torch.uint8), dim=1, stable=True)[:, :k_max]  # (A, K)
            slot_ok = (torch.arange(k_max, device=cells.device) < counts[:, None]) & (n_tok[:, None] > 0)
            cam = camera.flatten(2).transpose(1, 2).gather(1, order[..., None].expand(-1, -1, c))  # (A, K, C)
            pos = self.cell_positions(ny, nx, like=camera).flatten(1).t()[order]  # (A, K, 2)
            q = self.q(tokens).view(a, -1, self.num_heads, self.head_dim).transpose(1, 2)  # (A, H, T, dh)
            k = self.k(cam).view(a, k_max, self.num_heads, self.head_dim).transpose(1, 2)  # (A, H, K, dh)
            pk, pt = self.position_features(pos, token_pos)
            # Windows without LiDAR get a score that exp() takes to exactly 0; agents without any token keep finite
            # scores (their weights are replaced by 1 below), so the backward pass stays NaN-free.
            masked = (~token_ok & (n_tok[:, None] > 0)).to(q.dtype) * _MASKED_SCORE
            ones = k.new_ones(a, self.num_heads, k_max, 1)
            masked = masked[:, None, :, None].expand(-1, self.num_heads, -1, -1)
            # One product for feature scores, position bias and token mask: [k, g * phi(p_k), 1] .
            # [q / sqrt(dh), phi(p_t), mask].
            keys = torch.cat([k, pk, ones], dim=-1)
            queries = torch.cat([q / math.sqrt(self.head_dim), pt, masked], dim=-1)
            scores = keys @ queries.transpose(-1, -2)  # (A, H, K, T)
            logit = torch.logsumexp(scores, dim=-1) - torch.log(n_tok.clamp(min=1).to(scores.dtype))[:, None, None]
            w = torch.sigmoid(self.mix(logit.permute(0, 2, 1))).squeeze(-1)  # (A, K)
            weight = weight.scatter(1, order, torch.where(slot_ok, w, torch.ones_like(w)))
        weight = weight.view(a, 1, ny, nx)
        mask = weight if self.training else (weight > self.threshold).to(weight.dtype)
        return weight, mask
