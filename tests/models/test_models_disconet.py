"""DiscoNet (``bm2cp.models.fusion.disconet``, ``bm2cp.models.distill``): the per-cell edge-weight fusion against a
per-sample float64 reference, masking of padded and absent agents, the model with 1, 2 and 5 agents, the frozen
teacher, the KL term, the teacher's loading from a run folder (and its errors), and a tiny overfit."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import torch
import torch.nn.functional as F
import yaml

from bm2cp.engine.checkpoint import CheckpointManager, TrainState, load_model_weights
from bm2cp.errors import ConfigError
from bm2cp.models.distill import TEACHER_KEY, DistillationLoss, cell_kl, clean_to_ego
from bm2cp.models.fusion.disconet import DiscoFusion
from bm2cp.models.zoo import build_model

from collab_probe import assert_dense_messages, assert_learns
from models_synth import (
    SMALL, TINY, agents_batch, fusion_inputs, make_batch, make_sample, overfit_frames, packaged_experiment,
)

NO_TEACHER = {"distill": {"weight": 0.0}}


def reference(f: DiscoFusion, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
    """The field's per-sample loop: w_j = edge([F_j; F_0]), softmax over the agents holding the cell."""
    outs, start = [], 0
    for n in record_len.tolist():
        x = features[start:start + n]
        m = mask[start:start + n].clone()
        m[0] = 1.0
        w = f.edge(torch.cat([x, x[:1].expand_as(x)], dim=1))
        e = torch.exp(w) * m
        outs.append((e / e.sum(0, keepdim=True) * x).sum(0))
        start += n
    return torch.stack(outs)


def _fusion(c=6) -> DiscoFusion:
    torch.manual_seed(0)
    f = DiscoFusion(channels=c, hidden=[8, 4]).double().eval()  # eval: BatchNorm with running statistics
    with torch.no_grad():  # BN statistics that keep the final ReLU's input away from 0 on most cells
        for bn in (m for m in f.modules() if isinstance(m, torch.nn.BatchNorm2d)):
            bn.running_mean.normal_(0.0, 0.3)
            bn.running_var.uniform_(0.5, 2.0)
    return f


def test_matches_per_sample_reference():
    f = _fusion()
    x, m, rl = fusion_inputs([3, 1, 2], height=5, width=7)
    with torch.no_grad():
        out = f(x, m, rl)
        assert torch.allclose(out, reference(f, x, m, rl), atol=1e-12)
        weights, _ = f.edge_weights(x, m, rl)
        assert weights.shape == (3, 3, 1, 5, 7)
        assert torch.allclose(weights.sum(1), torch.ones(3, 1, 5, 7, dtype=torch.float64))
        assert weights[:, 1:].std() > 0.01  # the weights are not uniform: the edge network decides them


def test_padded_and_absent_agents_are_masked():
    f = _fusion()
    x, m, _ = fusion_inputs([2], height=5, width=7)
    with torch.no_grad():
        alone = f(x, m, torch.tensor([2]))
        g, gm, _ = fusion_inputs([5], height=5, width=7, seed=1)
        batched, = f(torch.cat([x, 1e3 * g]), torch.cat([m, gm]), torch.tensor([2, 5]))[:1]
        assert torch.allclose(batched, alone[0], atol=1e-12)
        weights, _ = f.edge_weights(torch.cat([x, g]), torch.cat([m, gm]), torch.tensor([2, 5]))
        assert (weights[0, 2:] == 0).all()  # padding slots of the 2-agent sample
        assert (weights[0, 1][m[1] == 0] == 0).all()  # cells outside the collaborator's view
        # A collaborator that sent nothing (mask 0) with garbage features changes nothing.
        silent = f(torch.cat([x, 1e3 * g[:1]]), torch.cat([m, torch.zeros_like(m[:1])]), torch.tensor([3]))
        assert torch.allclose(silent, alone, atol=1e-12)
        # The ego alone is the identity; its mask is taken as ones whatever is passed.
        assert torch.allclose(f(x[:1], torch.zeros_like(m[:1]), torch.tensor([1])), x[:1], atol=1e-12)


def _student(params=None, *, teacher=None, weight=1e4 / 256):
    """A TINY DiscoNet student distilled from ``teacher`` (an early-fusion model; a fresh one when None)."""
    torch.manual_seed(0)
    params = {"scale": "lite", **TINY, **NO_TEACHER, **(params or {})}
    model = build_model("disconet", params)
    teacher = build_model("early", {k: v for k, v in params.items() if k != "distill"}) if teacher is None else teacher
    model.aux_loss = DistillationLoss(teacher=teacher, weight=weight, grid=model.head.grid,
                                      channels=model.fusion.out_channels)
    return model, teacher


