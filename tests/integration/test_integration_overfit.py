"""Overfit tests of the whole pipeline on real simulator output.

``bm2cp.sim`` (the ``opv2v-lite`` preset shrunk by ``KEY=VALUE`` overrides, the code path of ``bm2cp simulate``)
writes 3 frames of one scenario with 2 connected vehicles through the real OPV2V writer into ``tmp_path``; the
real reader, :class:`~bm2cp.data.dataset.CooperativeDataset` and collate feed the engine's :func:`train`, and
AP comes from the real evaluator (the trainer's validation and ``evaluate_checkpoint``, i.e. ``bm2cp eval``) on
the *same* frames (``val_split = train_split``).

- F-Cooper (intermediate fusion, PointPillars lite parts on a 64 x 32 m grid) trained for 90 steps without
  augmentation must reach AP@0.5 > 0.9. The scene holds 29 GT boxes over 3 frames, 2-3 per frame without a
  single LiDAR point of the ego (seen by the collaborator only), so the collaborator's features are needed.
- BM2CP with cameras (frames 0 and 2, 19 GT boxes) trained for 60 steps: the loss falls clearly and detection
  rises well above its value at initialisation (0); once with every sensor (the depth loss, supervised by the
  agents' LiDAR, must fall and the camera weights move) and once with the LiDAR removed from both agents, where
  any detection at all must come from the camera branch learning.

Choices: a 64 x 32 m evaluation range (80 x 40 pillars) and thin layers keep a training step near 0.2 s (LiDAR)
/ 0.3 s (BM2CP) on one CPU thread; the frames are 0.3 s apart (``frame_stride=3``) so they are not copies of each
other; the learning rate is 1e-2 (a tenth for the last quarter of the LiDAR run) since a few frames are
memorised, not generalised from.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from bm2cp.config import config_from_dict
from bm2cp.data.opv2v import OPV2VReader
from bm2cp.engine.builders import Components, build_components
from bm2cp.engine.evaluate import EvalRequest, evaluate_checkpoint
from bm2cp.eval.scoring import score_frames
from bm2cp.engine.experiment import ExperimentConfig
from bm2cp.engine.inference import run_inference
from bm2cp.engine.trainer import TrainSummary, train
from bm2cp.sim.config import load_sim_config
from bm2cp.sim.runner import RunPlan, run_plan

SIM_SEED = 8
TRAIN_SEED = 0
NUM_FRAMES = 3

#: Ego-frame evaluation range = model grid: 64 x 32 m, 80 x 40 pillars of 0.8 m.
PC_RANGE = [-32.0, -16.0, -3.0, 32.0, 16.0, 1.0]

#: The opv2v-lite world shrunk to a 2 x 2 block town with dense traffic, exactly 2 CAVs, 4 small cameras
#: (200 x 150, focal halved with the width so the ~100 degree field of view of the preset is kept).
_CAMS = [(2.5, 0.0, 1.0, 0.0), (0.0, -0.3, 1.8, -100.0), (0.0, 0.3, 1.8, 100.0), (-2.0, 0.0, 1.5, 180.0)]
SIM_OVERRIDES = [
    "world.blocks_x=2", "world.blocks_y=2", "world.block_size_min=45.0", "world.block_size_max=55.0",
    "traffic.vehicles_per_100m=6.0", "traffic.warmup_steps=10", "lidar.max_range=60.0",
    "agents.min_cavs=2", "agents.max_cavs=2", "frame_stride=3",
    "cameras=[" + ", ".join(f"{{name: camera{i}, width: 200, height: 150, focal: 83.91, x: {x}, y: {y}, z: {z}, "
                            f"yaw: {yaw}}}" for i, (x, y, z, yaw) in enumerate(_CAMS)) + "]",
    "rsu_cameras=[]",
]

#: PointPillars lite parts with thinner layers on the small grid.
SMALL_DETECTOR = {
    "scale": "lite",
    "grid": {"pc_range": PC_RANGE},
    "pillars": {"channels": 16},
    "backbone": {"layers": [1, 1, 1], "filters": [16, 32, 64], "upsample_filters": [16, 16, 16]},
}
#: BM2CP on top: a narrow image encoder, 16 depth bins, LiDAR tokens of 10 x 10 cells.
SMALL_BM2CP = {**SMALL_DETECTOR, "camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 16,
                                            "depth_loss_weight": 1.0},
               "modal": {"token_grid": [4, 8]}}
IMAGE_SIZE = [64, 96]


@pytest.fixture(autouse=True)
def one_thread():
    """One intra-op thread (restored after): on 2 shared cores, small-tensor training is several times faster."""
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def simulate(root: Path, *, seed: int = SIM_SEED, frames: int = NUM_FRAMES) -> Path:
    """One scenario of ``frames`` frames in the ``train`` split of ``root`` (OPV2V layout)."""
    cfg = load_sim_config("opv2v-lite", SIM_OVERRIDES)
    stats = run_plan(cfg=cfg, plan=RunPlan(counts={"train": 1}, frames=frames, seed=seed), out=root, progress=False)
    assert stats["frames"] == frames
    return root


@pytest.fixture(scope="module")
def sim_root(tmp_path_factory) -> Path:
    return simulate(tmp_path_factory.mktemp("sim"))


def experiment(root: Path, out: Path, *, model: str, params: dict, epochs: int, lr: float, seed: int,
               milestones: list[int], sensors: str = "", max_frames: int | None = None) -> ExperimentConfig:
    """Train and validate on the same frames, fixed ego, no augmentation, validation only after the last epoch."""
    data = {
        "name": "overfit",
        "data": {"root": str(root), "train_split": "train", "val_split": "train", "test_split": "train",
                 "augment": None, "image_size": IMAGE_SIZE, "max_frames": max_frames, "num_workers": 0,
                 "cooperative": {"pc_range": PC_RANGE, "random_ego_in_training": False, "sensors": sensors}},
        "model": {"name": model, "params": params},
        "optim": {"lr": lr, "epochs": epochs, "batch_size": NUM_FRAMES, "milestones": milestones},
        "eval": {"iou_thresholds": [0.3, 0.5, 0.7]},
        "run": {"out_dir": str(out), "seed": seed, "device": "cpu", "progress": False, "tensorboard": False,
                "log_interval": 1, "val_interval": epochs, "keep_last": 1},
    }
    return config_from_dict(ExperimentConfig, data, "<overfit test>")


def train_records(run_dir: Path) -> list[dict]:
    lines = (run_dir / "metrics.jsonl").read_text().splitlines()
    return [r for r in map(json.loads, filter(str.strip, lines)) if r["kind"] == "train"]


def scores_of(parts: Components, cfg: ExperimentConfig) -> dict[str, float]:
    """AP / recall of ``parts.model`` as it is now on the validation frames (the trainer's scoring path)."""
    from torch.utils.data import DataLoader

    loader = DataLoader(parts.val_set, batch_size=cfg.optim.batch_size, collate_fn=parts.collate)
    with torch.no_grad():
        frames = run_inference(parts.model, loader, list(range(len(parts.val_set))), device=torch.device("cpu"),
                               progress=False, desc="init")
    return score_frames(frames, cfg.eval).metrics()


# ------------------------------------------------------------------------------------------------ LiDAR
def overfit_lidar(root: Path, run_dir: Path, *, seed: int = TRAIN_SEED) -> tuple[TrainSummary, list[dict]]:
    """F-Cooper trained 90 steps (3 frames per step) on the frames of ``root``."""
    cfg = experiment(root, run_dir, model="fcooper", params=SMALL_DETECTOR, epochs=90, lr=1e-2, seed=seed,
                     milestones=[70])
    summary = train(cfg, run_dir=run_dir)
    return summary, train_records(run_dir)


def test_fcooper_overfits_simulated_frames(sim_root, tmp_path):
    index = OPV2VReader(sim_root).index()
    assert len(index.frames("train")) == NUM_FRAMES

    summary, records = overfit_lidar(sim_root, tmp_path / "run")
    assert summary.state.step == 90 and len(records) == 90
    assert records[-1]["loss"] < 0.1 * records[0]["loss"], (records[0]["loss"], records[-1]["loss"])
    assert summary.last_metrics["ap@0.5"] > 0.9, summary.last_metrics

    # The saved checkpoint, rebuilt from its stored config and scored by the evaluation job (`bm2cp eval`).
    report = evaluate_checkpoint(EvalRequest(path=tmp_path / "run", split="train", out=tmp_path / "eval.yaml"))
    result = report.scores.result
    assert result.num_frames == NUM_FRAMES and result.num_gt >= 15  # a scene worth the name
    assert result.ap[0.5] > 0.9, result.ap
    assert result.ap[0.5] == pytest.approx(summary.last_metrics["ap@0.5"], abs=1e-9)
    assert result.mean_elements is not None and result.mean_elements > 0  # the collaborator's features were sent


# ------------------------------------------------------------------------------------------------ BM2CP
def overfit_bm2cp(root: Path, run_dir: Path, *, sensors: str, seed: int = TRAIN_SEED) -> dict:
    """BM2CP trained 60 steps on 2 frames; returns scores at initialisation and after, losses, camera weights."""
    cfg = experiment(root, run_dir, model="bm2cp", params=SMALL_BM2CP, epochs=60, lr=1e-2, seed=seed,
                     milestones=[1000], sensors=sensors, max_frames=2)
    seen: dict = {}

    def factory(c: ExperimentConfig) -> Components:
        parts = build_components(c)
        seen["parts"] = parts
        seen["camera_init"] = [p.detach().clone() for p in parts.model.camera_encoder.parameters()]
        seen["init"] = scores_of(parts, c)
        return parts

    summary = train(cfg, run_dir=run_dir, factory=factory)
    moved = max(float((p.detach() - q).abs().max())
                for p, q in zip(seen["parts"].model.camera_encoder.parameters(), seen["camera_init"]))
    return {"init": seen["init"], "final": summary.last_metrics, "records": train_records(run_dir),
            "camera_moved": moved, "sample": seen["parts"].train_set[0]}


@pytest.mark.parametrize("sensors", ["", "ego=camera,nearby=camera"], ids=["lidar+camera", "camera-only"])
def test_bm2cp_with_cameras_learns_simulated_frames(sim_root, tmp_path, sensors):
    out = overfit_bm2cp(sim_root, tmp_path / "run", sensors=sensors)
    sample, records, init, final = out["sample"], out["records"], out["init"], out["final"]
    assert all(a.cameras is not None and len(a.cameras) == 4 for a in sample.agents)
    assert all((a.points is None) == bool(sensors) for a in sample.agents)
    assert len(sample.gt_boxes) >= 5

    first, last = records[0], records[-1]
    assert last["loss"] < 0.1 * first["loss"], (first["loss"], last["loss"])
    assert out["camera_moved"] > 1e-3  # the image branch is trained
    if not sensors:
        # Depth classification against the agents' LiDAR (cooperative depth) is learnt.
        assert first["depth"] > 0.5 and last["depth"] < 0.1 * first["depth"], (first["depth"], last["depth"])
        assert final["ap@0.5"] > init["ap@0.5"] + 0.7, (init, final)
    else:
        # Camera only: every detection the trained model gets right comes from the images.
        assert final["recall@0.3"] > init["recall@0.3"] + 0.5, (init, final)
        assert final["ap@0.5"] > init["ap@0.5"] + 0.3, (init, final)
