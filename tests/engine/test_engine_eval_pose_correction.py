"""``bm2cp eval RUN --pose-correction`` on a tiny Where2comm checkpoint and in-memory noisy samples: result file
tag and keys, pose errors vs clean poses, pose messages in the communication totals only, refusal for no_fusion."""

from __future__ import annotations

import functools
import dataclasses
import math

import numpy as np
import pytest
import torch
import yaml

from bm2cp.cli import main
from bm2cp.data.collate import Collator
from bm2cp.data.sample import CooperativeSample
from bm2cp.data.types import AgentFrame
from bm2cp.engine import evaluate
from bm2cp.engine.checkpoint import CheckpointManager, TrainState
from bm2cp.engine.experiment import resolved_yaml
from bm2cp.geometry.boxes import transform_boxes
from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.models.robust.local_boxes import LocalBoxes
from bm2cp.models.zoo import build_model
from engine_helpers import tiny_config

TINY = {"grid": {"pc_range": [-32.0, -16.0, -3.0, 32.0, 16.0, 1.0]}, "pillars": {"channels": 16},
        "backbone": {"layers": [1, 1, 1], "filters": [16, 32, 64], "upsample_filters": [16, 16, 16]}}
NOISE = np.array([[0.6, -0.4, math.radians(1.5)], [-0.5, 0.5, math.radians(-1.0)]])


def noisy_samples(n: int) -> list[CooperativeSample]:
    """3 agents, 6 cars; collaborators share poses with NOISE; random points (the detector is an oracle here)."""
    rng = np.random.default_rng(0)
    out = []
    for i in range(n):
        clean = [np.eye(4)] + [pose_from_xyz_yaw(*rng.uniform(-6, 6, 2), 0.0, rng.uniform(-1, 1)) for _ in range(2)]
        shared = [clean[0]] + [pose_from_xyz_yaw(c[0, 3] + d[0], c[1, 3] + d[1], 0.0,
                                                 math.atan2(c[1, 0], c[0, 0]) + d[2]) for c, d in zip(clean[1:], NOISE)]
        gt = np.column_stack([rng.uniform(-25, 25, 6), np.linspace(-12, 12, 6), np.full(6, -1.0),
                              np.full(6, 4.0), np.full(6, 1.8), np.full(6, 1.5), rng.uniform(-3, 3, 6)])
        agents = [AgentFrame(agent_id=a, lidar_pose=clean[a], cameras=None,
                             points=rng.uniform(-20, 20, (300, 4)).astype(np.float32)) for a in range(3)]
        out.append(CooperativeSample(scenario="s", timestamp=i, ego_id=0, agents=agents, to_ego=np.stack(shared),
                                     to_ego_clean=np.stack(clean), gt_boxes=gt, gt_ids=np.arange(6)))
    return out


def oracle_local(model, batch, config):
    """Every agent's GT in its own clean frame, 5 cm of noise: what a good detector would send."""
    rng = np.random.default_rng(1)
    out = []
    for s in batch.samples:
        for a in range(s.num_agents):
            b = transform_boxes(s.gt_boxes, np.linalg.inv(s.to_ego_clean[a]))
            b[:, :2] += rng.normal(scale=0.05, size=(len(b), 2))
            out.append(LocalBoxes(boxes=b, scores=np.ones(len(b)), variances=np.tile([0.01, 0.01, 1e-4], (len(b), 1)),
                                  cluster_sizes=np.ones(len(b), np.int64)))
    return out


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    run = tmp_path_factory.mktemp("robust") / "run"
    cfg = tiny_config()
    cfg.model.name, cfg.model.params = "where2comm", TINY
    cfg.data.cooperative = dataclasses.replace(cfg.data.cooperative, pc_range=tuple(TINY["grid"]["pc_range"]))
    torch.manual_seed(0)
    model = build_model("where2comm", TINY)
    CheckpointManager(directory=run / "checkpoints").save(
        model=model, optimizer=torch.optim.Adam(model.parameters()), train=TrainState(step=1), rng={},
        model_name="where2comm", config_yaml=resolved_yaml(cfg))
    return run


@pytest.fixture
def in_memory(monkeypatch):
    samples = noisy_samples(4)
    real = evaluate.evaluate_checkpoint
    monkeypatch.setattr(evaluate, "evaluate_checkpoint", functools.partial(
        real, build_dataset=lambda cfg, split, **kw: samples, build_collate=lambda cfg: Collator()))
    monkeypatch.setattr("bm2cp.models.robust.corrected.detect_local", oracle_local)
    return samples


def test_pose_corrected_eval_writes_tagged_result_with_smaller_pose_errors(run_dir, in_memory, capsys):
    assert main(["eval", str(run_dir), "--batch-size", "2"]) == 0
    assert main(["eval", str(run_dir), "--pose-correction", "--batch-size", "2"]) == 0
    plain = yaml.safe_load((run_dir / "eval" / "test.yaml").read_text())
    fixed = yaml.safe_load((run_dir / "eval" / "test_pose-corrected.yaml").read_text())
    assert plain["pose_correction"] is False and "pose_errors" not in plain
    assert fixed["pose_correction"] is True and fixed["collaboration"].endswith("+ pose-corrected (lidar boxes)")
    err = fixed["pose_errors"]
    assert err["collaborators"] == 8 and err["xy_error_before_m"] > 0.6
    assert err["xy_error_after_m"] < 0.15 * err["xy_error_before_m"]
    assert err["yaw_error_after_deg"] < 0.3 * err["yaw_error_before_deg"]
    # 2 collaborators x 6 boxes x 6 numbers per frame: in the totals, not in the paper's feature |F|_0
    comm_p, comm_f = plain["communication"], fixed["communication"]
    assert comm_f["mean_elements"] == pytest.approx(comm_p["mean_elements"] + 72)
    assert comm_f["mean_value_elements"] == pytest.approx(comm_p["mean_value_elements"])
    assert fixed["num_frames"] == 4 and set(fixed["ap"]) == {"0.3", "0.5", "0.7"}


def test_pose_correction_is_refused_without_collaboration(run_dir, capsys):
    code = main(["eval", str(run_dir), "--pose-correction", "--fusion", "no_fusion"])
    err = capsys.readouterr().err
    assert code == 2 and "--pose-correction" in err and "no_fusion" in err and "Traceback" not in err


def test_pose_boxes_flag_names_the_result_and_needs_pose_correction(run_dir, capsys):
    import argparse

    from bm2cp.commands.eval import _tagged_name, add_arguments

    parser = argparse.ArgumentParser()
    add_arguments(parser)
    args = parser.parse_args([str(run_dir), "--pose-correction", "--pose-boxes", "all", "--noise-std", "0.4"])
    assert _tagged_name("test", args) == "test_pose-corrected-all_noise-0.4"
    assert main(["eval", str(run_dir), "--pose-boxes", "all"]) == 2
    assert "only meaningful with --pose-correction" in capsys.readouterr().err
