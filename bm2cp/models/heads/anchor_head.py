"""PointPillars anchor head: 1x1 conv classification, box and direction branches; targets, loss, decoding.

Loss (PointPillars, Lang et al., CVPR 2019, as OpenCOOD's ``loss/point_pillar_loss.py`` computes it): sigmoid
focal loss (alpha 0.25, gamma 2) over positive and negative anchors, weight 1; smooth-L1 (beta 1/9) on the
residuals of positives with the sine yaw difference, weight 2; 2-bin direction cross-entropy on positives,
weight 0.2. Each sample's sums are normalised by its number of positives (at least 1), then averaged over
samples.
Decoding: sigmoid score > 0.2, at most ``pre_nms_max`` best anchors (a speed cap, 1000 by default, far above
the 100 kept), direction-corrected yaw in [-pi, pi), rotated BEV NMS at IoU 0.15
(:func:`bm2cp.geometry.nms.rotated_nms`), at most 100 boxes, centres inside the grid's x/y range.
"""

from __future__ import annotations

import math
from typing import Sequence

import torch
import torch.nn.functional as F
from torch import nn

from bm2cp.geometry.boxes import limit_period
from bm2cp.geometry.nms import rotated_nms
from bm2cp.models.heads.anchors import decode_boxes, make_anchors
from bm2cp.models.heads.losses import sigmoid_focal_loss, sin_difference, smooth_l1
from bm2cp.geometry.iou import standup_rectangles
from bm2cp.models.heads.targets import POSITIVE, assign_targets_batch
from bm2cp.models.parts import BEVGridSpec, DetectionHead, Detections, HeadOutput, LossOutput


