"""Multi-scale fusion (``fusion.multiscale``, :mod:`bm2cp.models.multiscale`): the releases' detector.

Seeded forward / backward of where2comm, attention and bm2cp; the single-agent identities (one agent, a copy of
the ego at the identity pose); the message volume (exactly the masked level-0 cells, plus the dense upper levels
for the releases' shortcut); a tiny overfit; strict config; and, with the setting off, the backbone split and
the packaged weights unchanged.
"""

from __future__ import annotations

import copy
from pathlib import Path
from types import SimpleNamespace

import pytest
import torch

from bm2cp.errors import ConfigError
from bm2cp.models.collaboration import FeatureFusion
from bm2cp.models.config import merge_params
from bm2cp.models.multiscale import LevelFusions, MultiScaleFeatureFusion
from bm2cp.models.zoo import build_model

import bm2cp_testkit
from collab_probe import assert_learns
from models_synth import TINY, add_front_cameras, agents_batch, make_batch, overfit_frames

MS = {"fusion": {"multiscale": True}, "backbone": {"shrink_channels": 24}}
SHORTCUT = {"fusion": {"multiscale": True, "multiscale_shortcut": True}, "backbone": {"shrink_channels": 24}}
BM2CP_TINY = {"camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 12},
              "modal": {"token_grid": [4, 8]}}


def _ms(name: str, extra: dict | None = None, *, seed: int = 0, base: dict = TINY):
    torch.manual_seed(seed)
    return build_model(name, merge_params(merge_params(copy.deepcopy(base), MS), extra or {}))


def _grad(module: torch.nn.Module) -> float:
    return sum(float(p.grad.abs().sum()) for p in module.parameters() if p.grad is not None)


def _ego_alone(batch):
    """Each sample of ``batch`` as its ego alone."""
    from bm2cp.models.parts import sample_offsets
    from bm2cp.models.select import select_agents

    return select_agents(batch, sample_offsets(batch.record_len))


# --------------------------------------------------------------------------------------------- forward / backward
@pytest.mark.parametrize("name", ["where2comm", "attention"])
def test_forward_backward_lidar(name):
    model = _ms(name).train()
    batch = agents_batch(3)
    out = model(batch)
    assert isinstance(model.collaboration, MultiScaleFeatureFusion) and isinstance(model.fusion, LevelFusions)
    assert model.fusion.level_channels == (16, 32, 64) and model.backbone.out_channels == 24
    assert tuple(out.head.cls_logits.shape) == (2, 2, 40, 80) and tuple(out.fused.shape) == (2, 24, 40, 80)
    loss = model.loss(out, batch)
    assert torch.isfinite(loss.total)
    loss.total.backward()
    assert all(torch.isfinite(p.grad).all() for p in model.parameters() if p.grad is not None)
    for part in [model.head, model.backbone.shrink, *model.backbone.stages, *model.backbone.deblocks,
                 *model.fusion.levels, model.lidar_encoder]:
        assert _grad(part) > 0
    # Each level's attention learns from the collaborators: its query / key projections get a gradient.
    for level in model.fusion.levels:
        assert _grad(level.attention.q) > 0 and _grad(level.attention.k) > 0
    # Collaborators send level 0 (16 channels on the head grid), the ego-only sample nothing.
    assert [m.sender for m in out.messages[0]] == [1, 2] and out.messages[1] == []
    assert all(m.level == 0 and m.values.shape[-1 if m.is_sparse else 0] == 16 for m in out.messages[0])


