"""ResNet BEV backbone: every stage's response to a blob lands where the blob is (centred upsampling).

The input is a smooth Gaussian blob (sigma 3 cells; 6 for a stride-8 stage), not an impulse: strided sampling of
a smooth map keeps its centroid (to ~1e-5 of a cell), so any offset measured is the architecture's, not aliasing.
"""

from __future__ import annotations

import pytest
import torch
from torch import nn

from bm2cp.models.backbones.resnet_bev import ResNetBEVBackbone


def _linear_box_filter(backbone: ResNetBEVBackbone) -> ResNetBEVBackbone:
    """All conv weights 1 and BatchNorm the identity: the net becomes a positive, mirror-symmetric linear filter
    (ReLU passes positives), so where each stage's response lies is a property of the geometry alone."""
    for m in backbone.modules():
        if isinstance(m, (nn.Conv2d, nn.ConvTranspose2d)):
            nn.init.ones_(m.weight)
        elif isinstance(m, nn.BatchNorm2d):
            m.eps = 0.0
    return backbone.double().eval()


def _stage_centroids(backbone: ResNetBEVBackbone, *, n: int, y0: float, x0: float,
                     sigma: float) -> list[tuple[float, float]]:
    """Centroid (row, column, in output-cell indices) of each stage's block for a blob centred on (y0, x0)."""
    axis = torch.arange(n, dtype=torch.float64)
    ys, xs = torch.meshgrid(axis, axis, indexing="ij")
    x = torch.exp(-((ys - y0) ** 2 + (xs - x0) ** 2) / (2 * sigma**2))[None, None]
    with torch.no_grad():
        out = backbone.forward_maps(x)[0]
    centroids = []
    for block in out.split(backbone.upsample_filters, dim=0):
        w = block.sum(dim=0)
        ys, xs = torch.meshgrid(torch.arange(w.shape[0], dtype=w.dtype), torch.arange(w.shape[1], dtype=w.dtype),
                                indexing="ij")
        centroids.append((float((w * ys).sum() / w.sum()), float((w * xs).sum() / w.sum())))
    return centroids


@pytest.mark.parametrize("y0,x0", [(32.0, 32.0), (33.3, 30.0), (31.0, 35.6)])
def test_lite_stages_centred_on_the_input(y0, x0):
    # lite geometry (output stride 1): each stage's response centroid is the blob's centre, in y and x
    net = _linear_box_filter(ResNetBEVBackbone(in_channels=1, layers=(1, 1, 1), strides=(1, 2, 2),
                                               filters=(2, 2, 2), upsample_strides=(1, 2, 4),
                                               upsample_filters=(1, 1, 1), shrink_channels=None))
    for cy, cx in _stage_centroids(net, n=64, y0=y0, x0=x0, sigma=3.0):
        assert cy == pytest.approx(y0, abs=1e-3) and cx == pytest.approx(x0, abs=1e-3)


@pytest.mark.parametrize("y0,x0", [(64.0, 64.0), (65.3, 60.0)])
def test_full_stages_share_one_offset(y0, x0):
    # full geometry (output stride 2): stage-1 output cell j is computed around input cell 2j, so every stage
    # puts input position c at output index c / 2, though output cell j nominally covers input cells 2j, 2j + 1
    # (its centre is c / 2 - 1/4): one shared offset of half an input cell
    net = _linear_box_filter(ResNetBEVBackbone(in_channels=1, layers=(1, 1, 1), strides=(2, 2, 2),
                                               filters=(2, 2, 2), upsample_strides=(1, 2, 4),
                                               upsample_filters=(1, 1, 1), shrink_channels=None))
    for cy, cx in _stage_centroids(net, n=128, y0=y0, x0=x0, sigma=6.0):
        assert cy == pytest.approx(y0 / 2, abs=1e-3) and cx == pytest.approx(x0 / 2, abs=1e-3)


def test_corner_upsampling_shifts_stages_by_half_their_stride():
    # OpenCOOD's kernel-u transposed convs (to load weights trained with them): a stride-S stage shows up
    # (S - 1) / 2 cells further along +y and +x than its input, the offset that turns with a collaborator's heading
    # after the warp
    net = _linear_box_filter(ResNetBEVBackbone(in_channels=1, layers=(1, 1, 1), strides=(1, 2, 2),
                                               filters=(2, 2, 2), upsample_strides=(1, 2, 4),
                                               upsample_filters=(1, 1, 1), shrink_channels=None,
                                               upsample="corner"))
    for (cy, cx), stride in zip(_stage_centroids(net, n=64, y0=32.0, x0=30.0, sigma=3.0), (1, 2, 4)):
        assert cy - 32.0 == pytest.approx((stride - 1) / 2, abs=1e-3)
        assert cx - 30.0 == pytest.approx((stride - 1) / 2, abs=1e-3)


def test_unknown_upsample_mode_is_refused():
    with pytest.raises(ValueError, match="upsample"):
        ResNetBEVBackbone(in_channels=1, upsample="bilinear")  # type: ignore[arg-type]
