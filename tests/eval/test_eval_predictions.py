"""Predictions files (round trip, bad files), result writer, table and the `bm2cp score` command."""

from __future__ import annotations

import json
import math
import zipfile

import numpy as np
import pytest
import yaml

from bm2cp.cli import main
from bm2cp.errors import DataFormatError
from bm2cp.eval.evaluator import evaluate_frames
from bm2cp.eval.predictions import FramePredictions, load_predictions, save_predictions
from bm2cp.eval.report import format_table, write_result


def make_frames(seed: int = 0, n: int = 6) -> list[FramePredictions]:
    rng = np.random.default_rng(seed)
    frames = []
    for i in range(n):
        m = int(rng.integers(0, 5))
        gt = np.column_stack([rng.uniform(-20, 20, (m, 2)), -np.ones(m), np.tile([4.0, 2.0, 1.5], (m, 1)),
                              rng.uniform(-3, 3, m)])
        pred = gt[: max(m - 1, 0)] + np.concatenate([rng.normal(0, 0.4, (1, 2)), np.zeros((1, 5))], axis=1)
        pred = np.concatenate([pred, [[30.0, 30.0, -1, 4, 2, 1.5, 0.0]]])
        frames.append(FramePredictions(frame_id=f"test/scene/{i:06d}", pred_boxes=pred,
                                       pred_scores=rng.uniform(0, 1, len(pred)), gt_boxes=gt,
                                       num_elements=None if i == 0 else float(100 * i),
                                       num_bytes=None if i == 0 else float(400 * i)))
    return frames


def test_round_trip(tmp_path):
    frames = make_frames()
    frames.append(FramePredictions(frame_id="empty", pred_boxes=np.zeros((0, 7)), pred_scores=np.zeros(0),
                                   gt_boxes=np.zeros((0, 7))))
    path = tmp_path / "pred.npz"
    save_predictions(path, frames, metadata={"model": "bm2cp", "split": "test"})
    loaded = load_predictions(path)
    assert loaded.metadata == {"model": "bm2cp", "split": "test"}
    assert [f.frame_id for f in loaded.frames] == [f.frame_id for f in frames]
    for a, b in zip(frames, loaded.frames):
        np.testing.assert_array_equal(a.pred_boxes.reshape(-1, 7), b.pred_boxes)
        np.testing.assert_array_equal(a.pred_scores, b.pred_scores)
        np.testing.assert_array_equal(a.gt_boxes.reshape(-1, 7), b.gt_boxes)
        assert a.num_elements == b.num_elements and a.num_bytes == b.num_bytes
    assert list(tmp_path.iterdir()) == [path]  # no temporary file left behind
    np.load(path, allow_pickle=False)  # plain arrays only
    assert loaded.frames[-1].pred_boxes.shape == (0, 7) and loaded.frames[-1].num_elements is None


def test_empty_predictions_file(tmp_path):
    save_predictions(tmp_path / "e.npz", [])
    assert load_predictions(tmp_path / "e.npz").frames == []


def _write_npz(path, **arrays):
    with open(path, "wb") as fh:
        np.savez(fh, **arrays)