def test_forward_backward_bm2cp():
    model = _ms("bm2cp", base=merge_params(BM2CP_TINY, {"backbone": {"shrink_channels": 24}}))
    assert isinstance(model.collaboration, MultiScaleFeatureFusion)
    batch = bm2cp_testkit.make_batch(record_len=(3,), num_points=800, seed=7)
    model.train()
    out = model(batch)
    loss = model.loss(out, batch)
    assert torch.isfinite(loss.total) and "importance" in loss.terms
    loss.total.backward()
    assert all(torch.isfinite(p.grad).all() for p in model.parameters() if p.grad is not None)
    # The importance head scores each agent's own full map (deblocks, concat, shrink): 24 channels.
    assert model.communication.importance.net[0].in_channels == 24 and _grad(model.communication.importance) > 0
    for part in [model.head, model.camera_encoder, model.backbone.shrink, *model.fusion.levels]:
        assert _grad(part) > 0
    bev = [m for m in out.messages[0] if m.kind == "bev"]
    assert sorted(m.sender for m in bev) == [1, 2] and all(m.level == 0 and m.shape[0] == 32 for m in bev)
    # Every Table 3c fusion has its multi-scale form.
    for strategy in ("max", "concat"):
        m = _ms("bm2cp", {"collab": {"strategy": strategy}}, base=BM2CP_TINY).eval()
        with torch.no_grad():
            assert torch.isfinite(m(batch).head.cls_logits).all()


# ------------------------------------------------------------------------------------------------- identities
def test_one_agent_gives_the_agent_alone():
    """Ego-only samples: the fused head equals the confidence head, which scores each agent's levels each fused
    with itself alone (``confidence_input: fused_alone``); for max fusion (the identity on one agent) it is the
    plain single-agent network: stages, deblocks, concat, shrink, head."""
    batch = _ego_alone(agents_batch(3))
    model = _ms("where2comm", {"comm": {"confidence_input": "fused_alone"}}).eval()
    with torch.no_grad():
        out = model(batch)
    assert out.messages == [[], []]
    torch.testing.assert_close(out.head.cls_logits, out.agent_head.cls_logits, rtol=0, atol=1e-5)
    torch.testing.assert_close(out.head.box_reg, out.agent_head.box_reg, rtol=0, atol=1e-5)

    model = _ms("max", {"fusion": {"fcooper_stage": "backbone"}}).eval()
    with torch.no_grad():
        out = model(batch)
        feats, _ = model.encode(batch.points, batch)  # the whole backbone on each agent, single scale
        alone = model.head(feats.bev, feats.grid)
    torch.testing.assert_close(out.head.cls_logits, alone.cls_logits, rtol=0, atol=1e-5)
    torch.testing.assert_close(out.fused, feats.bev, rtol=0, atol=1e-5)


@pytest.mark.parametrize("name,extra", [("attention", {}), ("max", {"fusion": {"fcooper_stage": "backbone"}})])
def test_a_copy_of_the_ego_at_the_identity_pose_changes_nothing(name, extra):
    """A collaborator that sees exactly what the ego sees, from the same pose: each level's attention weighs two
    equal agents equally (max of equal maps), so every level, hence the head, is the ego's alone."""
    rng_batch = agents_batch(3)
    ego = rng_batch.points[0]
    twin = make_batch([([ego, ego.clone()], torch.eye(4).repeat(2, 1, 1), rng_batch.gt_boxes[0])])
    alone = make_batch([([ego], torch.eye(4)[None], rng_batch.gt_boxes[0])])
    model = _ms(name, extra).eval()
    with torch.no_grad():
        two, one = model(twin), model(alone)
    assert len(two.messages[0]) == 1 and one.messages == [[]]
    torch.testing.assert_close(two.head.cls_logits, one.head.cls_logits, rtol=0, atol=1e-4)
    torch.testing.assert_close(two.fused, one.fused, rtol=0, atol=1e-4)


# ------------------------------------------------------------------------------------------------ the volume
def _send_about_half(model, batch) -> None:
    """Set a Where2comm threshold at the collaborators' median confidence (the untrained head's scores)."""
    with torch.no_grad():
        conf = model(batch).agent_head.confidence()[1:3]
    model.communication.threshold = float(conf.median())


