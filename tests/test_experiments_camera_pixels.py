"""experiments/camera_pixels.py on tiny simulated dair-lite scenes in both layouts: pixel counts from the OPV2V
layout's depth images, a one-line error for the DAIR layout (no depth images)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from bm2cp.cli import main as bm2cp_main

ROOT = Path(__file__).resolve().parents[1]
_TINY = ["world.blocks_x=2", "world.blocks_y=2", "world.block_size_min=45.0", "world.block_size_max=55.0",
         "traffic.warmup_steps=5", "lidar.channels=16", "lidar.azimuth_resolution=1.5",
         "rsu_lidar.channels=16", "rsu_lidar.azimuth_resolution=1.5"]


def _script():
    spec = importlib.util.spec_from_file_location("camera_pixels", ROOT / "experiments" / "camera_pixels.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_summary_row():
    probe = _script()
    row = probe.summary("x", np.array([10, 64, 300, 1000]), np.array([10.0, 20.0, 30.0, 40.0]))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[0] == "x" and cells[1] == "4" and cells[5] == "1000"
    assert cells[6:8] == ["3", "2"] and cells[8] == "25.0"
    assert probe.summary("none", np.zeros(0), np.zeros(0)).startswith("| none | 0 |")


@pytest.mark.timeout(300)
def test_counts_pixels_in_the_opv2v_layout_and_refuses_the_dair_one(tmp_path, capsys):
    probe = _script()
    for layout in ("opv2v", "dair"):
        args = ["simulate", "--preset", "dair-lite", "--format", layout, "--out", str(tmp_path / layout),
                "--scenarios", "test=1", "--frames", "2", "--seed", "3", "--no-progress", *_TINY]
        assert bm2cp_main(args) == 0
    capsys.readouterr()
    assert probe.main(["lite-bm2cp-dair", f"data.root={tmp_path / 'opv2v'}"]) == 0
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if line.startswith("| camera-seen")]
    assert len(rows) == 2
    seen = sum(int(r.split("|")[2]) for r in rows)
    assert seen > 0  # the tiny world's cars in front of the vehicle's camera
    assert probe.main(["lite-bm2cp-dair", f"data.root={tmp_path / 'dair'}"]) == 2
    err = capsys.readouterr().err
    assert "no depth image" in err and "Traceback" not in err
