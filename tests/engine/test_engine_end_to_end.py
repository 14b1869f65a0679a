"""The real pipeline through the CLI: an OPV2V folder on disk -> `bm2cp train lite-no_fusion` (one epoch)
-> `bm2cp eval` (with --fusion late, noise, predictions, pictures) -> `bm2cp score` on the predictions ->
`experiments/visibility_recall.py` on them."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from bm2cp.cli import main
from bm2cp.data.opv2v import OPV2VWriter
from bm2cp.data.types import AgentFrame, ScenarioFrame
from bm2cp.geometry.poses import pose_from_xyz_yaw


def _frame(rng, split: str, scenario: str, t: int) -> ScenarioFrame:
    cars = np.array([[12.0 + t, 3.0, -1.0, 4.2, 1.8, 1.5, 0.1], [25.0, -6.0, -1.0, 3.9, 1.7, 1.5, 1.6]])
    agents = {}
    for aid, x in ((0, 0.0), (1, 8.0)):
        pose = pose_from_xyz_yaw(x, 0.0, 1.8, 0.0)
        ground = rng.uniform([-40, -20, -1.75, 0], [40, 20, -1.7, 1], size=(1500, 4))
        on_cars = np.concatenate([rng.uniform(c[:3] - c[3:6] / 2, c[:3] + c[3:6] / 2, size=(150, 3)) for c in cars])
        on_cars[:, 0] -= x  # boxes are given in agent 0's frame; agent 1 sits 8 m ahead
        pts = np.concatenate([ground, np.c_[on_cars, rng.uniform(0, 1, len(on_cars))]]).astype(np.float32)
        boxes = cars.copy()
        boxes[:, 0] -= x
        agents[aid] = AgentFrame(agent_id=aid, lidar_pose=pose, points=pts, cameras=None, boxes=boxes,
                                 box_ids=np.array([10, 11]), box_classes=["Car", "Car"])
    return ScenarioFrame(scenario=scenario, timestamp=t, agents=agents, split=split)


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("opv2v")
    rng = np.random.default_rng(0)
    writer = OPV2VWriter(root, pcd_encoding="binary", intensity_field="intensity")
    for split, n in (("train", 2), ("validate", 1), ("test", 2)):
        for t in range(n):
            writer.write_frame(_frame(rng, split, f"2021_01_01_00_00_0{len(split)}", t))
    return root


def test_train_eval_score_through_the_cli(dataset, tmp_path, capsys):
    run = tmp_path / "run"
    overrides = [f"data.root={dataset}", "optim.epochs=1", "optim.batch_size=2", "run.progress=false",
                 "data.num_workers=0", "run.device=cpu", "run.log_interval=1", "data.augment=null",
                 "model.params.pillars.max_pillars_train=2000", "model.params.pillars.max_pillars_test=2000"]
    assert main(["train", "lite-no_fusion", *overrides, "--out", str(run)]) == 0
    assert (run / "config.yaml").is_file() and (run / "checkpoints" / "best.json").is_file()
    assert list((run / "tensorboard").iterdir())
    stored = yaml.safe_load((run / "config.yaml").read_text())
    assert stored["data"]["root"] == str(dataset) and stored["model"]["name"] == "no_fusion"

    preds = tmp_path / "preds.npz"
    capsys.readouterr()
    assert main(["eval", str(run), "--fusion", "late", "--noise-std", "0.2", "--save-predictions", str(preds),
                 "--viz", "1", "--out", str(tmp_path / "late.json")]) == 0
    printed = capsys.readouterr().out
    assert "AP (%)" in printed and "late" in printed
    result = json.loads((tmp_path / "late.json").read_text())
    assert result["collaboration"] == "no_fusion -> late" and result["split"] == "test"
    assert result["num_frames"] == 2 and result["num_gt"] == 4 and result["noise_xy_std"] == 0.2
    assert result["communication"]["frames"] == 2 and result["communication"]["mean_elements"] is not None
    assert list((tmp_path / "late_viz").glob("*.png"))

    assert main(["score", str(preds), "--out", str(tmp_path / "score.yaml")]) == 0
    score = yaml.safe_load((tmp_path / "score.yaml").read_text())
    assert score["ap"] == result["ap"] and score["num_gt"] == 4

    # Both cars carry points of both agents, which share a heading: every box is "ego and others", yaw 0-30.
    script = Path(__file__).resolve().parents[2] / "experiments" / "visibility_recall.py"
    out = subprocess.run([sys.executable, str(script), str(run), str(preds)], check=True, capture_output=True,
                         text=True).stdout
    assert "| GT boxes | 0 | 4 | 0 | 0 | 4 | 0 | 0 |" in out and "| preds |" in out
    # Camera visibility from the same scenes in another folder (here: the same one), boxes matched by centre.
    again = subprocess.run([sys.executable, str(script), str(run), str(preds), "--depth-root", str(dataset)],
                           check=True, capture_output=True, text=True).stdout
    assert again.splitlines()[2:] == out.splitlines()[2:]
    empty = tmp_path / "empty"
    (empty / "test").mkdir(parents=True)
    other = subprocess.run([sys.executable, str(script), str(run), str(preds), "--depth-root", str(empty)],
                           capture_output=True, text=True)
    assert other.returncode == 2 and "Traceback" not in other.stderr, other.stderr
    bad = subprocess.run([sys.executable, str(script), str(run), str(tmp_path / "late.json")], capture_output=True,
                         text=True)
    assert bad.returncode == 2 and "late.json" in bad.stderr and "Traceback" not in bad.stderr

    # A run folder that already holds checkpoints is not overwritten without --resume.
    code = main(["train", "lite-no_fusion", *overrides, "--out", str(run)])
    assert code == 2 and "--resume" in capsys.readouterr().err
    # --fusion that would need untrained weights is refused with a clear message.
    assert main(["eval", str(run), "--fusion", "attention"]) == 2
    assert "without weights the checkpoint does not have" in capsys.readouterr().err
