"""Speed of the vectorised rotated BEV IoU and rotated NMS against per-pair shapely loops.

Run: ``.venv/bin/python benchmarks/bench_iou_nms.py [--quick] [--repeats 3]``

Scenarios (1,000 x 1,000 boxes, car-sized, random yaw):
- ``scene``: boxes spread over the OPV2V range (281.6 m x 76.8 m): few pairs overlap, as in evaluation.
- ``dense``: boxes in a 20 m x 20 m square: most pairs pass the circle prefilter, the worst case.
The shapely baseline is the obvious per-pair loop (``Polygon(a).intersection(Polygon(b)).area`` / union for
every pair), timed over all 1,000,000 pairs (a few seconds); ``--quick`` times it on a 100 x 100 subset
(10,000 pairs) and EXTRAPOLATES to 1,000,000 pairs, printed as such. A second baseline, shapely with the same
circle prefilter, runs the per-pair loop only on the candidate pairs (timed in full).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from shapely.geometry import Polygon

from bm2cp.geometry.boxes import boxes_to_bev_corners
from bm2cp.geometry.iou import _candidate_pairs, bev_iou
from bm2cp.geometry.nms import rotated_nms


def random_boxes(rng: np.random.Generator, n: int, half_x: float, half_y: float) -> np.ndarray:
    b = np.zeros((n, 7))
    b[:, 0] = rng.uniform(-half_x, half_x, n)
    b[:, 1] = rng.uniform(-half_y, half_y, n)
    b[:, 2] = -1.0
    b[:, 3] = rng.uniform(3.5, 5.0, n)
    b[:, 4] = rng.uniform(1.6, 2.2, n)
    b[:, 5] = 1.5
    b[:, 6] = rng.uniform(-np.pi, np.pi, n)
    return b


def shapely_pair_loop(a: np.ndarray, b: np.ndarray, pairs: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    pa = [Polygon(c) for c in boxes_to_bev_corners(a)]
    pb = [Polygon(c) for c in boxes_to_bev_corners(b)]
    out = np.zeros((len(a), len(b)))
    if pairs is None:
        pairs = np.divmod(np.arange(len(a) * len(b)), len(b))
    for i, j in zip(*pairs):
        inter = pa[i].intersection(pb[j]).area
        union = pa[i].area + pb[j].area - inter
        out[i, j] = inter / union if union > 0 else 0.0
    return out


def best_time(fn, repeats: int) -> tuple[float, object]:
    best, result = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t0)
    return best, result


def bench_iou(name: str, boxes_a: np.ndarray, boxes_b: np.ndarray, *, full_shapely: bool, repeats: int) -> None:
    n, m = len(boxes_a), len(boxes_b)
    t_ours, ours = best_time(lambda: bev_iou(boxes_a, boxes_b), repeats)
    cand = _candidate_pairs(boxes_a, boxes_b)
    print(f"[{name}] {n} x {m} boxes: {len(cand[0])} candidate pairs after the prefilter (circles, extents) "
          f"({100 * len(cand[0]) / (n * m):.2f} %), {int((ours > 0).sum())} overlapping pairs")
    print(f"[{name}]   bev_iou (numpy, vectorised)        {t_ours * 1e3:10.1f} ms   (best of {repeats})")
    if full_shapely:
        t0 = time.perf_counter()
        ref = shapely_pair_loop(boxes_a, boxes_b)
        t_shapely = time.perf_counter() - t0
        label = f"shapely per-pair loop, all {n * m} pairs, MEASURED"
        err = np.abs(ref - ours).max()
    else:
        k = 100
        t0 = time.perf_counter()
        ref = shapely_pair_loop(boxes_a[:k], boxes_b[:k])
        t_sub = time.perf_counter() - t0
        t_shapely = t_sub * (n * m) / (k * k)
        label = f"shapely per-pair loop, EXTRAPOLATED from {k}x{k} = {k * k} pairs ({t_sub * 1e3:.0f} ms)"
        err = np.abs(ref - ours[:k, :k]).max()
    print(f"[{name}]   {label}: {t_shapely * 1e3:10.1f} ms  -> speed-up {t_shapely / t_ours:7.1f}x")
    t0 = time.perf_counter()
    ref_pre = shapely_pair_loop(boxes_a, boxes_b, cand)
    t_pre = time.perf_counter() - t0
    print(f"[{name}]   shapely loop over the same candidate pairs only, MEASURED: {t_pre * 1e3:10.1f} ms"
          f"  -> speed-up {t_pre / t_ours:7.1f}x")
    print(f"[{name}]   max |ours - shapely| = {max(err, np.abs(ref_pre - ours).max()):.2e}")


def shapely_greedy_nms(boxes: np.ndarray, scores: np.ndarray, thr: float) -> list[int]:
    polys = [Polygon(c) for c in boxes_to_bev_corners(boxes)]
    keep: list[int] = []
    for i in np.argsort(-scores, kind="stable"):
        ok = True
        for j in keep:
            inter = polys[i].intersection(polys[j]).area
            union = polys[i].area + polys[j].area - inter
            if union > 0 and inter / union > thr:
                ok = False
                break
        if ok:
            keep.append(int(i))
    return keep


def bench_nms(rng: np.random.Generator, repeats: int) -> None:
    # 2,000 raw detections: 200 objects over the OPV2V range, 10 jittered proposals each, as a head produces.
    objects = random_boxes(rng, 200, 140.8, 38.4)
    boxes = np.repeat(objects, 10, axis=0)
    boxes[:, :2] += rng.normal(0, 0.4, (len(boxes), 2))
    boxes[:, 6] += rng.normal(0, 0.1, len(boxes))
    scores = rng.uniform(0, 1, len(boxes))
    t_ours, keep = best_time(lambda: rotated_nms(boxes, scores, 0.15), repeats)
    t0 = time.perf_counter()
    ref = shapely_greedy_nms(boxes, scores, 0.15)
    t_ref = time.perf_counter() - t0
    same = list(keep) == ref
    print(f"[nms] {len(boxes)} boxes, IoU 0.15: rotated_nms {t_ours * 1e3:8.1f} ms (best of {repeats}), kept {len(keep)}")
    print(f"[nms]   shapely greedy NMS (pairs against kept boxes only), MEASURED: {t_ref * 1e3:8.1f} ms"
          f"  -> speed-up {t_ref / t_ours:6.1f}x; same kept indices: {same}")
    dense = random_boxes(rng, 2000, 15.0, 15.0)
    t_dense, keep_dense = best_time(lambda: rotated_nms(dense, rng.uniform(0, 1, 2000), 0.15), repeats)
    print(f"[nms] 2000 boxes in 30 m x 30 m (dense worst case): rotated_nms {t_dense * 1e3:8.1f} ms, "
          f"kept {len(keep_dense)}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help="time the shapely loop on 100 x 100 pairs and extrapolate (printed as such)")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    bench_iou("scene", random_boxes(rng, 1000, 140.8, 38.4), random_boxes(rng, 1000, 140.8, 38.4),
              full_shapely=not args.quick, repeats=args.repeats)
    bench_iou("dense", random_boxes(rng, 1000, 10.0, 10.0), random_boxes(rng, 1000, 10.0, 10.0),
              full_shapely=not args.quick, repeats=args.repeats)
    bench_nms(rng, args.repeats)


if __name__ == "__main__":
    main()
