"""`bm2cp score`'s bootstrap intervals (table and result file) and `bm2cp compare` (paired difference, refusal of
files on other frames, missing or corrupt files)."""

from __future__ import annotations

import copy
import json
import zipfile

import numpy as np
import pytest
import yaml

from bm2cp.cli import main
from bm2cp.eval.bootstrap import ap_difference, ap_intervals
from bm2cp.eval.evaluator import process_frames
from bm2cp.eval.predictions import FramePredictions, save_predictions
from bm2cp.eval.scenes import prediction_units


def make_frames(seed: int = 0, n: int = 9) -> list[FramePredictions]:
    """n frames of n // 3 scenes, 1-4 GT boxes each, detections near most of them plus one false positive."""
    rng = np.random.default_rng(seed)
    frames = []
    for i in range(n):
        m = int(rng.integers(1, 5))
        gt = np.column_stack([rng.uniform(-20, 20, (m, 2)), -np.ones(m), np.tile([4.0, 2.0, 1.5], (m, 1)),
                              rng.uniform(-3, 3, m)])
        pred = gt[: max(m - 1, 1)] + np.column_stack([rng.normal(0, 0.4, (max(m - 1, 1), 2)),
                                                      np.zeros((max(m - 1, 1), 5))])
        pred = np.concatenate([pred, [[30.0, 30.0, -1, 4, 2, 1.5, 0.0]]])
        frames.append(FramePredictions(frame_id=f"test/scene{i // 3}/{i:06d}", pred_boxes=pred,
                                       pred_scores=rng.uniform(0, 1, len(pred)), gt_boxes=gt,
                                       scene=f"scene{i // 3}"))
    return frames


def noisier(frames: list[FramePredictions], seed: int = 1) -> list[FramePredictions]:
    """The same frames and GT with the detections moved further off."""
    rng = np.random.default_rng(seed)
    out = []
    for f in frames:
        g = copy.copy(f)
        g.pred_boxes = f.pred_boxes + np.column_stack([rng.normal(0, 0.6, (len(f.pred_boxes), 2)),
                                                       np.zeros((len(f.pred_boxes), 5))])
        out.append(g)
    return out


def test_score_prints_and_writes_intervals(tmp_path, capsys):
    frames = make_frames()
    save_predictions(tmp_path / "p.npz", frames, metadata={"model": "m"})
    assert main(["score", str(tmp_path / "p.npz"), "--out", str(tmp_path / "s.yaml"), "--bootstrap", "300"]) == 0
    printed = capsys.readouterr().out
    evaluator = process_frames(frames)
    result = evaluator.evaluate()
    expected = ap_intervals(evaluator.matched(), units=prediction_units(frames=frames), replicates=300, seed=0)
    data = yaml.safe_load((tmp_path / "s.yaml").read_text())
    assert list(data).index("ap_interval") == list(data).index("ap") + 1
    box = data["ap_interval"]
    assert box["replicates"] == 300 and box["seed"] == 0 and box["level"] == 0.95
    assert (box["unit"], box["units"], box["unit_source"]) == ("scene", 3, "stored")
    for t in (0.3, 0.5, 0.7):
        key = f"{t:g}"
        assert data["ap"][key] == pytest.approx(result.ap[t])  # unchanged: readers take ap[...] as a number
        assert box["lower"][key] == pytest.approx(expected.lower[t])
        assert box["upper"][key] == pytest.approx(expected.upper[t])
        cell = f"{result.ap[t] * 100:.2f} [{expected.lower[t] * 100:.1f}, {expected.upper[t] * 100:.1f}]"
        assert cell in printed
    assert "percentile bootstrap over 3 scenes (stored with the frames), 300 replicates, seed 0" in printed

    assert main(["score", str(tmp_path / "p.npz"), "--bootstrap", "0", "--out", str(tmp_path / "n.json")]) == 0
    printed = capsys.readouterr().out
    assert "interval" not in printed and "ap_interval" not in json.loads((tmp_path / "n.json").read_text())
    with pytest.raises(SystemExit) as info:
        main(["score", str(tmp_path / "p.npz"), "--bootstrap", "-1"])
    assert info.value.code == 2


def test_score_of_files_without_scenes_says_what_it_resampled(tmp_path, capsys):
    frames = make_frames()
    for f in frames:
        f.scene = None
    save_predictions(tmp_path / "ids.npz", frames)  # evaluator-style ids: scenes read from them
    assert main(["score", str(tmp_path / "ids.npz"), "--bootstrap", "50"]) == 0
    assert "over 3 scenes (read from the frame ids" in capsys.readouterr().out
    for i, f in enumerate(frames):
        f.frame_id = f"frame-{i}"
    save_predictions(tmp_path / "bare.npz", frames)
    assert main(["score", str(tmp_path / "bare.npz"), "--bootstrap", "50", "--out", str(tmp_path / "b.yaml")]) == 0
    assert "over 9 frames: the file stores no scenes" in capsys.readouterr().out
    box = yaml.safe_load((tmp_path / "b.yaml").read_text())["ap_interval"]
    assert (box["unit"], box["units"], box["unit_source"]) == ("frame", 9, "none")


