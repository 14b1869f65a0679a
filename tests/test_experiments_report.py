"""experiments/lite_report.py and comm_sweep.py on hand-written result files: tables, chosen operating point,
missing files, overrides after ``--values``."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import yaml

SCRIPT = Path(__file__).resolve().parents[1] / "experiments" / "lite_report.py"
SWEEP = SCRIPT.with_name("comm_sweep.py")


def _result(path: Path, ap: tuple[float, float, float], log2: float = 0.0, kib: float = 0.0,
            l0: float | None = None, **extra) -> None:
    """A result file; ``l0`` None leaves out the L0 count, as result files written before it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    comm = {"log2_value_elements": log2, "mean_bytes": kib * 1024, **({} if l0 is None else {"log2_l0": l0})}
    data = {"ap": {"0.3": ap[0], "0.5": ap[1], "0.7": ap[2]}, "noise_xy_std": 0.0, "communication": comm, **extra}
    path.write_text(yaml.safe_dump(data))


def _report(root: Path) -> str:
    out = subprocess.run([sys.executable, str(SCRIPT), str(root)], check=True, capture_output=True, text=True)
    return out.stdout


def test_report_rows_chosen_point_and_missing(tmp_path: Path) -> None:
    _result(tmp_path / "no_fusion.yaml", (0.5, 0.4, 0.1))
    _result(tmp_path / "bm2cp.yaml", (0.7, 0.6, 0.3), log2=17.0, kib=512.0, l0=16.0)
    for v, val_ap in (("0.01", 0.50), ("0.05", 0.495), ("0.1", 0.40)):
        _result(tmp_path / f"where2comm_sweep/test-{v}.yaml", (0.6, 0.5, 0.2), log2=20.0, kib=100.0, l0=19.0)
        _result(tmp_path / f"where2comm_sweep/validate-{v}.yaml", (0.6, val_ap, 0.2))
    (tmp_path / "where2comm_sweep/chosen.yaml").write_text(yaml.safe_dump({"value": 0.05}))
    _result(tmp_path / "robust/bm2cp-0.6.yaml", (0.7, 0.55, 0.25), noise_xy_std=0.6,
            pose_errors={"xy_error_before_m": 0.75, "xy_error_after_m": 0.4, "yaw_error_before_deg": 0.5,
                         "yaw_error_after_deg": 0.3})
    _result(tmp_path / "robust/bm2cp-0.yaml", (0.7, 0.59, 0.29))  # the correction with exact poses

    text = _report(tmp_path)
    assert "| AP@0.7 | log2 values | log2 L0 (paper) | KiB / frame |" in text
    assert "| no_fusion | 50.00 | 40.00 | 10.00 | 0.00 | n/a | 0.0 |" in text
    assert "| bm2cp | 70.00 | 60.00 | 30.00 | 17.00 | 16.00 | 512.0 |" in text
    assert "| where2comm, threshold 0.05 (chosen on validation) | 60.00 | 50.00 | 20.00 | 20.00 | 19.00 | 100.0 |" in text
    assert "| 0.05 * | 60.00 | 50.00 | 20.00 | 20.00 | 19.00 | 100.0 | 49.50 |" in text
    assert "| 0.1 | 60.00 | 50.00 | 20.00 | 20.00 | 19.00 | 100.0 | 40.00 |" in text
    assert "| bm2cp-robust (LiDAR-only boxes) | 59.00 / 29.00 |  |  | 55.00 / 25.00 |" in text
    assert "| bm2cp-robust (LiDAR-only boxes) | 0.6 | 0.750 -> 0.400 | 0.500 -> 0.300 |" in text
    assert "Not found:" in text and "attention.yaml" in text


