"""Bootstrap intervals of AP over scenes against a brute-force reference: on 3 scenes every one of the 3^3 = 27
equally likely ordered scene draws is enumerated and scored by the plain evaluator; each replicate must equal the
evaluator on its own draw, and the replicates' distribution, mean and percentiles must match the enumeration's.
Then the paired difference likewise, and the edge cases (one scene, replicates without GT, no detections)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from bm2cp.eval.bootstrap import ap_difference, ap_intervals, ap_replicates, paired_replicates, percentile_interval
from bm2cp.eval.evaluator import evaluate_frames, process_frames
from bm2cp.eval.predictions import FramePredictions
from bm2cp.eval.scenes import Units

THRESHOLDS = (0.3, 0.5, 0.7)
R = 4000


def _frame(rng: np.random.Generator, frame_id: str, scene: str, *, m: int, tied: bool,
           gt: np.ndarray | None = None) -> FramePredictions:
    """m GT boxes (or ``gt``), each detected with probability 0.75 at a random offset (IoU varies), plus 0-2
    false positives; ``tied`` rounds scores to 0, 0.5 or 1 so that ties across frames and copies occur."""
    if gt is None:
        gt = np.column_stack([rng.uniform(-20, 20, (m, 2)), -np.ones(m), np.tile([4.0, 2.0, 1.5], (m, 1)),
                              rng.uniform(-3, 3, m)])
    found = gt[rng.uniform(size=len(gt)) < 0.75]
    det = found + np.column_stack([rng.normal(0, 0.6, (len(found), 2)), np.zeros((len(found), 5))])
    n_fp = int(rng.integers(0, 3))
    fp = np.column_stack([rng.uniform(30, 40, (n_fp, 2)), -np.ones(n_fp), np.tile([4.0, 2.0, 1.5], (n_fp, 1)),
                          np.zeros(n_fp)])
    boxes = np.concatenate([det, fp]).reshape(-1, 7)
    scores = rng.uniform(size=len(boxes))
    if tied:
        scores = np.round(scores * 2) / 2
    return FramePredictions(frame_id=frame_id, pred_boxes=boxes, pred_scores=scores, gt_boxes=gt, scene=scene)


def _scenes(seed: int, *, tied: bool) -> tuple[list[FramePredictions], list[str], list[list[FramePredictions]]]:
    """5 frames of 3 scenes (2, 1 and 2 frames), stored interleaved; returns the stored frames, their scene
    labels and each scene's frames in stored order (scenes numbered by first appearance, as the bootstrap does)."""
    rng = np.random.default_rng(seed)
    labels = ["s0", "s1", "s0", "s2", "s2"]
    frames = [_frame(rng, f"f{i}", s, m=int(rng.integers(1, 4)), tied=tied) for i, s in enumerate(labels)]
    return frames, labels, _by_scene(frames, labels)


def _by_scene(frames: list[FramePredictions], labels: list[str]) -> list[list[FramePredictions]]:
    """Each scene's frames in stored order, scenes in order of first appearance."""
    return [[f for f, s in zip(frames, labels) if s == u] for u in dict.fromkeys(labels)]


def _units(labels: list[str]) -> Units:
    return Units(labels=tuple(labels), kind="scene", source="stored")


def _exact(scenes: list[list[FramePredictions]], *, global_sort: bool) -> dict[tuple[int, ...], np.ndarray]:
    """Every ordered draw of len(scenes) scenes -> the plain evaluator's AP per threshold on its frames."""
    out = {}
    for draw in itertools.product(range(len(scenes)), repeat=len(scenes)):
        result = evaluate_frames([f for u in draw for f in scenes[u]], iou_thresholds=THRESHOLDS,
                                 global_sort=global_sort)
        out[draw] = np.array([result.ap[t] for t in THRESHOLDS])
    return out


def _draws(n: int, replicates: int, seed: int) -> list[tuple[int, ...]]:
    """The documented draws: default_rng(seed), one integers(0, n, size=n) per replicate."""
    rng = np.random.default_rng(seed)
    return [tuple(int(u) for u in rng.integers(0, n, size=n)) for _ in range(replicates)]


def _quantile(values: np.ndarray, q: float) -> float:
    """The q-quantile of the uniform distribution on ``values`` (inverse of the CDF)."""
    v = np.sort(values)
    return float(v[max(math.ceil(q * len(v)) - 1, 0)])


