"""The benchmarks behind ``make bench`` still run against the current package (a moved function breaks them
silently otherwise): the speed benchmark's voxeliser and fusion-stage comparisons, the loading benchmark on
a freshly simulated scenario, and the training benchmark on DiscoNet (which needs its packaged teacher), each at
its smallest size."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[2] / "benchmarks"


def _load(name: str):
    if str(BENCH) not in sys.path:
        sys.path.insert(0, str(BENCH))  # the benchmarks import their siblings (bench_train, reference_impl)
    spec = importlib.util.spec_from_file_location(name, BENCH / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_bench_speed_runs(capsys):
    speed = _load("bench_speed")
    speed.bench_voxelize(1)
    speed.bench_fusion_stage(1)
    speed.bench_model("no_fusion", 1, 2000)
    out = capsys.readouterr().out
    for row in ("voxelize 120k points", "fusion stage fwd+bwd", "no_fusion train step", "no_fusion latency"):
        assert row in out and "old/new" in out.split(row, 1)[1].splitlines()[0]


@pytest.mark.slow
def test_bench_loading_runs(capsys, monkeypatch):
    loading = _load("bench_loading")
    monkeypatch.setattr(sys, "argv", ["bench_loading.py", "--frames", "2", "--methods", "lite-no_fusion",
                                      "--batches", "1", "--steps", "1"])
    assert loading.main() == 0
    line = [ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("lite-no_fusion")]
    assert len(line) == 1 and "step / load(1 worker)" in line[0]


@pytest.mark.slow
def test_bench_train_runs_disconet_with_the_packaged_teacher(capsys, monkeypatch):
    train = _load("bench_train")
    monkeypatch.setattr(sys, "argv", ["bench_train.py", "--methods", "lite-disconet", "--steps", "1",
                                      "--points", "2000"])
    train.main()
    line = [ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("lite-disconet")]
    assert len(line) == 1 and "steps/s" in line[0]
