"""Run a detector over a data loader and collect per-frame results (optionally over several ranks).

A :class:`FrameResult` holds what evaluation and pictures need from one cooperative sample: the detections
and the GT in the ego LiDAR frame, and what the collaborators transmitted to the ego (summed over messages).
Under ``torchrun`` each rank runs its own shard (:class:`~bm2cp.engine.sampling.ShardSampler`) and rank 0
gathers every frame as plain tensors (nothing pickled), sorted by dataset index, so the result does not
depend on the number of processes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
import torch
from tqdm import tqdm

from bm2cp.engine.distributed import all_gather_tensors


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


@torch.no_grad()
def run_inference(model: torch.nn.Module, loader: Iterable, indices: Sequence[int], *, device: torch.device,
                  progress: bool = False, desc: str = "eval") -> list[FrameResult]:
    """Forward + postprocess every batch of ``loader`` (whose samples are ``indices``, in order)."""
    was_training = model.training
    model.eval()
    results: list[FrameResult] = []
    it = iter(indices)
    bar = tqdm(loader, desc=desc, disable=not progress, leave=False, dynamic_ncols=True)
    try:
        for batch in bar:
            batch = batch.to(device)
            output = model(batch)
            detections = model.postprocess(output, batch)
            for b, det in enumerate(detections):
                msgs = output.messages[b] if b < len(output.messages) else []
                results.append(frame_result(int(next(it)), batch.samples[b], det, batch.gt_boxes[b], msgs))
    finally:
        bar.close()
        model.train(was_training)
    return results


# -- gathering over ranks: each frame becomes a run of float64 numbers ------------------------------------
_HEAD = 11  # index, timestamp, ego_id, K, M, elements, value elements, non-zero, bytes, messages, len(scenario)


def _pack(frames: Sequence[FrameResult]) -> torch.Tensor:
    parts: list[np.ndarray] = []
    for f in frames:
        name = np.frombuffer(f.scenario.encode("utf-8"), dtype=np.uint8).astype(np.float64)
        head = np.array([f.index, f.timestamp, f.ego_id, len(f.scores), len(f.gt_boxes), f.num_elements,
                         f.num_value_elements, f.num_nonzero, f.num_bytes, f.num_messages, len(name)], dtype=np.float64)
        parts += [head, name, f.boxes.astype(np.float64).reshape(-1), f.scores.astype(np.float64),
                  f.gt_boxes.astype(np.float64).reshape(-1)]
    flat = np.concatenate(parts) if parts else np.zeros(0)
    return torch.from_numpy(flat)


def _unpack(flat: np.ndarray) -> list[FrameResult]:
    out, i = [], 0
    while i < len(flat):
        index, ts, ego, k, m, ne, nv, nz, nb, nm, ln = (int(v) for v in flat[i:i + _HEAD])
        i += _HEAD
        scenario = bytes(flat[i:i + ln].astype(np.uint8)).decode("utf-8")
        i += ln
        boxes = flat[i:i + 7 * k].reshape(k, 7).astype(np.float32)
        i += 7 * k
        scores = flat[i:i + k].astype(np.float32)
        i += k
        gt = flat[i:i + 7 * m].reshape(m, 7).astype(np.float32)
        i += 7 * m
        out.append(FrameResult(index=index, scenario=scenario, timestamp=ts, ego_id=ego, boxes=boxes, scores=scores,
                               gt_boxes=gt, num_elements=ne, num_value_elements=nv, num_nonzero=nz, num_bytes=nb,
                               num_messages=nm))
    return out


def gather_frames(frames: Sequence[FrameResult], device: torch.device) -> list[FrameResult]:
    """Every rank's frames, sorted by dataset index (collective under torchrun; identity otherwise)."""
    comm_device = device if device.type == "cuda" else torch.device("cpu")
    parts = all_gather_tensors(_pack(frames).to(comm_device))
    merged = [f for p in parts for f in _unpack(p.cpu().numpy())]
    return sorted(merged, key=lambda f: f.index)