def test_bad_files_raise_data_format_error(tmp_path):
    good = tmp_path / "good.npz"
    save_predictions(good, make_frames())
    raw = good.read_bytes()
    with np.load(good) as npz:
        arrays = {k: npz[k] for k in npz.files}

    cases = {}
    cases["missing.npz"] = None
    (tmp_path / "garbage.npz").write_bytes(b"this is not a zip file at all")
    cases["garbage.npz"] = "corrupt"
    (tmp_path / "truncated.npz").write_bytes(raw[: len(raw) // 2])
    cases["truncated.npz"] = "corrupt"
    _write_npz(tmp_path / "nokey.npz", **{k: v for k, v in arrays.items() if k != "gt_boxes"})
    cases["nokey.npz"] = "missing keys gt_boxes"
    _write_npz(tmp_path / "pickled.npz", **{**arrays, "frame_ids": np.array([{"a": 1}] * 6, dtype=object)})
    cases["pickled.npz"] = "never unpickles"
    _write_npz(tmp_path / "shape.npz", **{**arrays, "pred_boxes": arrays["pred_boxes"][:, :6]})
    cases["shape.npz"] = "pred_boxes has shape"
    counts = arrays["gt_counts"].copy()
    counts[0] += 1
    _write_npz(tmp_path / "counts.npz", **{**arrays, "gt_counts": counts})
    cases["counts.npz"] = "gt_counts sum"
    bad = arrays["pred_scores"].copy()
    bad[0] = np.nan
    _write_npz(tmp_path / "nan.npz", **{**arrays, "pred_scores": bad})
    cases["nan.npz"] = "NaN"
    _write_npz(tmp_path / "meta.npz", **{**arrays, "metadata": np.array("{not json")})
    cases["meta.npz"] = "metadata"
    _write_npz(tmp_path / "version.npz", **{**arrays, "version": np.array(7)})
    cases["version.npz"] = "unsupported version"
    for name, needle in cases.items():
        with pytest.raises(DataFormatError) as info:
            load_predictions(tmp_path / name)
        assert name in str(info.value)
        assert (needle or "not found") in str(info.value), (name, str(info.value))


def test_write_result_and_table(tmp_path):
    frames = make_frames(1)
    result = evaluate_frames(frames)
    write_result(tmp_path / "r.yaml", result, extra={"predictions": "x.npz"})
    data = yaml.safe_load((tmp_path / "r.yaml").read_text())
    assert data["predictions"] == "x.npz" and data["sort_order"] == "global"
    assert math.isclose(data["ap"]["0.5"], result.ap[0.5])
    assert data["communication"]["mean_elements"] == result.mean_elements == 300.0  # frames 1..5 sent 100..500
    no_gt = evaluate_frames([FramePredictions(frame_id="a", pred_boxes=np.zeros((0, 7)), pred_scores=np.zeros(0),
                                              gt_boxes=np.zeros((0, 7)))])
    write_result(tmp_path / "r.json", no_gt)
    assert json.loads((tmp_path / "r.json").read_text())["ap"]["0.7"] is None
    with pytest.raises(DataFormatError):
        write_result(tmp_path / "r.txt", result)
    table = format_table(result, title="demo")
    assert "demo" in table and f"{result.ap[0.5] * 100:.2f}" in table and "Comm log2(elements)" in table
    assert "n/a" in format_table(no_gt) and "not measured" in format_table(no_gt)


def test_score_command(tmp_path, capsys):
    frames = make_frames(2, n=10)
    path = tmp_path / "pred.npz"
    save_predictions(path, frames, metadata={"model": "m"})
    out = tmp_path / "score.yaml"
    assert main(["score", str(path), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    expected = evaluate_frames(frames)
    data = yaml.safe_load(out.read_text())
    assert data["metadata"] == {"model": "m"} and data["num_frames"] == 10
    for t in (0.3, 0.5, 0.7):
        assert math.isclose(data["ap"][f"{t:g}"], expected.ap[t])
        assert f"{expected.ap[t] * 100:.2f}" in printed

    assert main(["score", str(path), "--iou", "0.5", "--per-frame-order", "--out", str(tmp_path / "s.json")]) == 0
    data = json.loads((tmp_path / "s.json").read_text())
    assert list(data["ap"]) == ["0.5"] and data["sort_order"] == "per_frame"
    assert math.isclose(data["ap"]["0.5"], evaluate_frames(frames, iou_thresholds=(0.5,), global_sort=False).ap[0.5])


def test_score_command_bad_input(tmp_path, capsys):
    (tmp_path / "bad.npz").write_bytes(b"PK\x03\x04broken")
    assert main(["score", str(tmp_path / "bad.npz")]) == 2
    assert "bad.npz" in capsys.readouterr().err
    with pytest.raises(SystemExit) as info:
        main(["score", str(tmp_path / "bad.npz"), "--iou", "1.5"])
    assert info.value.code == 2
    save_predictions(tmp_path / "ok.npz", make_frames())
    assert main(["score", str(tmp_path / "ok.npz"), "--out", str(tmp_path / "r.txt")]) == 2
    assert "r.txt" in capsys.readouterr().err and not (tmp_path / "r.txt").exists()
