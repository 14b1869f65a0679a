"""docs/own-method.md as a user runs it: its package (a fusion of its own, plugged into BM2CP and into a LiDAR
method of its own) is written to a folder outside the repository, registered once through the experiment's
``imports:`` and once through a ``bm2cp.methods`` entry point (an installed distribution's metadata on the
path, no pip), and each way trained for one step on tiny simulated data, evaluated, and replayed with every
collaborator in its own process. Every command runs as ``bm2cp`` does, in its own process."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
TUTORIAL = REPO / "docs" / "own-method.md"
#: A 2 x 2 block town with two connected vehicles, light LiDARs and one small camera each.
SIM = [
    "world.blocks_x=2", "world.blocks_y=2", "world.block_size_min=45.0", "world.block_size_max=55.0",
    "traffic.vehicles_per_100m=3.0", "traffic.warmup_steps=10",
    "lidar.channels=16", "lidar.azimuth_resolution=1.0", "lidar.max_range=60.0",
    "sparse_lidar.channels=8", "sparse_lidar.azimuth_resolution=1.0",
    "agents.min_cavs=2", "agents.max_cavs=2", "agents.rsu_prob=0.0",
    "cameras=[{name: camera0, width: 128, height: 96, focal: 53.7, x: 2.5, z: 1.0}]",
]
#: One optimiser step on two frames, one validation; nothing the tutorial's own commands need.
QUICK = ["optim.epochs=1", "data.max_frames=2", "data.num_workers=0", "run.progress=false", "run.tensorboard=false"]


def tutorial_files(folder: Path) -> dict[str, Path]:
    """Write every ``<!-- file: PATH -->`` block of the tutorial under ``folder``; returns them by PATH."""
    blocks = re.findall(r"<!-- file: (\S+) -->\n```\w*\n(.*?)```", TUTORIAL.read_text(), flags=re.S)
    assert {p for p, _ in blocks} >= {"my-fusion/my_fusion/__init__.py", "my-fusion/pyproject.toml",
                                      "bm2cp-gated-mean.yaml", "lidar-gated-mean.yaml"}
    out = {}
    for rel, text in blocks:
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        out[rel] = path
    return out


def entry_point_dist(site: Path, pyproject: Path) -> None:
    """The metadata ``pip install`` would write for the tutorial's package: a dist-info with its entry points."""
    text = pyproject.read_text()
    name = re.search(r'^name = "([^"]+)"', text, flags=re.M).group(1)
    version = re.search(r'^version = "([^"]+)"', text, flags=re.M).group(1)
    section = re.search(r'^\[project\.entry-points\."bm2cp\.methods"\]\n((?:[^\[\n].*\n?)+)', text, flags=re.M).group(1)
    info = site / f"{name.replace('-', '_')}-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
    entries = [line.replace('"', "") for line in section.splitlines() if "=" in line]
    (info / "entry_points.txt").write_text("[bm2cp.methods]\n" + "\n".join(entries) + "\n")


def bm2cp(cwd: Path, *args: str, path: list[Path]) -> subprocess.CompletedProcess:
    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONPATH": os.pathsep.join([str(REPO), *map(str, path)])}
    return subprocess.run([sys.executable, "-m", "bm2cp.cli", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=600)


def ok(result: subprocess.CompletedProcess) -> subprocess.CompletedProcess:
    assert result.returncode == 0, result.stderr[-4000:]
    return result


def train_eval_replay(work: Path, experiment: str, run: str, *extra: str, path: list[Path]) -> dict:
    """Train, evaluate and replay over the runtime with agents as processes; returns the run's stored config."""
    ok(bm2cp(work, "train", experiment, f"data.root={work / 'data'}", *QUICK, *extra, "--out", run, path=path))
    stored = yaml.safe_load((work / run / "config.yaml").read_text())
    ok(bm2cp(work, "eval", run, "--bootstrap", "0", path=path))
    assert "ap" in yaml.safe_load((work / run / "eval" / "test.yaml").read_text())
    ok(bm2cp(work, "replay", run, "--agents-as-processes", "--wait-s", "60", path=path))
    replayed = yaml.safe_load((work / run / "eval" / "test_processes-fp32.yaml").read_text())
    assert replayed["agents_as_processes"] and replayed["wire"]["delivered_fraction"] == 1.0
    frames = [json.loads(line) for line in (work / run / "eval" / "test_processes-fp32.frames.jsonl").open()]
    assert frames and all(f["collaborators"] == f["collaborators_used"] == 1 for f in frames)
    return stored


@pytest.fixture(scope="module")
def tutorial(tmp_path_factory):
    from bm2cp.sim.config import load_sim_config
    from bm2cp.sim.runner import RunPlan, run_plan

    work = tmp_path_factory.mktemp("outside")
    files = tutorial_files(work)
    run_plan(cfg=load_sim_config("opv2v-lite", SIM), plan=RunPlan(counts={"train": 1, "validate": 1, "test": 1},
                                                                  frames=2, seed=5), out=work / "data", progress=False)
    return work, files


@pytest.mark.slow
def test_a_fusion_registered_through_imports_trains_evaluates_and_replays_inside_bm2cp(tutorial):
    work, files = tutorial
    package = files["my-fusion/pyproject.toml"].parent
    stored = train_eval_replay(work, "bm2cp-gated-mean.yaml", "runs/imports", path=[package])
    assert stored["imports"] == ["my_fusion"] and stored["model"]["name"] == "bm2cp"
    assert stored["model"]["params"]["collab"]["strategy"] == "gated_mean"
    # Without the package, the checkpoint names what is missing, in one line (exit 2).
    missing = bm2cp(work, "eval", "runs/imports", "--out", str(work / "never.yaml"), path=[])
    assert missing.returncode == 2 and len(missing.stderr.strip().splitlines()) == 1
    assert "imports[0]: cannot import module 'my_fusion': no module named 'my_fusion'" in missing.stderr


@pytest.mark.slow
def test_a_method_registered_through_an_entry_point_trains_evaluates_and_replays(tutorial):
    work, files = tutorial
    package = files["my-fusion/pyproject.toml"].parent
    site = work / "site"
    entry_point_dist(site, files["my-fusion/pyproject.toml"])
    # Without the entry point (and with imports: emptied) nothing registers the method ...
    unknown = bm2cp(work, "train", "lidar-gated-mean.yaml", "imports=[]", f"data.root={work / 'data'}", *QUICK,
                    "--out", "runs/unknown", path=[package])
    assert unknown.returncode == 2 and "unknown model 'lidar_gated_mean'" in unknown.stderr
    # ... with it, the method is found, and the run's config names the module that registered it.
    stored = train_eval_replay(work, "lidar-gated-mean.yaml", "runs/entry-point", "imports=[]", path=[package, site])
    assert stored["imports"] == ["my_fusion"] and stored["model"]["name"] == "lidar_gated_mean"
