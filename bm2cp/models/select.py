"""Row selections of a batch and of a head output (one agent per sample, or some agents)."""

from __future__ import annotations

from typing import Sequence

import torch

from bm2cp.data.sample import Batch, CameraBatch
from bm2cp.models.parts import HeadOutput


def select_agents(batch: Batch, index: Sequence[int], *, record_len: Sequence[int] | None = None) -> Batch:
    """The rows ``index`` of a batch: by default one agent per sample (its row for each sample, e.g. the
    egos); with ``record_len``, that many rows per sample (each sample's ego first, samples in order)."""
    idx = torch.as_tensor(list(index), dtype=torch.long, device=batch.to_ego.device)
    cams = batch.cameras
    if cams is not None:
        ci = idx.to(cams.images.device)
        cams = CameraBatch(cams.images[ci], cams.intrinsics[ci], cams.cam_to_lidar[ci], cams.valid[ci])
    return Batch(
        record_len=torch.ones(len(index), dtype=batch.record_len.dtype, device=batch.record_len.device)
        if record_len is None else torch.tensor(list(record_len), dtype=batch.record_len.dtype,
                                                device=batch.record_len.device),
        to_ego=batch.to_ego[idx],
        points=[batch.points[i] for i in index],
        cameras=cams,
        has_lidar=batch.has_lidar[idx.to(batch.has_lidar.device)],
        has_camera=batch.has_camera[idx.to(batch.has_camera.device)],
        gt_boxes=batch.gt_boxes,
        samples=batch.samples,
        is_infrastructure=batch.is_infrastructure[idx.to(batch.is_infrastructure.device)],
        time_delay=batch.time_delay[idx.to(batch.time_delay.device)],
    )


def select_head(out: HeadOutput, index: Sequence[int]) -> HeadOutput:
    """The maps of some rows of a head output."""
    idx = torch.as_tensor(list(index), dtype=torch.long, device=out.cls_logits.device)
    return HeadOutput(
        cls_logits=out.cls_logits[idx],
        box_reg=out.box_reg[idx],
        dir_logits=None if out.dir_logits is None else out.dir_logits[idx],
        grid=out.grid,
    )