def test_the_volume_counts_exactly_the_masked_level0_cells():
    model = _ms("where2comm").eval()
    batch = agents_batch(3)
    _send_about_half(model, batch)
    with torch.no_grad():
        out = model(batch)
    ny, nx = model.head.grid.shape
    mask = out.comm_mask
    sent = [int(mask[row].sum()) for row in (1, 2)]
    assert all(0 < k < ny * nx for k in sent)
    msgs = out.messages[0]
    assert [m.sender for m in msgs] == [1, 2] and all(m.is_sparse and m.level == 0 for m in msgs)
    for m, k in zip(msgs, sent):
        assert m.num_value_elements == 16 * k and m.num_elements == 17 * k  # values + one index per cell
        assert m.shape == (16, ny, nx)
        assert torch.equal(m.sent_mask()[0], mask[m.sender, 0])
    # The receiver fuses no more than it received: in the sender's frame, a collaborator's level 0 is zero off
    # its sent cells, its coarser levels hold data over them only; the egos hold every cell of their own maps.
    from bm2cp.models.multiscale import received_levels, warp_levels

    with torch.no_grad():
        sent = model.transmit(batch)
        own = received_levels(model.backbone, sent.features, sent.messages, batch.record_len)
    assert own.frame == "sender" and [tuple(x.shape) for x in own.maps] == [(4, 16, 40, 80), (4, 32, 20, 40),
                                                                             (4, 64, 10, 20)]
    for row in (1, 2):
        assert torch.equal(own.masks[0][row], mask[row])
        assert bool(torch.all(own.maps[0][row] * (1 - own.masks[0][row]) == 0))
        assert torch.equal(own.masks[1][row], torch.nn.functional.max_pool2d(mask[row], 2))
        assert 0 < int(own.masks[2][row].sum()) < 10 * 20
    assert all(bool(torch.all(m[[0, 3]] == 1)) for m in own.masks)
    ego = warp_levels(own, batch.record_len)
    assert ego.frame == "ego" and all(torch.equal(a[[0, 3]], b[[0, 3]]) for a, b in zip(ego.maps, own.maps))


def test_the_shortcut_sends_and_counts_the_dense_upper_levels():
    """The releases' shortcut: levels 1 and 2 of each collaborator from its unmasked map, sent dense and counted.
    With dense level 0 (attention) it fuses what the default fuses (the same maps, computed by the sender)."""
    batch = agents_batch(3)
    default = _ms("attention").eval()
    shortcut = _ms("attention", SHORTCUT).eval()
    shortcut.load_state_dict(default.state_dict())
    with torch.no_grad():
        a, b = default(batch), shortcut(batch)
    torch.testing.assert_close(b.head.cls_logits, a.head.cls_logits, rtol=0, atol=1e-4)
    level0 = 16 * 40 * 80
    assert [m.num_value_elements for m in a.messages[0]] == [level0, level0]
    assert sorted((m.sender, m.level, m.num_value_elements) for m in b.messages[0]) == [
        (s, lvl, n) for s in (1, 2) for lvl, n in enumerate([level0, 32 * 20 * 40, 64 * 10 * 20])]
    # Sparse level 0 (Where2comm): the upper levels are dense whatever the mask; each message of a sender is
    # counted once (frame_result sums every bev message to the ego).
    model = _ms("where2comm", SHORTCUT).eval()
    _send_about_half(model, batch)
    with torch.no_grad():
        out = model(batch)
    assert all(0 < int(out.comm_mask[row].sum()) < 40 * 80 for row in (1, 2))
    from bm2cp.eval.frames import frame_result

    msgs = out.messages[0]
    cells = [int(out.comm_mask[row].sum()) for row in (1, 2)]
    expected = sum(16 * k for k in cells) + 2 * (32 * 20 * 40 + 64 * 10 * 20)
    dets = model.postprocess(out, batch)
    result = frame_result(0, SimpleNamespace(scenario="s", timestamp=0, ego_id=0), dets[0], batch.gt_boxes[0], msgs)
    assert result.num_value_elements == expected and result.num_messages == 6
    # The wire format has no level field: the runtime codec refuses an upper level rather than mislabel it.
    from bm2cp.runtime.codec import Codec, WireHeader

    upper = next(m for m in msgs if m.level > 0)
    with pytest.raises(ValueError, match="level"):
        Codec().encode(upper, WireHeader(timestamp_ns=0, grid_id=0))
    Codec().encode(next(m for m in msgs if m.level == 0), WireHeader(timestamp_ns=0, grid_id=0))


