"""LiDAR-guided filter of camera-only voxels (paper Sec. 3.3, Eq. 5) with a trainable hard threshold.

The paper's guidance ``A = [MHA(V^l, V^c, V^c) > 0.5]`` keeps a camera-only voxel when the LiDAR context attends
to it. Reading (global attention over every LiDAR voxel is quadratic in cells, so it is made tractable):

- *Queries* are LiDAR tokens: the LiDAR BEV features average-pooled over occupied cells into a fixed
  ``token_grid`` (``T = ty * tx`` tokens, each the mean of the non-empty LiDAR cells of its window; windows
  without LiDAR are masked out). Cost ``O(T * K)`` for ``K`` camera-only cells instead of ``O(cells^2)``.
- *Keys* are the camera-only voxel features; *values* are those features themselves (``{v~_C} = A * V^c``).
- Multi-head scaled dot product with learned projections ``W_q, W_k``: ``s_h(t, k) = q_ht . k_hk / sqrt(d_h)``.
  A camera voxel's attention under head ``h`` is the soft maximum over the LiDAR tokens,
  ``l_hk = logsumexp_t s_h(t, k) - log T_valid`` (how strongly the best-matching LiDAR context attends to it),
  and the heads are mixed by a learned linear map into one weight ``w_k = sigmoid(sum_h g_h l_hk + b)`` in [0, 1].
- Threshold 0.5 by a straight-through estimator: the forward pass multiplies by the hard mask ``w > 0.5``,
  the backward pass uses the gradient of ``w`` (the release's hard ``where`` never trains its weights).

An agent without LiDAR tokens (no LiDAR, or nothing in range) keeps its camera voxels unchanged: the identity
mapping of the paper's missing-sensor workflow.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn


def straight_through_threshold(weight: torch.Tensor, threshold: float) -> torch.Tensor:
    """Hard ``weight > threshold`` (0 / 1) in the forward pass, gradient of ``weight`` in the backward pass."""
    hard = (weight > threshold).to(weight.dtype)
    return hard + (weight - weight.detach())  # the bracket is exactly 0 forward, so the mask is exactly 0 / 1


class CameraVoxelFilter(nn.Module):
    """Per camera-only cell a weight in [0, 1] from multi-head attention of LiDAR tokens, and its hard mask.

    Args:
        channels: feature channels of both modalities.
        num_heads: attention heads (``channels`` must divide by it).
        token_grid: (ty, tx) pooled LiDAR token grid.
        threshold: keep threshold of the weight (paper: 0.5).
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
        self.q = nn.Linear(channels, channels)
        self.k = nn.Linear(channels, channels)
        self.mix = nn.Linear(num_heads, 1)
        # Start permissive (w ~ 0.73 keeps camera voxels) so the detector first learns to use them, then to drop.
        nn.init.constant_(self.mix.bias, 1.0)

    def lidar_tokens(self, lidar: torch.Tensor, occupied: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """lidar (A, C, ny, nx), occupied (A, 1, ny, nx) -> tokens (A, T, C) and token validity (A, T)."""
        occ = occupied.to(lidar.dtype)
        summed = F.adaptive_avg_pool2d(lidar * occ, self.token_grid)
        frac = F.adaptive_avg_pool2d(occ, self.token_grid)
        tokens = summed / frac.clamp(min=1e-6)
        return tokens.flatten(2).transpose(1, 2), frac.flatten(1) > 0

    def forward(
        self, *, lidar: torch.Tensor, lidar_occupied: torch.Tensor, camera: torch.Tensor, camera_only: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Weights and straight-through masks on the camera-only cells.

        Args:
            lidar: (A, C, ny, nx) LiDAR BEV; lidar_occupied: (A, 1, ny, nx) bool.
            camera: (A, C, ny, nx) camera BEV; camera_only: (A, 1, ny, nx) bool cells to filter.

        Returns:
            weight (A, 1, ny, nx) in [0, 1] (1 off the camera-only cells and for agents without LiDAR tokens) and
            mask (A, 1, ny, nx): hard 0 / 1 forward, ``weight``'s gradient backward.
        """
        a, c, ny, nx = camera.shape
        tokens, token_ok = self.lidar_tokens(lidar, lidar_occupied)
        q = self.q(tokens).view(a, -1, self.num_heads, self.head_dim)  # (A, T, H, dh)
        weight = camera.new_ones(a, ny * nx)
        cells = camera_only.reshape(a, ny * nx)
        cam_flat = camera.flatten(2).transpose(1, 2)  # (A, cells, C)
        for i in range(a):  # agents, not cells: each agent's keys only meet its own LiDAR tokens
            idx = torch.nonzero(cells[i], as_tuple=False).reshape(-1)
            n_tok = int(token_ok[i].sum())
            if idx.numel() == 0 or n_tok == 0:
                continue
            k = self.k(cam_flat[i].index_select(0, idx)).view(-1, self.num_heads, self.head_dim)  # (K, H, dh)
            scores = torch.einsum("thd,khd->hkt", q[i][token_ok[i]], k) / math.sqrt(self.head_dim)
            logit = torch.logsumexp(scores, dim=-1) - math.log(n_tok)  # (H, K)
            w = torch.sigmoid(self.mix(logit.t())).reshape(-1)
            weight = weight.index_put((torch.full_like(idx, i), idx), w)
        weight = weight.view(a, 1, ny, nx)
        return weight, straight_through_threshold(weight, self.threshold)