def _check_distribution(replicates: np.ndarray, exact: np.ndarray) -> None:
    """The bootstrap's values of one threshold vs the 27 equally likely exact ones: every probability mass,
    the mean and the percentiles of levels 0.95 and 0.5, within sampling error of R replicates."""
    exact_keys = np.round(exact, 12)
    keys = np.round(replicates, 12)
    assert set(keys.tolist()) <= set(exact_keys.tolist())
    for v in set(exact_keys.tolist()):
        p = float(np.mean(exact_keys == v))
        assert abs(float(np.mean(keys == v)) - p) <= 5 * math.sqrt(p * (1 - p) / len(keys)) + 1e-12, v
    sd = float(np.std(exact))
    assert abs(replicates.mean() - exact.mean()) <= 5 * sd / math.sqrt(len(replicates)) + 1e-12
    for level in (0.95, 0.5):
        lo, hi = percentile_interval(replicates, level=level)
        for bound, q in ((lo, (1 - level) / 2), (hi, (1 + level) / 2)):
            assert _quantile(exact, q - 0.01) - 1e-12 <= bound <= _quantile(exact, q + 0.01) + 1e-12, (level, q)


@pytest.mark.parametrize("tied", [False, True])
@pytest.mark.parametrize("global_sort", [True, False])
def test_replicates_match_exact_enumeration(tied, global_sort):
    frames, labels, scenes = _scenes(3, tied=tied)
    matched = process_frames(frames, iou_thresholds=THRESHOLDS, global_sort=global_sort).matched()
    values = ap_replicates(matched, units=_units(labels), replicates=R, seed=11)
    exact = _exact(scenes, global_sort=global_sort)
    # Each replicate is the evaluator itself on the frames of its draw (same floats, ties in draw order).
    for r, draw in enumerate(_draws(3, R, 11)):
        np.testing.assert_array_equal(values[r], exact[draw])
    table = np.array(list(exact.values()))
    assert len(np.unique(np.round(table[:, 1], 12))) > 3  # a distribution worth testing
    for i in range(len(THRESHOLDS)):
        _check_distribution(values[:, i], table[:, i])
    intervals = ap_intervals(matched, units=_units(labels), replicates=R, seed=11)
    for i, t in enumerate(THRESHOLDS):
        assert (intervals.lower[t], intervals.upper[t]) == percentile_interval(values[:, i])
        assert intervals.mean[t] == pytest.approx(values[:, i].mean())
    assert intervals.undefined == 0


@pytest.mark.parametrize("tied", [False, True])
def test_paired_difference_matches_exact_enumeration(tied):
    frames_a, labels, scenes_a = _scenes(5, tied=tied)
    rng = np.random.default_rng(99)
    # B: another detector on the same frames (same GT, other detections).
    frames_b = [_frame(rng, f.frame_id, f.scene, m=0, tied=tied, gt=f.gt_boxes) for f in frames_a]
    scenes_b = _by_scene(frames_b, labels)
    ma = process_frames(frames_a, iou_thresholds=THRESHOLDS).matched()
    mb = process_frames(frames_b, iou_thresholds=THRESHOLDS).matched()
    va, vb = paired_replicates(ma, mb, units=_units(labels), replicates=R, seed=2)
    # Each side alone is the unpaired bootstrap with the same seed: the same draws for both.
    np.testing.assert_array_equal(va, ap_replicates(ma, units=_units(labels), replicates=R, seed=2))
    np.testing.assert_array_equal(vb, ap_replicates(mb, units=_units(labels), replicates=R, seed=2))
    exact_a, exact_b = _exact(scenes_a, global_sort=True), _exact(scenes_b, global_sort=True)
    for r, draw in enumerate(_draws(3, R, 2)):
        np.testing.assert_array_equal(va[r] - vb[r], exact_a[draw] - exact_b[draw])
    exact = np.array([exact_a[d] - exact_b[d] for d in exact_a])
    assert np.std(exact[:, 1]) > 0
    diff = ap_difference(ma, mb, units=_units(labels), replicates=R, seed=2)
    for i, t in enumerate(THRESHOLDS):
        _check_distribution(va[:, i] - vb[:, i], exact[:, i])
        p = float(np.mean(exact[:, i] > 0))
        assert abs(diff.share_positive[t] - p) <= 5 * math.sqrt(p * (1 - p) / R) + 1e-12
        assert (diff.lower[t], diff.upper[t]) == percentile_interval(va[:, i] - vb[:, i])
    same = ap_difference(ma, ma, units=_units(labels), replicates=200, seed=2)
    assert all(same.lower[t] == same.upper[t] == 0.0 and same.share_positive[t] == 0.0 for t in THRESHOLDS)


