"""AP matching and interpolation against a plain-Python reference and hand-computed cases."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from bm2cp.eval.ap import average_precision, greedy_match, voc_ap
from bm2cp.eval.comm_volume import log2_volume
from bm2cp.eval.evaluator import DetectionEvaluator
from bm2cp.geometry.iou import bev_iou


def reference_ap(frames, thr: float, global_sort: bool) -> float:
    """Plain-Python version of the field's evaluation (REFERENCES.md section 3)."""
    flags: list[tuple[float, int]] = []
    num_gt = 0
    for pred, scores, gt in frames:
        num_gt += len(gt)
        iou = bev_iou(pred, gt)
        remaining = list(range(len(gt)))
        for k in sorted(range(len(scores)), key=lambda i: -scores[i]):
            if remaining:
                best = max(remaining, key=lambda j: (iou[k, j], -j))
                if iou[k, best] >= thr:
                    flags.append((scores[k], 1))
                    remaining.remove(best)
                    continue
            flags.append((scores[k], 0))
    if global_sort:
        flags = sorted(flags, key=lambda f: -f[0])
    tp = fp = 0
    rec, prec = [], []
    for _, is_tp in flags:
        tp += is_tp
        fp += 1 - is_tp
        rec.append(tp / num_gt)
        prec.append(tp / (tp + fp))
    mrec = [0.0] + rec + [1.0]
    mpre = [0.0] + prec + [0.0]
    for i in range(len(mpre) - 2, -1, -1):
        mpre[i] = max(mpre[i], mpre[i + 1])
    return sum((mrec[i] - mrec[i - 1]) * mpre[i] for i in range(1, len(mrec)) if mrec[i] != mrec[i - 1])


def car(x, y, yaw=0.0):
    return [x, y, -1.0, 4.0, 2.0, 1.5, yaw]


def run_eval(frames, **kw):
    ev = DetectionEvaluator(**kw)
    for pred, scores, gt in frames:
        ev.process(np.array(pred).reshape(-1, 7), np.array(scores), np.array(gt).reshape(-1, 7))
    return ev.evaluate()


def test_voc_ap_hand_computed():
    # Ranked T, F, T with 4 GT: recall .25 .25 .5, precision 1 .5 2/3 -> .25 * 1 + .25 * 2/3.
    assert math.isclose(voc_ap(np.array([0.25, 0.25, 0.5]), np.array([1.0, 0.5, 2 / 3])), 0.25 + 0.25 * 2 / 3)
    assert voc_ap(np.zeros(0), np.zeros(0)) == 0.0


def test_perfect_all_fp_and_half():
    gt = [car(0, 0), car(10, 0)]
    perfect = run_eval([(gt, [0.9, 0.8], gt)])
    assert all(math.isclose(v, 1.0) for v in perfect.ap.values())
    all_fp = run_eval([([car(30, 0), car(40, 0)], [0.9, 0.8], gt)])
    assert all(v == 0.0 for v in all_fp.ap.values())
    # One TP ranked first, one FP: recall 0.5 reached at precision 1.
    half = run_eval([([car(0, 0), car(40, 0)], [0.9, 0.8], gt)])
    assert all(math.isclose(v, 0.5) for v in half.ap.values())
    # FP ranked first: precision 0.5 at recall 0.5.
    half_late = run_eval([([car(0, 0), car(40, 0)], [0.1, 0.8], gt)])
    assert all(math.isclose(v, 0.25) for v in half_late.ap.values())
    assert half_late.true_positives == {0.3: 1, 0.5: 1, 0.7: 1} and half_late.recall[0.5] == 0.5


def test_threshold_is_inclusive_and_best_remaining_gt():
    ious = np.array([[0.6, 0.8], [0.0, 0.9], [0.5, 0.0]])
    scores = np.array([0.9, 0.8, 0.7])
    # Det 0 takes GT 1 (its best), det 1 then finds GT 1 gone and GT 0 at IoU 0 -> FP; det 2 hits GT 0 at 0.5.
    np.testing.assert_array_equal(greedy_match(ious, scores, 0.5), [True, False, True])
    np.testing.assert_array_equal(greedy_match(ious, scores, 0.85), [False, True, False])
    # A below-threshold best match does not consume the GT box.
    np.testing.assert_array_equal(greedy_match(np.array([[0.4], [0.6]]), np.array([0.9, 0.5]), 0.5), [False, True])
    assert greedy_match(np.zeros((0, 3)), np.zeros(0), 0.5).shape == (0,)
    assert not greedy_match(np.zeros((2, 0)), np.ones(2), 0.5).any()


