"""Depth classification loss of the camera branch (``camera.depth_loss_weight``; 0 in :class:`CameraSettings`, on
in the lite and full presets).

A deviation from the paper, which is silent on depth supervision, and from the authors' release, which has the
switch and leaves it off: trained through detection alone, the logits get a gradient only at pixels without a
projected depth (elsewhere the one-hot replaces the prediction), and the head collapses onto its first bin.
The loss is BEVDepth's (Li et al. 2023): LiDAR depth as a per-pixel bin classification target.

Cross entropy of the predicted depth-bin logits against the projected LiDAR bins
(:attr:`BM2CPCameraFeatures.depth_target`: own projection, plus nearby agents' where the own is missing in
depth mode ``"all"``), averaged over the feature pixels that have a target, times ``weight``. The logits are the
raw predictions, so pixels whose distribution was replaced by the one-hot projected depth still train the depth
head (that is where the supervision exists). No target in the batch gives a zero loss that keeps the graph.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from bm2cp.data.sample import Batch
from bm2cp.models.camera.lss import BM2CPCameraFeatures
from bm2cp.models.parts import AuxiliaryLoss, ModelOutput


def depth_cross_entropy(logits: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean cross entropy of logits (..., D, h, w) on pixels whose target (..., h, w) is >= 0; 0 when none."""
    d = logits.shape[-3]
    flat_logits = logits.reshape(-1, d, *logits.shape[-2:]).permute(0, 2, 3, 1).reshape(-1, d)
    flat_target = target.reshape(-1)
    has = flat_target >= 0
    if not bool(has.any()):
        return logits.sum() * 0.0
    return F.cross_entropy(flat_logits[has], flat_target[has])


class DepthLoss(AuxiliaryLoss):
    """``{"depth": weight * CE}`` from the model output's camera features.

    A batch without any valid camera gives a constant 0 (the term stays in the logs); an output without BM2CP
    camera features gives no term.
    """

    def __init__(self, *, weight: float) -> None:
        super().__init__()
        self.weight = float(weight)

    def forward(self, output: ModelOutput, batch: Batch) -> dict[str, torch.Tensor]:
        cam = output.camera
        if not isinstance(cam, BM2CPCameraFeatures):
            return {}
        if cam.depth_logits is None or cam.depth_target is None:
            return {"depth": cam.bev.new_zeros(())}
        return {"depth": self.weight * depth_cross_entropy(cam.depth_logits, cam.depth_target)}
