"""Run a detector over a data loader and collect per-frame results (optionally over several ranks).

A :class:`FrameResult` holds what evaluation and pictures need from one cooperative sample: the detections
and the GT in the ego LiDAR frame, and what the collaborators transmitted to the ego (summed over messages).
Under ``torchrun`` each rank runs its own shard (:class:`~bm2cp.engine.sampling.ShardSampler`) and rank 0
gathers every frame as plain tensors (nothing pickled), sorted by dataset index, so the result does not
depend on the number of processes.
"""

from __future__ import annotations

from typing import Iterable, Sequence

import numpy as np
import torch
from tqdm import tqdm

from bm2cp.engine.distributed import all_gather_tensors
from bm2cp.eval.frames import FrameResult, frame_result
from bm2cp.processes import raise_if_stopped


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
            raise_if_stopped()  # a stop whose exception was swallowed on the way (bm2cp.processes)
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