def test_report_dropout_and_ablation_tables(tmp_path: Path) -> None:
    _result(tmp_path / "bm2cp.yaml", (0.7, 0.6, 0.3))
    _result(tmp_path / "bm2cp_dropout.yaml", (0.68, 0.58, 0.28))
    _result(tmp_path / "table2_dropout/ego=camera,nearby=lidar.yaml", (0.4, 0.3, 0.1), log2=13.0, l0=12.0)
    _result(tmp_path / "table3/bm2cp.yaml", (0.6, 0.5, 0.2))
    _result(tmp_path / "table3/bm2cp_modal_none.yaml", (0.55, 0.45, 0.15))

    text = _report(tmp_path)
    dropout = text.split("## Missing sensors, BM2CP trained with sensor drop-out", 1)[1].split("\n## ", 1)[0]
    assert "| both / both | 68.00 | 58.00 | 28.00 |" in dropout
    assert "| camera / lidar | 40.00 | 30.00 | 10.00 | 13.00 | 12.00 |" in dropout
    ablations = text.split("## Ablations (Table 3", 1)[1].split("\n## ", 1)[0]
    rows = [ln for ln in ablations.splitlines() if ln.startswith("| bm2cp")]
    assert rows[0].startswith("| bm2cp: BM2CP") and "| 60.00 | 50.00 | 20.00 |" in rows[0]
    assert rows[1].startswith("| bm2cp_modal_none: 3a: camera and LiDAR cells added | 55.00 | 45.00 | 15.00 |")
    assert "table3/bm2cp_depth_ego.yaml" in text.split("Not found:", 1)[1]


def test_report_without_dropout_or_ablations_leaves_their_tables_out(tmp_path: Path) -> None:
    _result(tmp_path / "bm2cp.yaml", (0.7, 0.6, 0.3))
    text = _report(tmp_path)
    assert "## Missing sensors (BM2CP weights" in text
    assert "drop-out" not in text and "Ablations" not in text


def test_report_without_folder_prints_usage(tmp_path: Path) -> None:
    out = subprocess.run([sys.executable, str(SCRIPT), str(tmp_path / "absent")], capture_output=True, text=True)
    assert out.returncode == 2 and "lite_report.py" in out.stdout


def test_sweep_reuses_results_and_takes_overrides_after_values(tmp_path: Path) -> None:
    out = tmp_path / "sweep"
    for v, val_ap, kib in (("0.01", 0.50, 900.0), ("0.05", 0.492, 300.0), ("0.1", 0.40, 10.0)):
        _result(out / f"validate-{v}.yaml", (0.6, val_ap, 0.2))
        _result(out / f"test-{v}.yaml", (0.6, val_ap + 0.01, 0.2), log2=18.0, kib=kib)
    # Every result file exists, so no evaluation runs; an override swallowed by --values would start one.
    cmd = [sys.executable, str(SWEEP), str(tmp_path / "run"), "--out", str(out), "--values", "0.01", "0.05",
           "0.1", "data.root=/nowhere"]
    text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    assert "| 0.05 * | 60.00 | 50.20 | 20.00 | 18.00 | n/a | 300.0 |" in text
    chosen = yaml.safe_load((out / "chosen.yaml").read_text())
    assert chosen["value"] == 0.05 and chosen["val_ap@0.5"] == 0.492

    bad = subprocess.run([*cmd[:-1], "abc"], capture_output=True, text=True)
    assert bad.returncode == 2 and "'abc' is not a number" in bad.stderr


TRAIN_TIME = SCRIPT.with_name("train_time.py")


def test_train_time_sums_each_process_and_the_report_prints_it(tmp_path: Path) -> None:
    import json

    run = tmp_path / "runs" / "bm2cp"
    run.mkdir(parents=True)
    (run / "config.yaml").write_text("{}")
    # process 1 logs steps 10-30 over 200 s; process 2 resumes at step 20 an hour later and logs to step 40 in 300 s
    stamps = [(1000.0, 10), (1100.0, 20), (1200.0, 30), (4800.0, 20), (5000.0, 40), (5100.0, 40)]
    (run / "metrics.jsonl").write_text("".join(json.dumps({"kind": "train", "step": s, "time": t}) + "\n"
                                               for t, s in stamps) + '{"kind": "tr')  # and a torn last line
    out = tmp_path / "results" / "train_time.yaml"
    subprocess.run([sys.executable, str(TRAIN_TIME), str(tmp_path / "runs"), "--out", str(out)], check=True)
    got = yaml.safe_load(out.read_text())
    assert got["bm2cp"] == {"hours": round(500 / 3600, 3), "processes": 2, "steps": 40, "source": "metrics.jsonl"}

    _result(tmp_path / "results" / "bm2cp.yaml", (0.7, 0.6, 0.3))
    _result(tmp_path / "results" / "late.yaml", (0.6, 0.5, 0.2))
    text = _report(tmp_path / "results")
    assert "| AP@0.7 | log2 values | log2 L0 (paper) | KiB / frame | train h | paper OPV2V |" in text
    assert "| bm2cp | 70.00 | 60.00 | 30.00 | 0.00 | n/a | 0.0 | 0.14 | 11.13 / 83.72 / 63.17 |" in text
    assert "| late | 60.00 | 50.00 | 20.00 | 0.00 | n/a | 0.0 | - |" in text  # no no_fusion run timed


