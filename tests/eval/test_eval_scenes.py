"""Scenes of frames (stored, read from frame ids, or none), their round trip through predictions files (old files
without scene ids stay readable) and the pairing of two files on the same frames."""

from __future__ import annotations

import zipfile
from types import SimpleNamespace

import numpy as np
import pytest

from bm2cp.errors import DataFormatError
from bm2cp.eval.pairing import pair_predictions
from bm2cp.eval.predictions import FramePredictions, PredictionSet, load_predictions, save_predictions
from bm2cp.eval.scenes import (FROM_FRAME_IDS, NONE, STORED, Units, prediction_units, same_partition,
                               scenario_units, scene_of_frame_id)
from bm2cp.eval.scoring import frame_ids


def _frame(frame_id: str, scene: str | None = None, gt: np.ndarray | None = None) -> FramePredictions:
    gt = np.array([[1.0, 2, -1, 4, 2, 1.5, 0.1]]) if gt is None else gt
    return FramePredictions(frame_id=frame_id, pred_boxes=gt + 0.1, pred_scores=np.full(len(gt), 0.8),
                            gt_boxes=gt, scene=scene)


def test_units_stored_then_frame_ids_then_frames():
    stored = prediction_units(frames=[_frame("a", "s1"), _frame("b", "s1"), _frame("c", "s2")])
    assert (stored.labels, stored.kind, stored.source, stored.count) == (("s1", "s1", "s2"), "scene", STORED, 2)
    parsed = prediction_units(frames=[_frame("test/2021_08_18/000069"), _frame("test/2021_08_18/000071/ego2"),
                                      _frame("test/2021_08_20/000001")])
    assert parsed.labels == ("test/2021_08_18", "test/2021_08_18", "test/2021_08_20")
    assert parsed.source == FROM_FRAME_IDS and "frame ids" in parsed.describe()
    alone = prediction_units(frames=[_frame("test/2021_08_18/000069"), _frame("empty")])
    assert (alone.kind, alone.source, alone.count) == ("frame", NONE, 2) and "independent" in alone.describe()
    partial = prediction_units(frames=[_frame("x", "s1"), _frame("y")])  # some scenes unknown: as if none
    assert partial.source == NONE
    assert prediction_units(frames=[]).count == 0
    assert scenario_units(scenarios=["a", "a", "b"]).to_dict() == {"unit": "scene", "units": 2,
                                                                   "unit_source": STORED}


def test_frame_ids_of_the_evaluator_give_back_their_scene():
    frames = [SimpleNamespace(scenario="2021_08_18_19_48_05", timestamp=69, ego_id=0),
              SimpleNamespace(scenario="2021_08_18_19_48_05", timestamp=69, ego_id=1),
              SimpleNamespace(scenario="dair-000012", timestamp=12, ego_id=0)]
    ids = frame_ids(frames, "test")
    assert ids[1] == "test/2021_08_18_19_48_05/000069/ego1"
    assert [scene_of_frame_id(i) for i in ids] == ["test/2021_08_18_19_48_05"] * 2 + ["test/dair-000012"]
    assert scene_of_frame_id("a/b") is None and scene_of_frame_id("a/b/12") is None


def test_same_partition():
    a = Units(labels=("x", "x", "y"), kind="scene", source=STORED)
    assert same_partition(a, Units(labels=("p", "p", "q"), kind="scene", source=FROM_FRAME_IDS))
    assert not same_partition(a, Units(labels=("p", "q", "q"), kind="scene", source=STORED))
    assert not same_partition(a, Units(labels=("p", "p", "p"), kind="scene", source=STORED))
    assert not same_partition(a, Units(labels=("p", "p"), kind="scene", source=STORED))


def test_scenes_round_trip_and_old_files(tmp_path):
    frames = [_frame("a", "s1"), _frame("b", None), _frame("c", "sc\u00e8ne 2")]
    save_predictions(tmp_path / "p.npz", frames)
    assert [f.scene for f in load_predictions(tmp_path / "p.npz").frames] == ["s1", None, "sc\u00e8ne 2"]
    with pytest.raises(ValueError, match="scene"):
        save_predictions(tmp_path / "bad.npz", [_frame("a", "s\x00")])
    # A file written before scene_ids existed: the member is absent, every scene unknown.
    with zipfile.ZipFile(tmp_path / "p.npz") as src, zipfile.ZipFile(tmp_path / "old.npz", "w") as dst:
        for name in src.namelist():
            if name != "scene_ids.npy":
                dst.writestr(name, src.read(name))
    old = load_predictions(tmp_path / "old.npz")
    assert [f.scene for f in old.frames] == [None, None, None] and [f.frame_id for f in old.frames] == ["a", "b", "c"]
    save_predictions(tmp_path / "e.npz", [])
    assert load_predictions(tmp_path / "e.npz").frames == []


def test_pairing_aligns_and_refuses(tmp_path):
    a = PredictionSet(frames=[_frame("f1", "s1"), _frame("f2", "s1"), _frame("f3", "s2")])
    b = PredictionSet(frames=[_frame("f3", "t2"), _frame("f1", "t1"), _frame("f2", "t1")])
    paired = pair_predictions(a, b, path_a="A.npz", path_b="B.npz")
    assert [f.frame_id for f in paired.b] == ["f1", "f2", "f3"] and paired.units.labels == ("s1", "s1", "s2")
    # The better-documented units win: B's stored scenes over A's frames.
    no_scenes = PredictionSet(frames=[_frame("f1"), _frame("f2"), _frame("f3")])
    assert pair_predictions(no_scenes, b, path_a="A.npz", path_b="B.npz").units.labels == ("t1", "t1", "t2")

    def refused(other: PredictionSet) -> str:
        with pytest.raises(DataFormatError) as info:
            pair_predictions(a, other, path_a="A.npz", path_b="B.npz")
        assert str(info.value).startswith("B.npz: ") and "A.npz" in str(info.value)
        return str(info.value)

    msg = refused(PredictionSet(frames=[_frame("f1", "s1"), _frame("f2", "s1"), _frame("f9", "s2")]))
    assert "not the same frames" in msg and "'f9'" in msg and "'f3'" in msg
    assert "lacks 1" in refused(PredictionSet(frames=[_frame("f1", "s1"), _frame("f2", "s1")]))
    two = np.array([[1.0, 2, -1, 4, 2, 1.5, 0.1], [5.0, 5, -1, 4, 2, 1.5, 0]])
    assert "2 GT boxes" in refused(PredictionSet(frames=[_frame("f1", "s1", two), _frame("f2", "s1"),
                                                         _frame("f3", "s2")]))
    moved = np.array([[1.5, 2, -1, 4, 2, 1.5, 0.1]])
    assert "GT boxes differ" in refused(PredictionSet(frames=[_frame("f1", "s1"), _frame("f2", "s1", moved),
                                                              _frame("f3", "s2")]))
    assert "scenes" in refused(PredictionSet(frames=[_frame("f1", "s1"), _frame("f2", "s2"), _frame("f3", "s2")]))
