"""Corrected poses replace the shared ones in the batch and reach every consumer of the collaborative forward
pass: the sent BEV messages (receiver warp), BM2CP's cooperative depth (pairwise transforms) and late fusion."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from bm2cp.models.collaboration import LateFusion, NoCollaboration
from bm2cp.data.sample import CooperativeSample
from bm2cp.data.types import AgentFrame
from bm2cp.errors import ConfigError
from bm2cp.models.robust import PoseCorrectedDetector, correct_batch, pose_corrected
from bm2cp.models.robust.corrected import pose_errors
from bm2cp.models.robust.local_boxes import LocalBoxes
from bm2cp.models.robust.pose_graph import matrix_with_se2, se2_from_matrix
from bm2cp.models.zoo import build_model

from models_synth import TINY, add_front_cameras, make_batch, make_sample

NOISE = np.array([[0.0, 0.0, 0.0], [0.5, -0.4, math.radians(1.5)], [-0.3, 0.6, math.radians(-1.0)]])


def noisy_scene(seed: int = 0, *, cameras: bool = False):
    """A 3-agent batch whose ``to_ego`` carries NOISE, its clean transforms, and oracle local boxes (each agent's
    GT in its own clean frame + 5 cm noise) standing in for the detector."""
    rng = np.random.default_rng(seed)
    points, clean, gt = make_sample(rng, num_agents=3, num_boxes=6, per_box=60, ground=300)
    clean64 = clean.double().numpy()
    shared = matrix_with_se2(clean64, se2_from_matrix(clean64) + NOISE)
    batch = make_batch([(points, torch.tensor(shared, dtype=torch.float32), gt)])
    if cameras:
        add_front_cameras(batch)
    batch.samples = [CooperativeSample(
        scenario="s", timestamp=0, ego_id=0, to_ego=shared, to_ego_clean=clean64, gt_boxes=gt.double().numpy(),
        gt_ids=np.arange(len(gt)), agents=[AgentFrame(agent_id=a, lidar_pose=np.eye(4), points=None, cameras=None)
                                           for a in range(3)])]
    local = []
    for a in range(3):
        inv = np.linalg.inv(clean64[a])
        b = gt.double().numpy().copy()
        b[:, :3] = b[:, :3] @ inv[:3, :3].T + inv[:3, 3]
        b[:, 6] += math.atan2(inv[1, 0], inv[0, 0])
        b[:, [0, 1]] += rng.normal(scale=0.05, size=(len(b), 2))
        local.append(LocalBoxes(boxes=b, scores=np.ones(len(b)), variances=np.tile([0.01, 0.01, 1e-4], (len(b), 1)),
                                cluster_sizes=np.ones(len(b), np.int64)))
    return batch, clean64, local


def test_corrected_transforms_reach_the_sent_messages():
    batch, clean, local = noisy_scene()
    shared_before = batch.to_ego.clone()
    fixed = correct_batch(None, batch, local=local)
    corrected = fixed.batch.to_ego.double().numpy()
    before, after = pose_errors(batch.to_ego.double().numpy(), clean)[1:], pose_errors(corrected, clean)[1:]
    assert np.all(after[:, 0] < 0.2 * before[:, 0]) and np.all(after[:, 1] < 0.3 * before[:, 1])
    assert torch.equal(batch.to_ego, shared_before)  # the input batch is not changed
    assert np.array_equal(fixed.batch.samples[0].to_ego, fixed.results[0].to_ego)
    assert np.array_equal(fixed.batch.samples[0].to_ego_clean, clean)
    # the correction payload: one (6, 6) pose message per collaborator, counted like any message
    msgs = fixed.messages[0]
    assert [(m.sender, m.receiver, m.kind, tuple(m.values.shape)) for m in msgs] == [(1, 0, "pose", (6, 6)),
                                                                                     (2, 0, "pose", (6, 6))]
    assert sum(m.num_elements for m in msgs) == 72

    torch.manual_seed(0)
    model = build_model("where2comm", TINY).eval()
    with torch.no_grad():
        out = model(fixed.batch)
    bev = [m for m in out.messages[0] if m.kind == "bev"]
    assert [m.sender for m in bev] == [1, 2]
    for m in bev:
        assert torch.allclose(m.transform, fixed.batch.to_ego[m.sender].float())
        assert not torch.allclose(m.transform, shared_before[m.sender], atol=1e-3)


def test_bm2cp_cooperative_depth_uses_the_corrected_pairwise_transforms():
    batch, clean, local = noisy_scene(1, cameras=True)
    fixed = correct_batch(None, batch, local=local)
    torch.manual_seed(0)
    model = build_model("bm2cp", {**TINY, "camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 12},
                                  "modal": {"token_grid": [4, 8]}}).eval()
    with torch.no_grad():
        out = model(fixed.batch)
    t = fixed.batch.to_ego.double()
    depth = [m for m in out.messages[0] if m.kind == "depth"]
    assert {(m.sender, m.receiver) for m in depth} >= {(1, 0), (2, 0)}
    for m in depth:
        pair = torch.linalg.inv(t[m.receiver]) @ t[m.sender]
        assert torch.allclose(m.transform.double(), pair, atol=1e-5)
    for m in out.messages[0]:
        if m.kind == "bev":
            assert torch.allclose(m.transform, fixed.batch.to_ego[m.sender])


def test_wrapper_adds_pose_messages_and_reports_errors_against_clean_poses(monkeypatch):
    batch, clean, local = noisy_scene(2)
    torch.manual_seed(0)
    model = build_model("where2comm", TINY).eval()
    wrapped = pose_corrected(model, model_name="where2comm")
    assert isinstance(wrapped, PoseCorrectedDetector) and wrapped.modalities == "lidar"
    # oracle boxes instead of the untrained detector's
    monkeypatch.setattr("bm2cp.models.robust.corrected.detect_local", lambda m, b, config: local)
    with torch.no_grad():
        out = wrapped(batch)
    kinds = [m.kind for m in out.messages[0]]
    assert kinds.count("pose") == 2 and kinds.count("bev") == 2
    assert len(wrapped.postprocess(out, batch)) == 1
    stats = wrapped.summary()
    assert stats["collaborators"] == 2 and stats["xy_error_after_m"] < 0.2 * stats["xy_error_before_m"]
    with pytest.raises(RuntimeError, match="evaluation-only"):
        wrapped.loss(out, batch)


def test_untrained_detector_finds_nothing_and_poses_stay_shared():
    rng = np.random.default_rng(3)
    batch = make_batch([make_sample(rng, num_agents=2, num_boxes=3, per_box=60, ground=300)])
    model = build_model("where2comm", TINY).eval()
    fixed = correct_batch(model, batch)  # the real local detection: no box above 0.3 with the 0.01 prior
    assert all(d is not None and len(d) == 0 for d in fixed.local)
    assert torch.equal(fixed.batch.to_ego, batch.to_ego) and fixed.messages == [[]]


def test_refused_where_nothing_is_shared_or_nothing_detects():
    model = build_model("where2comm", TINY)
    model.set_collaboration(NoCollaboration())
    with pytest.raises(ConfigError, match="no_fusion"):
        pose_corrected(model, model_name="where2comm")
    with pytest.raises(ConfigError, match="single-agent detection"):
        pose_corrected(torch.nn.Linear(2, 2), model_name="tiny")
    model.set_collaboration(LateFusion())  # late fusion: boxes are moved with the corrected poses too
    assert isinstance(pose_corrected(model, model_name="where2comm"), PoseCorrectedDetector)