def test_train_time_reads_tensorboard_files_of_runs_without_stamps(tmp_path: Path) -> None:
    from torch.utils.tensorboard import SummaryWriter

    run = tmp_path / "old"
    (run / "tensorboard").mkdir(parents=True)
    (run / "config.yaml").write_text("{}")
    (run / "metrics.jsonl").write_text('{"kind": "train", "step": 10}\n')
    for start in (0.0, 10_000.0):  # two processes, 60 s each
        w = SummaryWriter(str(run / "tensorboard"), filename_suffix=f".{int(start)}")
        for i in range(3):
            w.add_scalar("train/loss", 1.0, 10 * (i + 1), walltime=start + 30 * i)
        w.close()
    out = subprocess.run([sys.executable, str(TRAIN_TIME), str(tmp_path)], check=True, capture_output=True,
                         text=True)
    assert yaml.safe_load(out.stdout)["old"] == {"hours": round(120 / 3600, 3), "processes": 2, "steps": 30,
                                                 "source": "tensorboard"}


def test_train_time_adds_the_tensorboard_files_of_processes_before_the_stamps(tmp_path: Path) -> None:
    import json

    from torch.utils.tensorboard import SummaryWriter

    run = tmp_path / "mixed"
    (run / "tensorboard").mkdir(parents=True)
    (run / "config.yaml").write_text("{}")
    # process 1 (no stamps yet) logs steps 10-340 from t=0 to 600 s; it is killed after its checkpoint at 240.
    # Process 2 resumes at 250 from t=10000 and stamps its records; it writes its own TensorBoard file too.
    lines = [{"kind": "train", "step": s} for s in range(10, 341, 10)]
    lines += [{"kind": "train", "step": s, "time": 10_000.0 + 3 * (s - 250)} for s in range(250, 411, 10)]
    (run / "metrics.jsonl").write_text("".join(json.dumps(r) + "\n" for r in lines))
    for start, steps in ((0.0, range(10, 341, 10)), (10_000.0, range(250, 411, 10))):
        w = SummaryWriter(str(run / "tensorboard"), filename_suffix=f".{int(start)}")
        for i, s in enumerate(steps):
            w.add_scalar("train/loss", 1.0, s, walltime=start + (600.0 / 33 if start == 0 else 3 * 10) * i)
        w.close()
    out = subprocess.run([sys.executable, str(TRAIN_TIME), str(tmp_path)], check=True, capture_output=True,
                         text=True)
    # 600 s of the first process's file + 480 s of the second's stamps; its file is not counted twice
    assert yaml.safe_load(out.stdout)["mixed"] == {"hours": round(1080 / 3600, 3), "processes": 2, "steps": 410,
                                                   "source": "metrics.jsonl+tensorboard"}


def test_sweep_sets_every_repeated_key_to_the_value() -> None:
    import importlib.util

    spec = importlib.util.spec_from_file_location("comm_sweep", SWEEP)
    sweep = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(sweep)
    keys = ["model.params.preference.hybrid_threshold", "model.params.preference.camera_threshold"]
    cmd = sweep.eval_command("bm2cp", Path("runs/bm2cp"), "validate", keys, "0.7", ["data.root=d"], Path("o.yaml"))
    assert cmd == ["bm2cp", "eval", "runs/bm2cp", "--split", "validate", f"{keys[0]}=0.7", f"{keys[1]}=0.7",
                   "data.root=d", "--out", "o.yaml"]


def test_report_shows_bootstrap_intervals_when_a_result_has_them(tmp_path: Path) -> None:
    interval = {"lower": {"0.3": 0.68, "0.5": 0.55, "0.7": 0.25}, "upper": {"0.3": 0.72, "0.5": 0.65, "0.7": 0.35}}
    _result(tmp_path / "bm2cp.yaml", (0.7, 0.6, 0.3), log2=17.0, kib=512.0, l0=16.0, ap_interval=interval)
    _result(tmp_path / "no_fusion.yaml", (0.5, 0.4, 0.1))
    text = _report(tmp_path)
    assert "| bm2cp | 70.00 [68.0, 72.0] | 60.00 [55.0, 65.0] | 30.00 [25.0, 35.0] | 17.00 | 16.00 | 512.0 |" in text
    assert "| no_fusion | 50.00 | 40.00 | 10.00 |" in text
