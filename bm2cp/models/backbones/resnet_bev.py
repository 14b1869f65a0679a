"""ResNet BEV backbone of the PointPillars family (OpenCOOD's ``ResNetBEVBackbone`` + shrink header).

Stages of ResNet basic blocks (the first block of a stage strides), each stage's output upsampled by a
transposed conv to a common resolution and concatenated, then an optional shrink header (two convs with
ReLU, as OpenCOOD's ``DownsampleConv``). Field configuration: layers [3, 4, 5], strides [2, 2, 2], filters
[64, 128, 256], upsample strides [1, 2, 4] to 128 each (384), shrink 384 -> 256 with 3x3 convs: output
stride 2 of the pillar grid.

Centred upsampling (our choice, differs from OpenCOOD): a 3x3 stride-2 conv (padding 1) centres output cell i
on input cell 2i, so a stage of cumulative stride S holds cell i's feature at the centre of input cell S*i, not
at the middle of the S input cells it nominally covers. OpenCOOD's ``ConvTranspose2d(k=u, s=u)`` then paints
it over the u output cells that follow that point: the map shows the stage (S - 1) / 2 input cells further
along +x and +y than where it belongs (0.4 m and 1.2 m for the lite stages 2 and 3). The ego learns to live
with a fixed offset, but a collaborator's offset turns with its heading once its map is warped into the ego
frame, so the views of one car disagree by up to twice the offset. Here the transposed conv has kernel
2u - 1, padding u - 1 and output padding u - 1: its taps reach u - 1 output cells to both sides of the point
the feature belongs to, so it can interpolate symmetrically (it holds the k = u taps as a subset). With an
output stride of 1 (lite) every stage is then centred exactly; with output stride T > 1 (full) all stages
share one offset of half an input cell (T = 2: 0.2 m), which an odd-kernel stride-2 conv cannot avoid.

Two halves (HEAL's ``get_multiscale_feature`` / ``decode_multiscale_feature``), for a collaboration that fuses
at every stage (:mod:`bm2cp.models.multiscale`): :meth:`ResNetBEVBackbone.stage_maps` runs some of the stages
and returns each one's output (level ``l``: ``filters[l]`` channels at cumulative stride ``level_strides[l]``
of the input grid), :meth:`ResNetBEVBackbone.decode_levels` runs the deblocks, the concat and the shrink
header on L level maps. ``forward_maps`` computes the one on the other.
"""

from __future__ import annotations

from typing import Literal, Sequence, get_args

import torch
import torch.nn.functional as F
from torch import nn

from bm2cp.models.parts import AgentFeatures, BEVBackbone


def _bn(c: int, momentum: float) -> nn.BatchNorm2d:
    return nn.BatchNorm2d(c, eps=1e-3, momentum=momentum)


Upsample = Literal["centred", "corner"]


def _upsample(c_in: int, c_out: int, u: int, mode: Upsample) -> nn.ConvTranspose2d:
    """x u transposed conv: ``centred`` taps symmetric about each input cell's own position (see module doc),
    ``corner`` OpenCOOD's k = u (kept to load weights trained with it)."""
    if mode == "corner":
        return nn.ConvTranspose2d(c_in, c_out, u, stride=u, bias=False)
    return nn.ConvTranspose2d(c_in, c_out, 2 * u - 1, stride=u, padding=u - 1, output_padding=u - 1, bias=False)


