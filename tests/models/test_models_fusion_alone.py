"""``bm2cp eval --fusion no_fusion / late`` on intermediate-fusion models: each agent's map passes through the
trained collaborative fusion alone (``collaboration.fuse_alone``), which is what the head reads in a one-agent
sample of the model as trained."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from bm2cp.engine.fusion_switch import switch_fusion
from bm2cp.models.collaboration import LateFusion, NoCollaboration
from bm2cp.models.select import select_agents
from bm2cp.models.zoo import build_model
from tests.models.models_synth import TINY, add_front_cameras, make_batch, make_sample

# attention-like fusions (not the identity on one agent), the two that need context, and BM2CP
METHODS = ["attention", "where2comm", "cobevt", "v2xvit", "when2com", "bm2cp"]
FITS_TINY = {"cobevt": {"fusion": {"cobevt": {"dim_head": 8}}}}  # TINY's 48 channels


def _setup(name: str):
    torch.manual_seed(0)
    model = build_model(name, {**TINY, **FITS_TINY.get(name, {})}).eval()
    batch = make_batch([make_sample(np.random.default_rng(0), num_agents=3, num_boxes=3)])
    if model.camera_encoder is not None:
        batch = add_front_cameras(batch, seed=0)
    return model, batch


@pytest.mark.parametrize("name", METHODS)
def test_switched_strategies_detect_as_the_model_does_with_one_agent(name: str) -> None:
    model, batch = _setup(name)
    ego_only = select_agents(batch, [0], record_len=[1])
    with torch.no_grad():
        expected = model(ego_only).head.cls_logits
        skipped = NoCollaboration()  # the maps straight to the head, as before fuse_alone
        fusion = model.collaboration
        model.set_collaboration(skipped)
        skipping = model(batch).head.cls_logits
        model.set_collaboration(fusion)
        switch_fusion(model, "no_fusion", model_name=name)
        no_fusion = model(batch).head.cls_logits
        model.set_collaboration(fusion)
        switch_fusion(model, "late", model_name=name)
        assert isinstance(model.collaboration, LateFusion) and model.collaboration.alone is fusion.fusion
        late = model(batch).agent_head.cls_logits[:1]
    torch.testing.assert_close(no_fusion, expected, rtol=1e-4, atol=1e-4)
    torch.testing.assert_close(late, expected, rtol=1e-4, atol=1e-4)
    if name == "when2com":  # its weighted sum over one agent (weight 1) is the identity
        torch.testing.assert_close(skipping, expected, rtol=1e-4, atol=1e-4)
    else:  # the others' fusion is not: skipping it feeds the head maps unlike those it was trained on
        assert (skipping - expected).abs().max() > 1e-3


def test_models_without_a_feature_fusion_switch_as_before() -> None:
    model, batch = _setup("no_fusion")
    switch_fusion(model, "late", model_name="no_fusion")
    assert model.collaboration.alone is None and "fusion" not in dict(model.named_children())
