"""A collaborative detector (F-Cooper: pillars, dense BEV messages, warp, max fusion, anchor head) overfits a
few synthetic frames: AP@0.5 must rise far above chance (an untrained head detects nothing: AP 0)."""

from __future__ import annotations

import numpy as np
import torch

from bm2cp.eval.evaluator import DetectionEvaluator
from bm2cp.models.zoo import build_model

from conftest import make_batch, make_sample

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


def test_fcooper_overfits_synthetic_frames():
    torch.manual_seed(0)
    rng = np.random.default_rng(1)
    batch = make_batch([make_sample(rng, num_agents=2, num_boxes=3, extent=(15.0, 6.5)) for _ in range(2)])
    model = build_model("fcooper", SMALL)
    assert _ap(model, batch) == 0.0
    opt = torch.optim.Adam(model.parameters(), lr=5e-3)
    first = None
    for _ in range(45):
        loss = model.loss(model(batch), batch)
        first = first if first is not None else loss.total.item()
        opt.zero_grad()
        loss.total.backward()
        opt.step()
    assert loss.total.item() < 0.2 * first
    ap = _ap(model, batch)
    assert ap > 0.6
