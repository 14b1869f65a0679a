"""Collaborative detectors overfit a few synthetic frames: AP@0.5 must rise far above chance (the untrained
head detects nothing: AP 0). F-Cooper (dense messages, warp, max fusion) on a small grid, and Where2comm
(per-agent confidence, sparse messages, warp, attention fusion) with 3 agents per frame."""

from __future__ import annotations

import pytest
import torch

from bm2cp.models.zoo import build_model

from collab_probe import assert_learns
from models_synth import SMALL, TINY, overfit_frames


@pytest.mark.parametrize(
    "name,params,frames,agents,boxes,extent,steps,lr",
    [
        ("fcooper", SMALL, 3, 2, 3, (15.0, 6.5), 60, 5e-3),
        ("where2comm", TINY, 4, 3, 5, (26.0, 12.0), 80, 3e-3),
    ],
)
def test_overfits_synthetic_frames(name, params, frames, agents, boxes, extent, steps, lr):
    torch.manual_seed(0)
    batch = overfit_frames(frames=frames, agents=agents, boxes=boxes, extent=extent)
    model = build_model(name, params)
    assert_learns(model, batch, steps=steps, lr=lr)