@pytest.mark.parametrize("agents", [1, 2, 5])
def test_model_forward_backward(agents):
    batch = agents_batch(agents)
    model, _ = _student()
    model.train()
    out = model(batch)
    loss = model.loss(out, batch)
    assert torch.isfinite(loss.total) and loss.terms["distill"] > 0
    assert out.fused is not None and out.fused.shape == (2, model.fusion.out_channels) + model.head.grid.shape
    loss.total.backward()
    grads = [p.grad for p in model.fusion.parameters()]
    assert all(g is not None and torch.isfinite(g).all() for g in grads)
    if agents == 1:  # no collaborator: the softmax over one agent is constant, the edge network learns nothing
        assert all((g == 0).all() for g in grads)
    else:
        assert sum(g.abs().sum() for g in grads) > 0
    assert_dense_messages(model, out, agents=agents)


def test_teacher_is_frozen_while_the_student_trains():
    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=3, num_boxes=3, extent=(15.0, 6.5))])
    model, teacher = _student(SMALL)
    before = {k: v.clone() for k, v in teacher.state_dict().items()}  # BN running statistics included
    opt = torch.optim.Adam(model.parameters(), lr=1e-2)
    in_optimizer = {id(p) for group in opt.param_groups for p in group["params"]}
    assert not in_optimizer & {id(p) for p in teacher.parameters()}
    assert all(not p.requires_grad for p in teacher.parameters())
    for _ in range(3):
        model.train()
        loss = model.loss(model(batch), batch)
        opt.zero_grad()
        loss.total.backward()
        opt.step()
        assert not teacher.training and not any(m.training for m in teacher.modules())
    assert all(torch.equal(before[k], v) for k, v in teacher.state_dict().items())
    assert all(p.grad is None for p in teacher.parameters())
    # The student's checkpoint holds the student only: the same keys as a student without a teacher.
    alone = build_model("disconet", {"scale": "lite", **SMALL, **NO_TEACHER})
    assert model.state_dict().keys() == alone.state_dict().keys()


@pytest.mark.filterwarnings("ignore:reduction. 'mean' divides")  # the field's reduction, on purpose
def test_kl_term():
    g = torch.Generator().manual_seed(0)
    s = torch.randn(2, 5, 3, 4, generator=g, dtype=torch.float64)
    t = torch.randn(2, 5, 3, 4, generator=g, dtype=torch.float64)
    assert cell_kl(s, s) == 0
    assert cell_kl(s, s + 3.0) < 1e-12  # softmax is shift invariant
    # The field's nn.KLDivLoss mean over elements is the per-cell KL / C.
    field = torch.nn.KLDivLoss(reduction="mean")(
        F.log_softmax(s.permute(0, 2, 3, 1).reshape(-1, 5), 1), F.softmax(t.permute(0, 2, 3, 1).reshape(-1, 5), 1))
    assert torch.allclose(cell_kl(s, t), 5 * field, atol=1e-12) and cell_kl(s, t) > 0
    p, q = F.softmax(t[0, :, 1, 2], 0), F.softmax(s[0, :, 1, 2], 0)  # one cell, by hand
    assert torch.allclose(cell_kl(s[:1, :, 1:2, 2:3], t[:1, :, 1:2, 2:3]), (p * (p / q).log()).sum(), atol=1e-12)


def test_teacher_sees_clean_poses(tiny_batch):
    class Sample:
        def __init__(self, t):
            self.to_ego_clean = t

    noisy = tiny_batch.to_ego.clone()
    clean = [noisy[:3].numpy().copy(), noisy[3:].numpy().copy()]
    clean[0][1, 0, 3] += 2.0
    tiny_batch.samples = [Sample(c) for c in clean]
    assert torch.allclose(clean_to_ego(tiny_batch)[1, 0, 3], noisy[1, 0, 3] + 2.0)
    assert torch.equal(clean_to_ego(tiny_batch)[[0, 2, 3]], noisy[[0, 2, 3]])


def _save_run(tmp_path, model, name, params):
    config = yaml.safe_dump({"model": {"name": name, "params": params}})
    opt = torch.optim.Adam(model.parameters())
    CheckpointManager(directory=tmp_path / "checkpoints").save(model=model, optimizer=opt, train=TrainState(), rng={},
                                                               model_name=name, config_yaml=config)
    return tmp_path