def test_compare_gives_the_paired_difference(tmp_path, capsys):
    a, b = make_frames(), noisier(make_frames())
    save_predictions(tmp_path / "a.npz", a, metadata={"model": "good"})
    save_predictions(tmp_path / "b.npz", b[::-1], metadata={"model": "noisy"})  # any frame order
    assert main(["compare", str(tmp_path / "a.npz"), str(tmp_path / "b.npz"), "--bootstrap", "400",
                 "--out", str(tmp_path / "c.yaml")]) == 0
    printed = capsys.readouterr().out
    ea, eb = process_frames(a), process_frames(b)
    ra, rb = ea.evaluate(), eb.evaluate()
    diff = ap_difference(ea.matched(), eb.matched(), units=prediction_units(frames=a), replicates=400, seed=0)
    data = yaml.safe_load((tmp_path / "c.yaml").read_text())
    assert data["metadata_a"] == {"model": "good"} and data["num_frames"] == 9
    assert "A = " in printed and "(model noisy)" in printed and "each replicate resamples the same scenes" in printed
    for t in (0.3, 0.5, 0.7):
        key = f"{t:g}"
        assert data["ap_a"][key] == pytest.approx(ra.ap[t]) and data["ap_b"][key] == pytest.approx(rb.ap[t])
        assert data["difference"][key] == pytest.approx(ra.ap[t] - rb.ap[t])
        box = data["difference_interval"]
        assert box["lower"][key] == pytest.approx(diff.lower[t]) and box["upper"][key] == pytest.approx(diff.upper[t])
        assert box["share_positive"][key] == pytest.approx(diff.share_positive[t])
        row = (f"{ra.ap[t] * 100:8.2f}  {rb.ap[t] * 100:8.2f}  {(ra.ap[t] - rb.ap[t]) * 100:+.2f} "
               f"[{diff.lower[t] * 100:+.1f}, {diff.upper[t] * 100:+.1f}]")
        assert row in printed, row
    assert data["difference_interval"]["units"] == 3

    assert main(["compare", str(tmp_path / "a.npz"), str(tmp_path / "a.npz"), "--out",
                 str(tmp_path / "same.json")]) == 0
    same = json.loads((tmp_path / "same.json").read_text())
    box = same["difference_interval"]
    assert set(same["difference"].values()) == {0.0} == set(box["lower"].values()) == set(box["upper"].values())
    assert set(box["share_positive"].values()) == {0.0}
    capsys.readouterr()
    assert main(["compare", str(tmp_path / "a.npz"), str(tmp_path / "b.npz"), "--bootstrap", "0"]) == 0
    assert "interval" not in capsys.readouterr().out


def _error(argv: list[str], capsys) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("bm2cp compare: error: "), err
    return err


def test_compare_refuses_other_frames_missing_and_corrupt_files(tmp_path, capsys):
    frames = make_frames()
    a, fewer, moved = tmp_path / "a.npz", tmp_path / "fewer.npz", tmp_path / "moved.npz"
    save_predictions(a, frames)
    save_predictions(fewer, frames[:-1])
    err = _error(["compare", str(a), str(fewer)], capsys)
    assert f"{fewer}: not the same frames as {a}" in err and "'test/scene2/000008'" in err
    err = _error(["compare", str(fewer), str(a)], capsys)
    assert f"{a}: not the same frames as {fewer}" in err

    other = noisier(frames)
    other[4] = copy.copy(other[4])
    other[4].gt_boxes = other[4].gt_boxes + np.array([0.5, 0, 0, 0, 0, 0, 0])
    save_predictions(moved, other)
    assert "GT boxes differ" in _error(["compare", str(a), str(moved)], capsys)

    assert f"{tmp_path / 'nope.npz'}: predictions file not found" in _error(
        ["compare", str(a), str(tmp_path / "nope.npz")], capsys)
    (tmp_path / "bad.npz").write_bytes(b"PK\x03\x04broken")
    assert str(tmp_path / "bad.npz") in _error(["compare", str(tmp_path / "bad.npz"), str(a)], capsys)
    with zipfile.ZipFile(tmp_path / "nokeys.npz", "w") as z:
        z.writestr("x.npy", b"")
    assert "not a predictions file" in _error(["compare", str(a), str(tmp_path / "nokeys.npz")], capsys)
    assert "r.txt" in _error(["compare", str(a), str(a), "--out", str(tmp_path / "r.txt")], capsys)
    assert not (tmp_path / "r.txt").exists()