# --------------------------------------------------------------------------------------------------- learning
def test_multiscale_where2comm_overfits():
    torch.manual_seed(0)
    batch = overfit_frames(frames=4, agents=3, boxes=5, extent=(26.0, 12.0))
    model = _ms("where2comm")
    assert_learns(model, batch, steps=80, lr=3e-3)


# ----------------------------------------------------------------------------------------------------- config
def test_config_is_strict_and_refuses_what_has_no_multiscale_form():
    with pytest.raises(ConfigError, match="multiscale"):
        build_model("where2comm", merge_params(TINY, {"fusion": {"multiscale": "yes"}}))
    with pytest.raises(ConfigError, match="multiscale_shortcut"):
        build_model("where2comm", merge_params(TINY, {"fusion": {"multiscale_shortcut": True}}))
    for name in ("v2vnet", "no_fusion", "late", "early", "fcooper"):  # fcooper: its default pillar stage
        with pytest.raises(ConfigError, match="fusion.multiscale"):
            build_model(name, merge_params(TINY, MS))
    off_grid = {"fusion": {"multiscale": True}, "backbone": {"strides": [2, 2, 2], "upsample_strides": [2, 4, 8]}}
    with pytest.raises(ConfigError, match="upsample_strides"):  # level 0 (stride 2) off the head's grid (stride 1)
        build_model("attention", merge_params(TINY, off_grid))
    with pytest.raises(ConfigError, match="upsample_strides"):
        build_model("bm2cp", merge_params(BM2CP_TINY, off_grid))


def test_the_packaged_multiscale_experiments():
    from bm2cp.commands.train import resolve_config
    from bm2cp.engine.builders import build_model as build_from_experiment
    from bm2cp.engine.experiment import load_experiment

    for method in ("where2comm", "attention", "bm2cp"):
        for data in ("", "-dair"):
            cfg = load_experiment(resolve_config(f"lite-{method}-ms{data}"))
            single = load_experiment(resolve_config(f"lite-{method}{data}"))
            assert cfg.model.name == method and cfg.optim == single.optim and cfg.data == single.data
            assert cfg.model.params["fusion"] == {"multiscale": True}
            assert cfg.model.params["backbone"] == {"shrink_channels": 64}
    model = build_from_experiment(load_experiment(resolve_config("lite-where2comm-ms")))
    assert isinstance(model.collaboration, MultiScaleFeatureFusion) and model.backbone.out_channels == 64


# ------------------------------------------------------------------------------------------ setting off: unchanged
def test_the_backbone_halves_compose_to_the_whole_network():
    torch.manual_seed(0)
    model = build_model("attention", TINY)
    bb = model.backbone.eval()
    x = torch.randn(2, 16, 40, 80)
    with torch.no_grad():
        whole = bb.forward_maps(x)
        levels = bb.stage_maps(x)
        assert torch.equal(bb.decode_levels(levels), whole)
        assert torch.equal(bb.decode_levels(bb.stage_maps(x, last=1) + bb.stage_maps(levels[0], first=1)), whole)
    assert bb.level_strides == (1, 2, 4) and bb.level_channels == (16, 32, 64)
    assert [tuple(t.shape[1:]) for t in levels] == [(16, 40, 80), (32, 20, 40), (64, 10, 20)]