def test_teacher_loads_from_a_run_folder_and_bad_teachers_give_one_line_errors(tmp_path, tiny_batch):
    params = {"scale": "lite", **TINY}
    torch.manual_seed(1)
    early = build_model("early", params)
    run = _save_run(tmp_path / "early", early, "early", params)
    student = build_model("disconet", {**params, "distill": {"teacher": str(run)}})
    rng_state = torch.get_rng_state()
    loaded = student.aux_loss.teacher
    assert torch.equal(torch.get_rng_state(), rng_state)  # a resumed run's random stream is not shifted
    assert all(torch.equal(a, b) for a, b in zip(loaded.state_dict().values(), early.state_dict().values()))
    assert not loaded.training and not any(p.requires_grad for p in loaded.parameters())
    assert "distill" in student.loss(student(tiny_batch), tiny_batch).terms

    def error(teacher: str) -> str:
        model = build_model("disconet", {**params, "distill": {"teacher": teacher}})
        with pytest.raises(ConfigError) as info:
            model.loss(model(tiny_batch), tiny_batch)
        message = str(info.value)
        assert message.startswith(TEACHER_KEY) and "\n" not in message
        return message

    assert "train it first" in error("")
    assert "no such run folder" in error(str(tmp_path / "missing"))
    other = {"scale": "lite", **TINY, "backbone": {**TINY["backbone"], "upsample_filters": [8, 8, 8]}}
    narrow = _save_run(tmp_path / "narrow", build_model("early", other), "early", other)
    assert "not the student's" in error(str(narrow))
    no_fusion = _save_run(tmp_path / "nf", build_model("no_fusion", params), "no_fusion", params)
    assert "not an early-fusion" in error(str(no_fusion))
    # The student's own checkpoint evaluates without the teacher file.
    student_run = _save_run(tmp_path / "student", student, "disconet", {**params, "distill": {"teacher": str(run)}})
    fresh = build_model("disconet", {**params, "distill": {"teacher": str(tmp_path / "deleted")}})
    load_model_weights(fresh, student_run / "checkpoints" / "step-00000000" / "model.safetensors")
    fresh.eval()
    with torch.no_grad():
        assert len(fresh.postprocess(fresh(tiny_batch), tiny_batch)) == 2


def test_config_is_typed_and_strict():
    assert build_model("disconet", {"scale": "full"}).fusion.edge.net[0].out_channels == 128
    assert build_model("disconet", {**TINY, **NO_TEACHER}).aux_loss is None
    with pytest.raises(ConfigError, match="unknown key"):
        build_model("disconet", {"distill": {"lambda": 1.0}})
    with pytest.raises(ConfigError, match="distill.weight"):
        build_model("disconet", {"distill": {"weight": -1.0}})
    with pytest.raises(ConfigError, match="fusion.disconet.hidden"):
        build_model("disconet", {"fusion": {"disconet": {"hidden": []}}})


def test_overfits_synthetic_frames():
    torch.manual_seed(0)
    batch = overfit_frames()
    model, _ = _student(SMALL)
    first, last = assert_learns(model, batch, steps=70)
    assert last["distill"] < 0.2 * first["distill"]


@pytest.mark.parametrize("name", ["lite-disconet", "full-disconet-opv2v", "full-disconet-dair"])
def test_packaged_experiments_build(name):
    from bm2cp.commands.train import resolve_config
    from bm2cp.engine.experiment import load_experiment

    cfg = packaged_experiment(name, "disconet")
    model = build_model(cfg.model.name, cfg.model.params)
    assert isinstance(model.fusion, DiscoFusion) and isinstance(model.aux_loss, DistillationLoss)
    # the lite teacher is the packaged lite-early; a full-scale one is stage one's default run folder
    expected = "pretrained:lite-early" if name.startswith("lite-") else f"runs/{name.replace('disconet', 'early')}"
    assert model.aux_loss.source == expected
    teacher = load_experiment(resolve_config(name.replace("disconet", "early")))
    assert cfg.optim == teacher.optim and cfg.data == teacher.data
    params = copy.deepcopy(cfg.model.params)
    del params["distill"]
    assert params == teacher.model.params  # the teacher's maps fit the student's


@pytest.mark.parametrize("name", ["lite-disconet", "lite-disconet-dair"])
def test_lite_experiments_find_the_packaged_teacher_without_a_run_folder(name, tmp_path, monkeypatch):
    from safetensors.torch import load_file

    from bm2cp.pretrained import weights_path

    monkeypatch.chdir(tmp_path)  # no runs/ folder anywhere near
    cfg = packaged_experiment(name, "disconet")
    teacher = build_model(cfg.model.name, cfg.model.params).aux_loss.teacher
    packaged = load_file(str(weights_path("lite-early")))
    assert all(torch.equal(v, packaged[k]) for k, v in teacher.state_dict().items())
    assert not teacher.training


def test_a_full_scale_student_without_its_teacher_says_how_to_make_one(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    cfg = packaged_experiment("full-disconet-opv2v", "disconet")
    loss = build_model(cfg.model.name, cfg.model.params).aux_loss
    with pytest.raises(ConfigError) as info:
        loss.teacher
    message = str(info.value)
    assert message.startswith(TEACHER_KEY) and "\n" not in message
    assert "runs/full-early-opv2v: no such run folder" in message and "bm2cp train full-early-opv2v" in message