class BasicBlock(nn.Module):
    """ResNet basic block: two 3x3 conv + BN, identity (or 1x1 strided projection) shortcut."""

    def __init__(self, *, c_in: int, c_out: int, stride: int, bn_momentum: float = 0.01) -> None:
        super().__init__()
        self.conv1 = nn.Conv2d(c_in, c_out, 3, stride=stride, padding=1, bias=False)
        self.bn1 = _bn(c_out, bn_momentum)
        self.conv2 = nn.Conv2d(c_out, c_out, 3, padding=1, bias=False)
        self.bn2 = _bn(c_out, bn_momentum)
        self.shortcut = (
            nn.Identity()
            if stride == 1 and c_in == c_out
            else nn.Sequential(nn.Conv2d(c_in, c_out, 1, stride=stride, bias=False), _bn(c_out, bn_momentum))
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = torch.relu(self.bn1(self.conv1(x)))
        y = self.bn2(self.conv2(y))
        return torch.relu(y + self.shortcut(x))


class ResNetBEVBackbone(BEVBackbone):
    """(A, C_in, ny, nx) -> (A, C_out, ny / s, nx / s), s = the common output stride.

    Args:
        in_channels: channels of the input BEV map.
        layers, strides, filters: blocks, first-block stride and width of each stage.
        upsample_strides, upsample_filters: per stage, the transposed-conv upsampling factor and width; every
            stage must land on the same resolution (cumulative stride / upsample stride equal for all).
        shrink_channels: width of the shrink header (None: no header, output = sum of upsample filters).
        shrink_kernel: kernel of the shrink header's convs (3 in the field's configuration).
        bn_momentum: BatchNorm running-statistics momentum (the field's 0.01 suits long GPU schedules; short
            CPU runs use PyTorch's 0.1 so that evaluation-mode statistics catch up within a few hundred steps).
        upsample: ``centred`` (default) or ``corner`` (OpenCOOD's kernel-u transposed convs; see module doc).
    """

    def __init__(
        self,
        *,
        in_channels: int,
        layers: Sequence[int] = (3, 4, 5),
        strides: Sequence[int] = (2, 2, 2),
        filters: Sequence[int] = (64, 128, 256),
        upsample_strides: Sequence[int] = (1, 2, 4),
        upsample_filters: Sequence[int] = (128, 128, 128),
        shrink_channels: int | None = 256,
        shrink_kernel: int = 3,
        bn_momentum: float = 0.01,
        upsample: Upsample = "centred",
    ) -> None:
        super().__init__()
        n = len(layers)
        if not (len(strides) == len(filters) == len(upsample_strides) == len(upsample_filters) == n):
            raise ValueError("layers, strides, filters, upsample_strides, upsample_filters need equal lengths")
        if upsample not in get_args(Upsample):
            raise ValueError(f"upsample must be one of {get_args(Upsample)}, not {upsample!r}")
        cum, out_strides = 1, []
        for s, u in zip(strides, upsample_strides):
            cum *= s
            if cum % u:
                raise ValueError(f"stage stride {cum} is not divisible by its upsample stride {u}")
            out_strides.append(cum // u)
        if len(set(out_strides)) != 1:
            raise ValueError(f"stages do not meet at one resolution: output strides {out_strides}")
        self.stride = out_strides[0]
        self.upsample_filters = tuple(int(c) for c in upsample_filters)  # channel blocks of the concatenated map
        self.stages = nn.ModuleList()
        self.deblocks = nn.ModuleList()
        c = in_channels
        for nb, s, f, u, uf in zip(layers, strides, filters, upsample_strides, upsample_filters):
            blocks = [BasicBlock(c_in=c, c_out=f, stride=s, bn_momentum=bn_momentum)]
            blocks += [BasicBlock(c_in=f, c_out=f, stride=1, bn_momentum=bn_momentum) for _ in range(nb - 1)]
            self.stages.append(nn.Sequential(*blocks))
            self.deblocks.append(
                nn.Sequential(_upsample(f, uf, u, upsample), _bn(uf, bn_momentum), nn.ReLU(inplace=True))
            )
            c = f
        c_cat = sum(upsample_filters)
        if shrink_channels is None:
            self.shrink: nn.Module = nn.Identity()
            self.out_channels = c_cat
        else:
            pad = shrink_kernel // 2
            self.shrink = nn.Sequential(
                nn.Conv2d(c_cat, shrink_channels, shrink_kernel, padding=pad),
                nn.ReLU(inplace=True),
                nn.Conv2d(shrink_channels, shrink_channels, shrink_kernel, padding=pad),
                nn.ReLU(inplace=True),
            )
            self.out_channels = shrink_channels

    @property
    def num_levels(self) -> int:
        return len(self.stages)

    @property
    def level_channels(self) -> tuple[int, ...]:
        """Channels of each stage's output (the ``filters``)."""
        return tuple(int(stage[-1].conv2.out_channels) for stage in self.stages)

    @property
    def level_strides(self) -> tuple[int, ...]:
        """Cumulative stride of each stage's output on the input grid (lite: 1, 2, 4; full: 2, 4, 8)."""
        out, cum = [], 1
        for stage in self.stages:
            cum *= int(stage[0].conv1.stride[0])
            out.append(cum)
        return tuple(out)

    def stage_maps(self, x: torch.Tensor, *, first: int = 0, last: int | None = None) -> list[torch.Tensor]:
        """Stages ``first`` .. ``last - 1`` (default: to the end) on ``x``, the input of stage ``first``
        ((N, C_in, ny, nx) for stage 0, else the output of stage ``first - 1``); returns each one's output,
        level ``l`` (N, filters[l], ny / level_strides[l], nx / level_strides[l])."""
        out = []
        for stage in self.stages[first:last]:
            x = stage(x)
            out.append(x)
        return out

    def decode_levels(self, levels: Sequence[torch.Tensor]) -> torch.Tensor:
        """Deblocks, concat and shrink header on the L level maps (as :meth:`stage_maps` returns them for
        stage 0 on): (N, out_channels, ny / stride, nx / stride)."""
        if len(levels) != len(self.deblocks):
            raise ValueError(f"{len(levels)} level maps for a backbone of {len(self.deblocks)} stages")
        return self.shrink(torch.cat([deblock(x) for deblock, x in zip(self.deblocks, levels)], dim=1))

    def forward_maps(self, x: torch.Tensor) -> torch.Tensor:
        """The network on a plain (N, C_in, ny, nx) tensor: ``decode_levels(stage_maps(x))``, each deblock run
        right after its stage (the order of every single-scale model so far: the same values either way, and in
        this order the backward pass sums a stage output's three gradients as it always has, to the last bit)."""
        ups = []
        for stage, deblock in zip(self.stages, self.deblocks):
            x = stage(x)
            ups.append(deblock(x))
        return self.shrink(torch.cat(ups, dim=1))

    @staticmethod
    def on_grid(features: AgentFeatures, bev: torch.Tensor, stride: int) -> AgentFeatures:
        """``bev`` (a map of ``features`` downsampled ``stride`` times) as :class:`AgentFeatures` on that grid:
        ``valid`` copied, ``occupancy`` / ``modality`` max-pooled by ``stride``."""
        pool = (lambda t: t) if stride == 1 else (lambda t: F.max_pool2d(t, stride))
        modality = None
        if features.modality is not None:
            modality = pool(features.modality.float()).long()
        return AgentFeatures(
            bev=bev,
            grid=features.grid.downsample(stride),
            valid=features.valid,
            occupancy=pool(features.occupancy),
            modality=modality,
        )

    def forward(self, features: AgentFeatures) -> AgentFeatures:
        return self.on_grid(features, self.forward_maps(features.bev), self.stride)
