"""Agents as processes over ZeroMQ on loopback (runtime/fleet.py, agent_process.py): the packaged BM2CP weights
on a tiny simulated test split, every collaborator in its own process."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from bm2cp.runtime import fleet
from bm2cp.runtime.session import ReplayRequest, replay_checkpoint
from bm2cp.sim.config import load_sim_config
from bm2cp.sim.runner import RunPlan, run_plan

WEIGHTS = Path(__file__).resolve().parents[2] / "bm2cp" / "pretrained" / "lite-bm2cp.safetensors"
#: A 2 x 2 block town, 3 connected vehicles with light LiDARs and two small cameras each.
SIM = [
    "world.blocks_x=2", "world.blocks_y=2", "world.block_size_min=45.0", "world.block_size_max=55.0",
    "traffic.vehicles_per_100m=3.0", "traffic.warmup_steps=10",
    "lidar.channels=16", "lidar.azimuth_resolution=1.0", "lidar.max_range=60.0",
    "sparse_lidar.channels=8", "sparse_lidar.azimuth_resolution=1.0",
    "agents.min_cavs=3", "agents.max_cavs=3", "agents.rsu_prob=0.0",
    "cameras=[{name: camera0, width: 128, height: 96, focal: 53.7, x: 2.5, z: 1.0},"
    " {name: camera3, width: 128, height: 96, focal: 53.7, x: -2.0, z: 1.5, yaw: 180.0}]",
]
FRAMES = 2


@pytest.fixture(scope="module")
def data(tmp_path_factory) -> Path:
    if not WEIGHTS.is_file():
        pytest.skip("packaged weights not present")
    root = tmp_path_factory.mktemp("fleet")
    run_plan(cfg=load_sim_config("opv2v-lite", SIM), plan=RunPlan(counts={"test": 1}, frames=FRAMES, seed=5),
             out=root, progress=False)
    return root


def _replay(data: Path, out: Path, **kw):
    return replay_checkpoint(ReplayRequest(path=WEIGHTS, overrides=[f"data.root={data}", "data.num_workers=0"],
                                           split="test", out=out / "r.yaml", wait_s=8.0, **kw))


def _frames(report) -> list[dict]:
    return [json.loads(line) for line in report.log_path.read_text().splitlines()]


@pytest.mark.timeout(600)
def test_processes_give_the_in_process_replay_and_a_killed_agent_is_counted_missing(data, tmp_path, monkeypatch):
    inline = _replay(data, tmp_path / "inline")
    procs = _replay(data, tmp_path / "procs", agents_as_processes=True, save_predictions=tmp_path / "p.npz")
    a, b = inline.result, procs.result
    assert b["agents_as_processes"] and not a["agents_as_processes"]
    for key in ("ap", "communication"):
        for k, v in a[key].items():
            np.testing.assert_allclose(b[key][k], v, rtol=1e-6, err_msg=f"{key}.{k}")
    assert procs.wire["outcomes"] == inline.wire["outcomes"] == {"delivered": procs.wire["messages"]}
    assert procs.wire["mean_bytes_on_wire"] == inline.wire["mean_bytes_on_wire"] > 0
    assert all(f["collaborators"] == f["collaborators_used"] == 2 for f in _frames(procs))
    assert (tmp_path / "p.npz").is_file()

    # Agent 2's process is killed after the first frame: the ego goes on without it.
    def kill_after_first(k, processes):
        if k == 0:
            processes[2].kill()
            processes[2].join(timeout=10)

    real = fleet.run_fleet
    monkeypatch.setattr(fleet, "run_fleet", lambda *args, **kw: real(*args, on_frame=kill_after_first, **kw))
    report = _replay(data, tmp_path / "killed", agents_as_processes=True)
    logs = _frames(report)
    assert report.wire["frames"] == len(logs) == FRAMES
    assert logs[0]["collaborators_used"] == 2 and logs[0]["missing"] == []
    for f in logs[1:]:
        assert f["collaborators_used"] == 1 and len(f["missing"]) == 1 and f["outcomes"]["missing"] == 1


def test_when2com_cannot_run_as_processes():
    from bm2cp.errors import ConfigError
    from bm2cp.models.zoo import build_model
    from bm2cp.runtime.fleet import run_fleet
    from bm2cp.runtime.fleet_spec import FleetSpec
    from types import SimpleNamespace

    loaded = SimpleNamespace(model=build_model("when2com", {"scale": "lite"}))
    with pytest.raises(ConfigError, match="handshake"):
        run_fleet(FleetSpec(path="x"), loaded, [0])


def test_fleet_spec_round_trips_through_json():
    from bm2cp.runtime.fleet_spec import FleetSpec
    from bm2cp.runtime.replay import ChannelSettings

    spec = FleetSpec(path="r", overrides=["a=1"], codec="int8", channel=ChannelSettings(rate_mbps=27.0, loss=0.1),
                     key=b"k" * 32, wait_s=3.0)
    assert FleetSpec.from_json(spec.to_json()) == spec
    unlimited = FleetSpec(path="r")
    assert FleetSpec.from_json(unlimited.to_json()) == unlimited


def test_a_done_envelope_without_its_counts_is_a_counted_bad_envelope_not_a_key_error():
    """The ego adds up the collaborators' done counts (issue 30): one that lacks them is counted, not raised on."""
    from types import SimpleNamespace

    from bm2cp.runtime.peer import Collected
    from bm2cp.runtime.rounds import Accepted, Sent

    good = {"type": "done", "frame": 0, "round": 2, "from": 1, "messages": 2, "lost": 0, "bytes": 300,
            "elements": 40, "evaluator_bytes": 160, "lost_to": [], "depth_outcomes": {"delivered": 3}}
    bare = {"type": "done", "frame": 0, "round": 2, "from": 2, "depth_outcomes": {"delivered": 5}}
    usable, bad = fleet.usable_dones([good, bare, {**good, "from": 3, "elements": -1}])
    assert usable == [good] and bad == 2
    sample = SimpleNamespace(scenario="s", timestamp=0, agents=[SimpleNamespace(agent_id=i) for i in range(3)])
    log = fleet._log(0, sample, 0.0, 3, {0, 1, 2}, set(), Accepted(), Accepted(),
                     Collected(done={1: good, 2: bare}), usable, Sent(), 1.0, bad)
    assert log.outcomes == {"bad_envelope": 2, "delivered": 3}
    assert log.messages == 2 and log.bytes_on_wire == 300 and log.evaluator_bytes == 160