def test_paired_refuses_other_frames():
    frames, labels, _ = _scenes(5, tied=False)
    ma = process_frames(frames, iou_thresholds=THRESHOLDS).matched()
    mb = process_frames(frames[:-1], iou_thresholds=THRESHOLDS).matched()
    with pytest.raises(ValueError, match="same frames"):
        paired_replicates(ma, mb, units=_units(labels), replicates=10)
    mc = process_frames(frames, iou_thresholds=(0.5,)).matched()
    with pytest.raises(ValueError, match="same IoU thresholds"):
        paired_replicates(ma, mc, units=_units(labels), replicates=10)


def test_one_scene_collapses_to_the_point():
    frames, _, _ = _scenes(7, tied=False)
    evaluator = process_frames(frames, iou_thresholds=THRESHOLDS)
    point = evaluator.evaluate()
    intervals = ap_intervals(evaluator.matched(), units=_units(["only"] * len(frames)), replicates=50)
    for t in THRESHOLDS:
        assert intervals.lower[t] == intervals.upper[t] == point.ap[t]
    assert intervals.units.count == 1 and intervals.to_dict()["units"] == 1


def test_replicates_without_gt_are_left_out_and_counted():
    rng = np.random.default_rng(1)
    with_gt = _frame(rng, "a", "s0", m=3, tied=False)
    fp_only = FramePredictions(frame_id="b", pred_boxes=np.array([[35.0, 35, -1, 4, 2, 1.5, 0]]),
                               pred_scores=np.array([0.9]), gt_boxes=np.zeros((0, 7)), scene="s1")
    matched = process_frames([with_gt, fp_only], iou_thresholds=THRESHOLDS).matched()
    intervals = ap_intervals(matched, units=_units(["s0", "s1"]), replicates=2000, seed=4)
    # P(both draws are the GT-less scene) = 1/4.
    assert abs(intervals.undefined - 500) <= 5 * math.sqrt(2000 * 0.25 * 0.75)
    values = ap_replicates(matched, units=_units(["s0", "s1"]), replicates=2000, seed=4)
    assert np.isnan(values[:, 0]).sum() == intervals.undefined
    assert all(math.isfinite(intervals.lower[t]) and math.isfinite(intervals.upper[t]) for t in THRESHOLDS)
    assert intervals.to_dict()["undefined_replicates"] == intervals.undefined

    none = process_frames([fp_only], iou_thresholds=THRESHOLDS).matched()
    empty = ap_intervals(none, units=_units(["s1"]), replicates=20)
    assert empty.undefined == 20 and all(math.isnan(empty.lower[t]) for t in THRESHOLDS)
    assert empty.to_dict()["lower"] == {"0.3": None, "0.5": None, "0.7": None}


def test_no_detections_and_no_frames():
    rng = np.random.default_rng(2)
    frames = [_frame(rng, f"f{i}", f"s{i % 2}", m=2, tied=False) for i in range(4)]
    for f in frames:
        f.pred_boxes, f.pred_scores = np.zeros((0, 7)), np.zeros(0)
    matched = process_frames(frames, iou_thresholds=THRESHOLDS).matched()
    intervals = ap_intervals(matched, units=_units([f.scene for f in frames]), replicates=100)
    assert all(intervals.lower[t] == intervals.upper[t] == 0.0 for t in THRESHOLDS)

    nothing = process_frames([], iou_thresholds=THRESHOLDS).matched()
    out = ap_intervals(nothing, units=_units([]), replicates=10)
    assert out.undefined == 10 and math.isnan(out.upper[0.5])


def test_seeded_and_checked():
    frames, labels, _ = _scenes(3, tied=False)
    matched = process_frames(frames, iou_thresholds=THRESHOLDS).matched()
    a = ap_replicates(matched, units=_units(labels), replicates=300, seed=0)
    np.testing.assert_array_equal(a, ap_replicates(matched, units=_units(labels), replicates=300, seed=0))
    assert not np.array_equal(a, ap_replicates(matched, units=_units(labels), replicates=300, seed=1))
    with pytest.raises(ValueError, match="replicates"):
        ap_intervals(matched, units=_units(labels), replicates=0)
    with pytest.raises(ValueError, match="level"):
        ap_intervals(matched, units=_units(labels), replicates=10, level=1.0)
    with pytest.raises(ValueError, match="unit labels"):
        ap_replicates(matched, units=_units(labels[:-1]), replicates=10)
