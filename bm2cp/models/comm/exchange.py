"""Raw-data and output exchange for early and late fusion.

Early: each collaborator sends its LiDAR points that fall inside the ego's range (it knows the relative pose,
so it crops before sending); the ego transforms them into its frame and concatenates them with its own cloud.
Late: each agent detects on its own; collaborators send their final boxes with scores; the ego transforms
them into its frame and merges them with its own by rotated NMS. Payloads stay in the sender's frame; the
transform travels with the message (counted by no size, like every method's shared pose).
"""

from __future__ import annotations

from typing import Sequence

import torch

from bm2cp.geometry.boxes import limit_period
from bm2cp.geometry.nms import rotated_nms
from bm2cp.models.comm.message import Message
from bm2cp.models.parts import BEVGridSpec, Detections, sample_offsets


def transform_points_torch(points: torch.Tensor, transform: torch.Tensor) -> torch.Tensor:
    """(N, >=3) points -> same with xyz mapped by the (4, 4) transform (other columns kept)."""
    t = transform.to(points.dtype)
    out = points.clone()
    out[:, :3] = points[:, :3] @ t[:3, :3].T + t[:3, 3]
    return out


def transform_boxes_torch(boxes: torch.Tensor, transform: torch.Tensor) -> torch.Tensor:
    """(K, 7) boxes -> the same boxes in the frame the (4, 4) transform maps to (BEV yaw from the rotation)."""
    t = transform.to(boxes.dtype)
    out = boxes.clone()
    out[:, :3] = boxes[:, :3] @ t[:3, :3].T + t[:3, 3]
    out[:, 6] = limit_period(boxes[:, 6] + torch.atan2(t[1, 0], t[0, 0]), 0.5, 2 * torch.pi)
    return out


def _in_range(points: torch.Tensor, grid: BEVGridSpec) -> torch.Tensor:
    lo = torch.tensor(grid.pc_range[:3], device=points.device, dtype=points.dtype)
    hi = torch.tensor(grid.pc_range[3:], device=points.device, dtype=points.dtype)
    return ((points[:, :3] >= lo) & (points[:, :3] < hi)).all(dim=1)


def points_messages(
    points: Sequence[torch.Tensor | None], record_len: torch.Tensor, to_ego: torch.Tensor, grid: BEVGridSpec
) -> list[list[Message]]:
    """Early fusion's sending side: per sample, each collaborator's points that fall in the ego's range, in the
    collaborator's own frame (a collaborator without LiDAR sends nothing)."""
    messages: list[list[Message]] = []
    for start, n in zip(sample_offsets(record_len), record_len.tolist()):
        msgs = []
        for j in range(1, int(n)):
            p = points[start + j]
            if p is None:
                continue
            t = to_ego[start + j].to(p.device).float()
            msgs.append(Message(sender=j, receiver=0, kind="points", values=p[_in_range(transform_points_torch(p, t),
                                                                                        grid)], transform=t))
        messages.append(msgs)
    return messages


def merge_points(ego: torch.Tensor | None, messages: Sequence[Message]) -> torch.Tensor | None:
    """Early fusion's receiving side: the ego cloud and the received points moved into the ego frame, in message
    order (``None`` when there are none)."""
    parts = [] if ego is None else [ego]
    parts += [transform_points_torch(m.values, m.transform.to(m.values.device)) for m in messages
              if m.kind == "points"]
    return torch.cat(parts, dim=0) if parts else None


def exchange_points(
    points: Sequence[torch.Tensor | None], record_len: torch.Tensor, to_ego: torch.Tensor, grid: BEVGridSpec
) -> tuple[list[torch.Tensor | None], list[list[Message]]]:
    """Both sides of early fusion: per sample, the merged cloud (ego frame) and the messages."""
    messages = points_messages(points, record_len, to_ego, grid)
    merged = [merge_points(points[start], msgs) for start, msgs in zip(sample_offsets(record_len), messages)]
    return merged, messages


def boxes_messages(
    detections: Sequence[Detections | None], record_len: torch.Tensor, to_ego: torch.Tensor
) -> list[list[Message]]:
    """Late fusion: per sample, each collaborator's (K, 8) boxes + scores in its own frame; a collaborator
    whose detections are ``None`` (it has no sensor of the model) sends nothing."""
    messages = []
    for start, n in zip(sample_offsets(record_len), record_len.tolist()):
        msgs = []
        for j in range(1, int(n)):
            d = detections[start + j]
            if d is None:
                continue
            values = torch.cat([d.boxes, d.scores[:, None]], dim=1)
            msgs.append(Message(sender=j, receiver=0, kind="boxes", values=values, transform=to_ego[start + j].float()))
        messages.append(msgs)
    return messages


def merge_boxes(
    ego: Detections, messages: Sequence[Message], *, grid: BEVGridSpec, nms_iou: float, max_out: int
) -> Detections:
    """The ego's detections merged with received boxes (moved to the ego frame): rotated NMS, range filter."""
    boxes, scores = [ego.boxes], [ego.scores]
    for m in messages:
        if m.kind == "boxes" and m.values.shape[0]:
            boxes.append(transform_boxes_torch(m.values[:, :7], m.transform.to(m.values.device)))
            scores.append(m.values[:, 7])
    b, s = torch.cat(boxes), torch.cat(scores)
    keep = rotated_nms(b, s, nms_iou, max_out=max_out)
    b, s = b[keep], s[keep]
    x0, y0, _, x1, y1, _ = grid.pc_range
    inside = (b[:, 0] >= x0) & (b[:, 0] < x1) & (b[:, 1] >= y0) & (b[:, 1] < y1)
    return Detections(boxes=b[inside], scores=s[inside])
