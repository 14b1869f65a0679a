"""Collaborative detectors overfit a few synthetic frames: AP@0.5 must rise far above chance (the untrained
head detects nothing: AP 0). F-Cooper (dense messages, warp, max fusion) on a small grid, and Where2comm
(per-agent confidence, sparse messages, warp, attention fusion) with 3 agents per frame."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from bm2cp.eval.evaluator import DetectionEvaluator
from bm2cp.models.zoo import build_model

from models_synth import TINY, make_batch, make_sample

SMALL = {
    "grid": {"pc_range": [-19.2, -9.6, -3.0, 19.2, 9.6, 1.0]},  # 48 x 24 cells
    "pillars": {"channels": 16},
    "backbone": {"layers": [1, 1, 1], "filters": [16, 32, 64], "upsample_filters": [16, 16, 16]},
}


def _ap(model, batch) -> float:
    model.eval()
    with torch.no_grad():
        dets = model.postprocess(model(batch), batch)
    ev = DetectionEvaluator(iou_thresholds=(0.5,))
    for d, gt in zip(dets, batch.gt_boxes):
        ev.process(d.boxes.numpy(), d.scores.numpy(), gt.numpy())
    model.train()
    return ev.evaluate().ap[0.5]


@pytest.mark.parametrize(
    "name,params,frames,agents,boxes,extent,steps,lr",
    [
        ("fcooper", SMALL, 3, 2, 3, (15.0, 6.5), 60, 5e-3),
        ("where2comm", TINY, 4, 3, 5, (26.0, 12.0), 80, 3e-3),
    ],
)
def test_overfits_synthetic_frames(name, params, frames, agents, boxes, extent, steps, lr):
    torch.manual_seed(0)
    rng = np.random.default_rng(1)
    batch = make_batch([make_sample(rng, num_agents=agents, num_boxes=boxes, extent=extent) for _ in range(frames)])
    model = build_model(name, params)
    assert _ap(model, batch) == 0.0
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    first = None
    for _ in range(steps):
        loss = model.loss(model(batch), batch)
        first = first if first is not None else loss.total.item()
        opt.zero_grad()
        loss.total.backward()
        opt.step()
    assert loss.total.item() < 0.1 * first
    assert _ap(model, batch) > 0.75