PRETRAINED = Path(__file__).resolve().parents[2] / "bm2cp" / "pretrained"
#: Seeded outputs of the packaged weights (``agents_batch(3)``, bm2cp with a 128 x 256 front camera per agent;
#: eval mode), computed with the code before multi-scale fusion existed (commit 72956a8): sum and sum of |.| of
#: the class logits, sum of |box residuals|, and the values of each message of sample 0. Floats to 1e-5 relative
#: (CPUs differ in rounding; on the machine that made them, the code with multi-scale fusion gives them to the
#: last bit, gradients included); counts exactly. A deliberate change of what a packaged model computes updates
#: its row here.
BEFORE = {
    "where2comm": (-114120.40654492378, 114120.40654492378, 30390.60777099477, [736608, 735936]),
    "attention": (-111397.80369758606, 111397.80369758606, 29870.606905904482, [786432, 786432]),
    "max": (-107384.6527273655, 107387.70313858986, 27580.86776212603, [27936, 27136]),
    "bm2cp": (-120043.80414795876, 120050.26219010353, 30041.905361322453,
              [67, 73, 58, 77, 60, 68, 36096, 32640]),
}


def _fingerprint(name: str):
    from bm2cp.engine.builders import build_model as build_from_experiment
    from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata
    from bm2cp.engine.experiment import experiment_from_yaml

    path = PRETRAINED / f"lite-{name}.safetensors"
    cfg = experiment_from_yaml(read_model_metadata(path)["config"], str(path))
    model = build_from_experiment(cfg)
    load_model_weights(model, path)  # strict: the state-dict keys and shapes are the packaged ones
    model.eval()
    batch = agents_batch(3)
    if model.camera_encoder is not None:
        batch = add_front_cameras(batch, height=128, width=256)
    with torch.no_grad():
        out = model(batch)
    cls, reg = out.head.cls_logits.double(), out.head.box_reg.double()
    return model, (float(cls.sum()), float(cls.abs().sum()), float(reg.abs().sum()),
                   [m.num_value_elements for m in out.messages[0]])


@pytest.mark.parametrize("name", sorted(BEFORE))
def test_packaged_weights_compute_what_they_computed(name):
    model, (s, a, r, counts) = _fingerprint(name)
    assert type(model.collaboration) is FeatureFusion and not isinstance(model.fusion, LevelFusions)
    want = BEFORE[name]
    assert counts == want[3]
    for got, exp in zip((s, a, r), want[:3]):
        assert got == pytest.approx(exp, rel=1e-5)


def test_fusion_switches_of_a_multiscale_model():
    """``bm2cp eval --fusion no_fusion / late / max`` on a multi-scale model: alone, each agent's levels pass
    through their trained fusions alone (no_fusion = the model on a sample of the ego alone)."""
    from bm2cp.engine.fusion_switch import current_strategy, switch_fusion

    batch = agents_batch(3)
    model = _ms("attention").eval()
    with torch.no_grad():
        alone = model(_ego_alone(batch)).head.cls_logits
    trained = model.collaboration
    assert current_strategy(model) == "features-multiscale/AttentionFusion"
    assert switch_fusion(model, "attention", model_name="m").endswith("(unchanged)")
    keys = set(model.state_dict())
    switch_fusion(model, "no_fusion", model_name="m")
    assert set(model.state_dict()) == keys  # the trained level fusions stay registered
    with torch.no_grad():
        out = model(batch)
    assert out.messages == [[], []]
    torch.testing.assert_close(out.head.cls_logits, alone, rtol=0, atol=1e-5)
    model.set_collaboration(trained)
    switch_fusion(model, "late", model_name="m")
    with torch.no_grad():
        out = model(batch)
        dets = model.postprocess(out, batch)
    assert out.head is None and len(dets) == 2 and [m.kind for m in out.messages[0]] == ["boxes", "boxes"]
    torch.testing.assert_close(out.agent_head.cls_logits[[0, 3]], alone, rtol=0, atol=1e-5)
    model.set_collaboration(trained)
    switch_fusion(model, "max", model_name="m")
    assert current_strategy(model) == "features-multiscale/MaxFusion"
    with torch.no_grad():
        assert torch.isfinite(model(batch).head.cls_logits).all()
    with pytest.raises(ConfigError, match="concat"):
        switch_fusion(model, "concat", model_name="m")


