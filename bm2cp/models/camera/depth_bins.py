"""Discrete depth bins for categorical depth (CaDDN, Reading et al. 2021).

Depth is the distance along the camera's optical axis (OpenCV z), in metres. Two spacings:

- ``"LID"`` (linear-increasing discretisation): bin widths grow linearly with the index, so near bins are fine and
  far bins coarse. Edges ``e_i = d_min + (d_max - d_min) * i (i + 1) / (D (D + 1))`` for ``i = 0 .. D``.
- ``"UD"`` (uniform): ``e_i = d_min + (d_max - d_min) * i / D``.

A depth in ``[d_min, d_max)`` belongs to the bin whose edges enclose it; depths outside the range have no bin
(index -1). The depth a bin stands for when lifting is the midpoint of its edges.
"""

from __future__ import annotations

from typing import Literal

import torch
from torch import nn

from bm2cp.errors import ConfigError

BinMode = Literal["LID", "UD"]


class DepthBins(nn.Module):
    """Depth discretisation with ``num_bins`` classes over ``[d_min, d_max)`` metres.

    The edges live in a non-persistent buffer, so they follow ``.to(device)`` without entering checkpoints.
    """

    def __init__(self, *, d_min: float, d_max: float, num_bins: int, mode: BinMode = "LID") -> None:
        super().__init__()
        if not 0.0 < d_min < d_max:
            raise ConfigError(f"depth bins: need 0 < d_min < d_max, got d_min={d_min}, d_max={d_max}")
        if num_bins < 1:
            raise ConfigError(f"depth bins: num_bins must be >= 1, got {num_bins}")
        if mode not in ("LID", "UD"):
            raise ConfigError(f"depth bins: mode must be 'LID' or 'UD', got {mode!r}")
        self.d_min, self.d_max, self.num_bins, self.mode = float(d_min), float(d_max), int(num_bins), mode
        i = torch.arange(num_bins + 1, dtype=torch.float64)
        if mode == "LID":
            edges = d_min + (d_max - d_min) * i * (i + 1) / (num_bins * (num_bins + 1))
        else:
            edges = d_min + (d_max - d_min) * i / num_bins
        self.register_buffer("edges", edges.float(), persistent=False)

    @property
    def centers(self) -> torch.Tensor:
        """(D,) depth of each bin (midpoint of its edges), metres."""
        return 0.5 * (self.edges[1:] + self.edges[:-1])

    def index(self, depth: torch.Tensor) -> torch.Tensor:
        """Bin index of each depth (any shape, metres) as int64; -1 outside ``[d_min, d_max)`` or non-finite."""
        d = depth.to(self.edges.dtype)
        # searchsorted on the edges is exact for both spacings (no closed-form rounding at bin boundaries).
        idx = torch.searchsorted(self.edges, d.contiguous(), right=True) - 1
        inside = torch.isfinite(d) & (d >= self.d_min) & (d < self.d_max)
        return torch.where(inside, idx.clamp(0, self.num_bins - 1), torch.full_like(idx, -1))
