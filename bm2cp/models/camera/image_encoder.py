"""Image encoder trained from scratch: a shared convolutional trunk with a depth head and an image head.

As in the paper (Sec. 3.2), feature extraction ``f_img_ext`` and depth estimation ``f_dep_est`` share one
encoder and have independent heads, each a few convolutional layers; nothing is pre-trained. The trunk is a
small ResNet-style stack that halves the resolution ``log2(stride)`` times, so the feature map of an
``H x W`` image is ``ceil(H / stride) x ceil(W / stride)`` (each stage is a stride-2 3x3 conv with padding 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn

from bm2cp.errors import ConfigError


def _conv_bn_relu(c_in: int, c_out: int, stride: int = 1) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(c_in, c_out, 3, stride=stride, padding=1, bias=False), nn.BatchNorm2d(c_out), nn.ReLU(inplace=True)
    )


class _ResBlock(nn.Module):
    def __init__(self, *, channels: int) -> None:
        super().__init__()
        self.body = nn.Sequential(
            nn.Conv2d(channels, channels, 3, padding=1, bias=False),
            nn.BatchNorm2d(channels),
            nn.ReLU(inplace=True),
            nn.Conv2d(channels, channels, 3, padding=1, bias=False),
            nn.BatchNorm2d(channels),
        )
        self.act = nn.ReLU(inplace=True)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.act(x + self.body(x))


@dataclass
class ImageFeatures:
    """Output of :class:`ImageEncoder` for ``M`` images.

    Attributes:
        depth_logits: (M, D, h, w) unnormalised depth-bin scores per feature pixel.
        features: (M, C, h, w) image features per feature pixel.
    """

    depth_logits: torch.Tensor
    features: torch.Tensor


class ImageEncoder(nn.Module):
    """Shared trunk + depth head (``num_bins`` classes) + image head (``out_channels``).

    Args:
        in_channels: image channels (3 for RGB).
        widths: channels of the trunk stages; ``len(widths) == log2(stride)``, each stage halves the size.
        blocks_per_stage: residual blocks after each downsampling conv.
        head_channels: hidden channels of both heads.
        num_bins: depth classes.
        out_channels: image feature channels.
    """

    def __init__(
        self,
        *,
        in_channels: int = 3,
        widths: tuple[int, ...] = (32, 64, 96),
        blocks_per_stage: int = 1,
        head_channels: int = 64,
        num_bins: int,
        out_channels: int,
    ) -> None:
        super().__init__()
        if not widths:
            raise ConfigError("image encoder: widths must name at least one stage")
        layers: list[nn.Module] = []
        c = in_channels
        for w in widths:
            layers.append(_conv_bn_relu(c, w, stride=2))
            layers.extend(_ResBlock(channels=w) for _ in range(blocks_per_stage))
            c = w
        self.trunk = nn.Sequential(*layers)
        self.stride = 2 ** len(widths)
        self.num_bins = num_bins
        self.out_channels = out_channels
        self.depth_head = nn.Sequential(_conv_bn_relu(c, head_channels), nn.Conv2d(head_channels, num_bins, 1))
        self.image_head = nn.Sequential(_conv_bn_relu(c, head_channels), nn.Conv2d(head_channels, out_channels, 1))

    def feature_size(self, height: int, width: int) -> tuple[int, int]:
        """(h, w) of the feature map of an ``height x width`` image."""
        h, w = height, width
        for _ in range(int(math.log2(self.stride))):
            h, w = (h + 1) // 2, (w + 1) // 2
        return h, w

    def forward(self, images: torch.Tensor) -> ImageFeatures:
        """images (M, 3, H, W) -> :class:`ImageFeatures` at ``feature_size(H, W)`` (channels-last strides)."""
        # Channels-last input makes oneDNN run every conv, batch norm and ReLU of the encoder in NHWC: about 1.5x
        # faster forward + backward on CPU at one thread (benchmarks/bench_speed.py); same values.
        x = self.trunk(images.contiguous(memory_format=torch.channels_last))
        return ImageFeatures(depth_logits=self.depth_head(x), features=self.image_head(x))