@pytest.mark.parametrize("name", ["where2comm", "bm2cp"])
def test_agents_computed_alone_send_and_detect_what_the_joint_forward_does(name):
    """Split per agent (:mod:`bm2cp.models.agent_split`, the runtime's agent processes): each collaborator's
    level-0 message and the ego's output equal the joint forward's."""
    import numpy as np

    from bm2cp.models.agent_split import collaborator_messages, depth_messages, ego_output, ego_transmit
    from models_synth import make_sample

    model = _ms(name, base=TINY if name != "bm2cp" else merge_params(TINY, BM2CP_TINY)).eval()
    batch = make_batch([make_sample(np.random.default_rng(0), num_agents=3, num_boxes=3)])
    if model.camera_encoder is not None:
        batch = add_front_cameras(batch)
    with torch.no_grad():
        joint = model.transmit(batch)
        joint_out = model.receive(batch, joint)
        depth = [m for row in range(3) for m in depth_messages(model, batch, row)]
        sent = [m for row in (1, 2) for m in collaborator_messages(model, batch, row, depth)]
        out, _ = ego_output(model, batch, ego_transmit(model, batch, depth), [1, 2], sent + depth)
    joint_bev = sorted((m for m in joint.messages[0] if m.kind == "bev"), key=lambda m: m.sender)
    split_bev = sorted((m for m in sent if m.kind == "bev"), key=lambda m: m.sender)
    assert [m.sender for m in split_bev] == [m.sender for m in joint_bev] == [1, 2]
    for g, e in zip(split_bev, joint_bev):
        assert torch.equal(g.indices, e.indices) and g.shape == e.shape == (16, 40, 80)
        torch.testing.assert_close(g.values, e.values, rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(out.head.cls_logits, joint_out.head.cls_logits, rtol=1e-4, atol=1e-4)
    torch.testing.assert_close(out.head.box_reg, joint_out.head.box_reg, rtol=1e-4, atol=1e-4)


# --------------------------------------------------------------------------------------- BatchNorm statistics
@pytest.mark.parametrize("name", ["bm2cp", "where2comm"])
def test_sender_side_pass_leaves_running_statistics_to_the_detection_path(name):
    """The sender's own decode (BM2CP's importance map, Where2comm's confidence) is a side pass: a training
    forward moves the deblocks' and the upper stages' BatchNorm statistics once, by the receiver's decode, to
    exactly what that decode alone gives (:mod:`bm2cp.models.norm_stats`)."""
    base = merge_params(BM2CP_TINY, {"backbone": {"shrink_channels": 24}}) if name == "bm2cp" else TINY
    batch = bm2cp_testkit.make_batch(record_len=(3,), num_points=800, seed=7) if name == "bm2cp" else agents_batch(3)
    model = _ms(name, base=base).train()
    bns = [m for part in [*model.backbone.deblocks, *model.backbone.stages[1:]] for m in part.modules()
           if isinstance(m, torch.nn.BatchNorm2d)]
    counts = [int(bn.num_batches_tracked) for bn in bns]
    captured = {}
    decode = model.backbone.decode_levels

    def spy(levels):
        captured["levels"] = [x.detach().clone() for x in levels]  # the last call: the receiver's
        return decode(levels)

    model.backbone.decode_levels = spy
    model(batch)
    assert [int(bn.num_batches_tracked) for bn in bns] == [c + 1 for c in counts]
    # the deblocks' statistics are those of the receiver's decode alone, run on a fresh copy
    ref = _ms(name, base=base).train()
    with torch.no_grad():
        ref.backbone.decode_levels(captured["levels"])
    for got, want in zip(model.backbone.deblocks.modules(), ref.backbone.deblocks.modules()):
        if isinstance(got, torch.nn.BatchNorm2d):
            torch.testing.assert_close(got.running_mean, want.running_mean, rtol=0, atol=1e-6)
            torch.testing.assert_close(got.running_var, want.running_var, rtol=0, atol=1e-6)