def test_global_and_per_frame_order_differ_on_crafted_case():
    # Frame 1: a low-score TP; frame 2: a high-score FP. Per-frame order ranks the TP first.
    frames = [([car(0, 0)], [0.1], [car(0, 0)]), ([car(50, 0)], [0.9], [car(10, 0)])]
    glob = run_eval(frames)
    per_frame = run_eval(frames, global_sort=False)
    assert math.isclose(glob.ap[0.5], 0.25) and math.isclose(per_frame.ap[0.5], 0.5)
    assert math.isclose(average_precision(np.array([True, False]), np.array([0.1, 0.9]), 2, global_sort=False), 0.5)


@pytest.mark.parametrize("global_sort", [True, False])
def test_random_frames_against_reference(global_sort):
    rng = np.random.default_rng(21 + global_sort)
    frames = []
    for _ in range(12):
        m = int(rng.integers(0, 7))
        gt = np.array([car(*rng.uniform(-30, 30, 2), rng.uniform(-3, 3)) for _ in range(m)]).reshape(-1, 7)
        hits = gt[rng.uniform(size=m) < 0.7] + np.concatenate(
            [rng.normal(0, 0.6, (1, 2)), np.zeros((1, 4)), rng.normal(0, 0.2, (1, 1))], axis=1)
        extra = np.array([car(*rng.uniform(-30, 30, 2)) for _ in range(int(rng.integers(0, 4)))]).reshape(-1, 7)
        pred = np.concatenate([hits, extra])
        frames.append((pred, rng.uniform(0, 1, len(pred)), gt))
    result = run_eval(frames, global_sort=global_sort)
    for thr in (0.3, 0.5, 0.7):
        assert math.isclose(result.ap[thr], reference_ap(frames, thr, global_sort), abs_tol=1e-12)
    assert result.num_frames == 12
    assert result.num_gt == sum(len(f[2]) for f in frames)
    assert result.num_detections == sum(len(f[1]) for f in frames)


def test_no_gt_no_detections_and_reset():
    ev = DetectionEvaluator(iou_thresholds=(0.5,))
    ev.process(np.array([car(0, 0)]), np.array([0.5]), np.zeros((0, 7)))
    r = ev.evaluate()
    assert math.isnan(r.ap[0.5]) and r.num_gt == 0 and r.num_detections == 1 and r.comm_log2 is None
    ev.reset()
    ev.process(np.zeros((0, 7)), np.zeros(0), np.array([car(0, 0)]))
    r = ev.evaluate()
    assert r.ap[0.5] == 0.0 and r.num_frames == 1 and r.num_gt == 1
    assert DetectionEvaluator().evaluate().num_frames == 0


def test_comm_statistics_and_torch_input():
    ev = DetectionEvaluator()
    gt = torch.tensor([car(0, 0)], dtype=torch.float64)
    ev.process(torch.tensor([car(0.1, 0)]), torch.tensor([0.7]), gt, num_elements=1000, num_bytes=4000)
    ev.process(torch.tensor([car(0.1, 0)]), torch.tensor([0.7]), gt, num_elements=3000, num_bytes=12000)
    ev.process(torch.tensor([car(0.1, 0)]), torch.tensor([0.7]), gt)  # not measured: excluded from the means
    r = ev.evaluate()
    assert r.comm_frames == 2 and r.mean_elements == 2000 and r.mean_bytes == 8000
    assert math.isclose(r.comm_log2, math.log2(2000))
    assert math.isclose(r.ap[0.7], 1.0)


def test_log2_volume_and_bad_arguments():
    assert log2_volume(0) == 0.0 and log2_volume(0.5) == 0.0 and log2_volume(1024) == 10.0
    with pytest.raises(ValueError):
        log2_volume(-1)
    with pytest.raises(ValueError):
        DetectionEvaluator(iou_thresholds=(0.0, 0.5))
    ev = DetectionEvaluator()
    with pytest.raises(ValueError):
        ev.process(np.array([car(0, 0)]), np.array([0.5, 0.4]), np.zeros((0, 7)))
    with pytest.raises(ValueError):
        ev.process(np.array([car(0, 0)]), np.array([0.5]), np.zeros((0, 7)), num_elements=-3)