class AnchorHead(DetectionHead):
    """Anchor head on a fixed grid (``grid`` = the grid of the maps it is applied to).

    Args:
        in_channels: channels of the input BEV map.
        grid: grid of the head's maps (anchors sit on its cell centres).
        anchor_size, anchor_z, anchor_yaws: anchor ``(l, w, h)``, centre height and yaws (one anchor each).
        pos_iou, neg_iou: matcher thresholds.
        use_direction, dir_offset: 2-bin direction classifier and its bin offset.
        focal_alpha, focal_gamma, smooth_l1_beta: loss shapes; cls_weight, reg_weight, dir_weight: weights.
        score_threshold, nms_iou, max_detections, pre_nms_max: decoding.
        prior: initial foreground probability of the classifier (bias init, 0.01 as RetinaNet).
    """

    def __init__(
        self,
        *,
        in_channels: int,
        grid: BEVGridSpec,
        anchor_size: Sequence[float] = (3.9, 1.6, 1.56),
        anchor_z: float = -1.0,
        anchor_yaws: Sequence[float] = (0.0, math.pi / 2),
        pos_iou: float = 0.6,
        neg_iou: float = 0.45,
        use_direction: bool = True,
        dir_offset: float = math.pi / 4,
        focal_alpha: float = 0.25,
        focal_gamma: float = 2.0,
        smooth_l1_beta: float = 1.0 / 9.0,
        cls_weight: float = 1.0,
        reg_weight: float = 2.0,
        dir_weight: float = 0.2,
        score_threshold: float = 0.2,
        nms_iou: float = 0.15,
        max_detections: int = 100,
        pre_nms_max: int = 1000,
        prior: float = 0.01,
    ) -> None:
        super().__init__()
        self.grid = grid
        self.num_anchors = k = len(anchor_yaws)
        self.cls = nn.Conv2d(in_channels, k, 1)
        self.reg = nn.Conv2d(in_channels, 7 * k, 1)
        self.dir = nn.Conv2d(in_channels, 2 * k, 1) if use_direction else None
        nn.init.constant_(self.cls.bias, -math.log((1 - prior) / prior))
        anchors = make_anchors(grid, size=anchor_size, z=anchor_z, yaws=anchor_yaws).reshape(-1, 7)
        self.register_buffer("anchors", anchors, persistent=False)
        # Derived from the fixed anchors once, not per loss call (their trigonometry cost as much as the IoU).
        self.register_buffer("anchor_rects", standup_rectangles(anchors), persistent=False)
        self.pos_iou, self.neg_iou, self.dir_offset = pos_iou, neg_iou, dir_offset
        self.focal_alpha, self.focal_gamma, self.beta = focal_alpha, focal_gamma, smooth_l1_beta
        self.cls_weight, self.reg_weight, self.dir_weight = cls_weight, reg_weight, dir_weight
        self.score_threshold, self.nms_iou = score_threshold, nms_iou
        self.max_detections, self.pre_nms_max = max_detections, pre_nms_max

    def forward(self, bev: torch.Tensor, grid: BEVGridSpec) -> HeadOutput:
        if grid.shape != self.grid.shape or tuple(bev.shape[-2:]) != self.grid.shape:
            raise ValueError(f"head built for a {self.grid.shape} grid got maps {tuple(bev.shape)} on {grid.shape}")
        # The branches as one 1x1 conv over concatenated weights: one GEMM reads the map once (2.5x faster forward
        # + backward at one thread than three convs, which PyTorch then runs on its slow unblocked path); the
        # parameters stay per branch, so checkpoints and initialisation are those of the three convs.
        convs = [self.cls, self.reg] + ([] if self.dir is None else [self.dir])
        out = F.conv2d(bev, torch.cat([c.weight for c in convs]), torch.cat([c.bias for c in convs]))
        parts = out.split([c.out_channels for c in convs], dim=1)
        return HeadOutput(cls_logits=parts[0], box_reg=parts[1], dir_logits=parts[2] if len(parts) > 2 else None,
                          grid=grid)

    def _flat(self, out: HeadOutput) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor | None]:
        """(N, L) cls logits, (N, L, 7) residuals, (N, L, 2) direction logits in anchor order (ny, nx, K)."""
        n, k, ny, nx = out.cls_logits.shape
        cls = out.cls_logits.permute(0, 2, 3, 1).reshape(n, -1)
        reg = out.box_reg.view(n, k, 7, ny, nx).permute(0, 3, 4, 1, 2).reshape(n, -1, 7)
        dirl = None
        if out.dir_logits is not None:
            dirl = out.dir_logits.view(n, k, 2, ny, nx).permute(0, 3, 4, 1, 2).reshape(n, -1, 2)
        return cls, reg, dirl

    def loss(self, out: HeadOutput, gt_boxes: Sequence[torch.Tensor]) -> LossOutput:
        cls, reg, dirl = self._flat(out)
        n = cls.shape[0]
        if len(gt_boxes) != n:
            raise ValueError(f"{n} prediction maps but {len(gt_boxes)} GT sets")
        with torch.no_grad():
            targets = assign_targets_batch(self.anchors, gt_boxes, anchor_rects=self.anchor_rects,
                                           pos_iou=self.pos_iou, neg_iou=self.neg_iou, dir_offset=self.dir_offset)
        labels, box_t = targets.labels, targets.box_targets
        pos = labels == POSITIVE
        norm = pos.sum(dim=1, keepdim=True).clamp(min=1).to(cls.dtype)
        cared = (labels >= 0).to(cls.dtype)
        focal = sigmoid_focal_loss(cls, pos.to(cls.dtype), alpha=self.focal_alpha, gamma=self.focal_gamma)
        cls_loss = (focal * cared / norm).sum() / n
        p, t = sin_difference(reg, box_t)
        reg_el = smooth_l1(p - t, beta=self.beta).sum(dim=-1)
        reg_loss = (reg_el * pos.to(cls.dtype) / norm).sum() / n
        total = self.cls_weight * cls_loss + self.reg_weight * reg_loss
        terms = {"cls": float(cls_loss.detach()), "reg": float(reg_loss.detach())}
        if dirl is not None:
            dir_t = targets.dir_targets
            ce = F.cross_entropy(dirl.reshape(-1, 2), dir_t.reshape(-1), reduction="none").view_as(dir_t)
            dir_loss = (ce * pos.to(cls.dtype) / norm).sum() / n
            total = total + self.dir_weight * dir_loss
            terms["dir"] = float(dir_loss.detach())
        terms["num_pos"] = float(pos.sum()) / n
        return LossOutput(total=total, terms=terms)

    @torch.no_grad()
    def decode_candidates(self, out: HeadOutput) -> list[tuple[torch.Tensor, torch.Tensor]]:
        """Per map, the pre-NMS candidates: (L, 7) decoded boxes (direction-corrected yaw in [-pi, pi)) and
        (L,) scores of the anchors scoring above ``score_threshold`` (at most ``pre_nms_max``)."""
        cls, reg, dirl = self._flat(out)
        cands = []
        for i in range(cls.shape[0]):
            scores = torch.sigmoid(cls[i])
            idx = torch.nonzero(scores > self.score_threshold).reshape(-1)
            if idx.numel() > self.pre_nms_max:
                idx = idx[torch.topk(scores[idx], self.pre_nms_max).indices]
            boxes = decode_boxes(reg[i, idx], self.anchors[idx])
            if dirl is not None and idx.numel():
                label = torch.argmax(dirl[i, idx], dim=-1).to(boxes.dtype)
                yaw = limit_period(boxes[:, 6] - self.dir_offset, 0.0, math.pi) + self.dir_offset + math.pi * label
                boxes[:, 6] = yaw
            if idx.numel():
                boxes[:, 6] = limit_period(boxes[:, 6], 0.5, 2 * math.pi)
            cands.append((boxes, scores[idx]))
        return cands

    @torch.no_grad()
    def decode(self, out: HeadOutput) -> list[Detections]:
        x0, y0, _, x1, y1, _ = out.grid.pc_range
        dets = []
        for boxes, s in self.decode_candidates(out):
            keep = rotated_nms(boxes, s, self.nms_iou, max_out=self.max_detections)
            boxes, s = boxes[keep], s[keep]
            inside = (boxes[:, 0] >= x0) & (boxes[:, 0] < x1) & (boxes[:, 1] >= y0) & (boxes[:, 1] < y1)
            dets.append(Detections(boxes=boxes[inside].float(), scores=s[inside].float()))
        return dets
