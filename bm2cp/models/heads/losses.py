"""Losses of the anchor head: sigmoid focal loss, smooth-L1 with the sine yaw difference."""

from __future__ import annotations

import torch
import torch.nn.functional as F


def sigmoid_focal_loss(logits: torch.Tensor, targets: torch.Tensor, *, alpha: float = 0.25, gamma: float = 2.0) -> torch.Tensor:
    """Element-wise focal loss (Lin et al. 2017) of logits against {0, 1} targets (same shape)."""
    p = torch.sigmoid(logits)
    ce = F.binary_cross_entropy_with_logits(logits, targets, reduction="none")
    p_t = p * targets + (1 - p) * (1 - targets)
    a_t = alpha * targets + (1 - alpha) * (1 - targets)
    return a_t * (1 - p_t).pow(gamma) * ce


def smooth_l1(diff: torch.Tensor, *, beta: float = 1.0 / 9.0) -> torch.Tensor:
    """Element-wise smooth-L1 of a difference: 0.5 x^2 / beta below beta, |x| - 0.5 beta above."""
    a = diff.abs()
    return torch.where(a < beta, 0.5 * a * a / beta, a - 0.5 * beta)


def sin_difference(pred: torch.Tensor, target: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Replace the yaw channel (last) by ``sin(p) cos(t)`` and ``cos(p) sin(t)`` so that their difference is
    ``sin(p - t)``: the loss ignores a pi flip, which the direction classifier resolves."""
    p, t = pred[..., 6:7], target[..., 6:7]
    ps = torch.sin(p) * torch.cos(t)
    ts = torch.cos(p) * torch.sin(t)
    return torch.cat([pred[..., :6], ps], dim=-1), torch.cat([target[..., :6], ts], dim=-1)
