"""`bm2cp simulate` end to end: both layouts pass check-dataset, a rerun resumes, the reader sees the GT."""

import numpy as np
import pytest

from bm2cp.cli import main
from bm2cp.data.check import check_dataset
from bm2cp.data.datasets import open_dataset
from bm2cp.sim.runner import RunPlan, run_plan
from bm2cp.sim.scenario import ScenarioSimulator

_TINY_CLI = ["world.blocks_x=2", "world.blocks_y=2", "world.block_size_min=45.0", "world.block_size_max=55.0",
             "traffic.warmup_steps=5", "lidar.channels=16", "lidar.azimuth_resolution=1.5",
             "rsu_lidar.channels=16", "rsu_lidar.azimuth_resolution=1.5"]


def test_opv2v_run_checks_and_resumes(tmp_path, make_tiny_cfg):
    cfg = make_tiny_cfg()
    out = tmp_path / "opv2v"
    plan = RunPlan(counts={"train": 2, "test": 1}, frames=2, seed=1)
    first = run_plan(cfg=cfg, plan=plan, out=out, workers=1, progress=False)
    assert first == {"done": 3, "skipped": 0, "frames": 6}
    report = check_dataset(out)
    assert report.ok, report.render()
    files = sorted(p for p in out.rglob("*") if p.is_file())
    stamps = {p: p.stat().st_mtime_ns for p in files}
    again = run_plan(cfg=cfg, plan=plan, out=out, workers=1, progress=False)
    assert again == {"done": 0, "skipped": 3, "frames": 0}
    assert {p: p.stat().st_mtime_ns for p in files} == stamps  # nothing rewritten
    # An unfinished scenario (no marker) is regenerated; the finished ones are left alone.
    marker = next((out / ".simulate" / "train").glob("*.done"))
    marker.unlink()
    third = run_plan(cfg=cfg, plan=plan, out=out, workers=1, progress=False)
    assert third["done"] == 1 and third["skipped"] == 2

    reader = open_dataset(out)
    index = reader.index()
    split, scenario = "train", next(iter(index.timestamps["train"]))
    t = index.timestamps[split][scenario][0]
    frame = reader.load(split, scenario, t)
    assert len(frame.agents) >= 2
    for agent in frame.agents.values():
        assert agent.points is not None and len(agent.points) > 500
        assert len(agent.cameras) == 2 and agent.cameras[0].depth is not None
        assert agent.boxes.shape[1] == 7 and len(agent.boxes) == len(agent.box_ids)
    # What the reader gets back is what the simulator produced (poses, camera rig, GT boxes by id).
    spec = next(sp for sp in plan.specs() if sp.split == split and sp.name == scenario)
    sim_frame = next(ScenarioSimulator(cfg=cfg, spec=spec).frames()).frame
    assert sim_frame.timestamp == t and list(sim_frame.agents) == list(frame.agents)
    for aid, agent in frame.agents.items():
        ref = sim_frame.agents[aid]
        np.testing.assert_allclose(agent.lidar_pose, ref.lidar_pose, atol=1e-4)
        for cam, ref_cam in zip(agent.cameras, ref.cameras):
            np.testing.assert_allclose(cam.intrinsic, ref_cam.intrinsic, atol=1e-6)
            np.testing.assert_allclose(cam.cam_to_lidar, ref_cam.cam_to_lidar, atol=1e-4)
            np.testing.assert_allclose(cam.depth, ref_cam.depth, atol=1 / 256)
        got = dict(zip(agent.box_ids.tolist(), agent.boxes))
        for vid, box in zip(ref.box_ids.tolist(), ref.boxes):
            np.testing.assert_allclose(got[vid][:6], box[:6], atol=1e-3)
        np.testing.assert_allclose(agent.points[:, :3], ref.points[:, :3], atol=1e-3)
    # Shards partition the scenarios.
    names = [s.name for s in plan.specs()]
    parts = [s.name for i in range(2) for s in RunPlan(counts=plan.counts, frames=2, seed=1, shard=(i, 2)).specs()]
    assert sorted(parts) == sorted(names)


def test_dair_cli_run_checks(tmp_path):
    out = tmp_path / "dair"
    args = ["simulate", "--preset", "dair-lite", "--out", str(out), "--scenarios", "train=1,validate=1",
            "--frames", "2", "--seed", "3", "--no-progress", *_TINY_CLI,
            "cameras=[{name: front, width: 160, height: 90, focal: 158.3, x: 1.5, z: 1.6}]",
            "rsu_cameras=[{name: front, width: 160, height: 90, focal: 158.3, pitch: 14.0}]"]
    assert main(args) == 0
    report = check_dataset(out)
    assert report.ok, report.render()
    reader = open_dataset(out)
    index = reader.index()
    assert sum(len(v) for s in index.timestamps.values() for v in s.values()) == 4
    split = "train"
    scenario = next(iter(index.timestamps[split]))
    frame = reader.load(split, scenario, index.timestamps[split][scenario][0])
    assert sorted(frame.agents) == [0, 1] and frame.agents[1].is_infrastructure
    assert main(args) == 0  # resume: nothing left to do
    assert check_dataset(out).ok


def test_bad_arguments_are_clear_errors(tmp_path, capsys):
    assert main(["simulate", "--out", str(tmp_path), "--scenarios", "train=x"]) == 2
    assert "--scenarios" in capsys.readouterr().err
    assert main(["simulate", "--out", str(tmp_path), "--preset", "nope"]) == 2
    assert "unknown simulator preset" in capsys.readouterr().err
    assert main(["simulate", "--out", str(tmp_path), "--format", "dair"]) == 2
    assert "one vehicle, one roadside unit" in capsys.readouterr().err
    assert main(["simulate", "--out", str(tmp_path), "lidar.nope=1"]) == 2
    assert "nope" in capsys.readouterr().err


@pytest.mark.parametrize("split", ["validate"])
def test_visualize_writes_pictures(tmp_path, make_tiny_cfg, split):
    out = tmp_path / "ds"
    run_plan(cfg=make_tiny_cfg(), plan=RunPlan(counts={split: 1}, frames=1, seed=2), out=out, progress=False)
    pics = tmp_path / "pics"
    assert main(["visualize", str(out), "--split", split, "--out", str(pics)]) == 0
    names = {p.name for p in pics.iterdir()}
    assert "bev.png" in names and any(n.startswith("cameras_") for n in names)
    assert any(n.startswith("depth_") for n in names)
    from bm2cp.data.io import read_image
    bev = read_image(pics / "bev.png")
    assert bev.shape == (1000, 1000, 3) and (bev.reshape(-1, 3).max(axis=1) > 100).mean() > 0.005
    assert np.asarray(bev).std() > 5


def test_opv2v_workers_write_what_one_process_writes(tmp_path, make_tiny_cfg):
    """Two worker processes (bm2cp.sim.runner._run_workers) write byte for byte the files of one process and
    report the same counts; the data are deterministic per scenario."""
    cfg = make_tiny_cfg()
    plan = RunPlan(counts={"train": 2, "test": 1}, frames=2, seed=4)
    one = run_plan(cfg=cfg, plan=plan, out=tmp_path / "one", workers=1, progress=False)
    two = run_plan(cfg=cfg, plan=plan, out=tmp_path / "two", workers=2, progress=False)
    assert one == two == {"done": 3, "skipped": 0, "frames": 6}

    def files(root):
        return {p.relative_to(root): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}

    a, b = files(tmp_path / "one"), files(tmp_path / "two")
    assert a.keys() == b.keys() and all(a[k] == b[k] for k in a)
