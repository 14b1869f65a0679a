"""One evaluated sample: detections and GT in the ego frame, and what was transmitted for it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch


@dataclass
class FrameResult:
    """One evaluated sample.

    Attributes:
        index: dataset index of the sample.
        scenario, timestamp, ego_id: where it comes from.
        boxes: (K, 7) float32 detections ``(x, y, z, l, w, h, yaw)`` in the ego LiDAR frame.
        scores: (K,) float32 detection scores.
        gt_boxes: (M, 7) float32 GT boxes in the ego LiDAR frame.
        num_elements: numbers transmitted for this ego's result (values + indices of every message of the
            sample, any kind and direction: BM2CP's depth shares between collaborators included).
        num_value_elements: the paper's ``|F_{j->i}|_0``: values of the perception payload the ego received
            (``receiver == 0``, kinds "bev" / "points" / "boxes"; depth shares and pose-correction boxes are
            counted in the totals only).
        num_nonzero: the non-zero values (L0) of that same payload: the paper's Comm counts these (Sec. 4.1,
            ``log2 |F_{j->i}|_0``).
        num_bytes: bytes of every message of the sample (values + indices at their dtypes).
        num_messages: messages of the sample.
    """

    index: int
    scenario: str
    timestamp: int
    ego_id: int
    boxes: np.ndarray
    scores: np.ndarray
    gt_boxes: np.ndarray
    num_elements: int
    num_value_elements: int
    num_nonzero: int
    num_bytes: int
    num_messages: int


def _to_numpy(t: torch.Tensor, cols: int | None = None) -> np.ndarray:
    a = t.detach().to("cpu", torch.float32).numpy()
    return a.reshape(-1, cols) if cols else a.reshape(-1)


def _is_paper_payload(message) -> bool:
    """What the paper's Comm column counts: perception payload received by the ego, not depth shares nor the
    boxes sent for pose correction."""
    return message.receiver == 0 and message.kind not in ("depth", "pose")


def frame_result(index: int, sample, detections, gt_boxes: torch.Tensor, messages) -> FrameResult:
    """The :class:`FrameResult` of one sample's detections, GT and messages."""
    return FrameResult(
        index=index, scenario=str(sample.scenario), timestamp=int(sample.timestamp), ego_id=int(sample.ego_id),
        boxes=_to_numpy(detections.boxes, 7), scores=_to_numpy(detections.scores), gt_boxes=_to_numpy(gt_boxes, 7),
        num_elements=sum(m.num_elements for m in messages),
        num_value_elements=sum(m.num_value_elements for m in messages if _is_paper_payload(m)),
        num_nonzero=sum(m.num_nonzero for m in messages if _is_paper_payload(m)),
        num_bytes=sum(m.num_bytes for m in messages), num_messages=len(messages))
