"""Bootstrap intervals of AP, resampling scenes: the percentile bootstrap (Efron & Tibshirani, *An Introduction to
the Bootstrap*, 1993, ch. 13) over clusters of frames (the units of :mod:`bm2cp.eval.scenes`).

Method. A data set of n units is resampled by drawing n units uniformly with replacement. A replicate's frames
are the drawn units' frames, units in draw order and each unit's frames in their stored order; a unit drawn twice
counts twice. Its AP is computed as :class:`~bm2cp.eval.evaluator.DetectionEvaluator` computes it over that list
of frames: a frame's matching (its TP flags per IoU threshold) does not depend on the other frames, so it is
taken once from the evaluator (:class:`~bm2cp.eval.evaluator.MatchedFrames`); each replicate then concatenates
the drawn frames' flags and scores, ranks them (globally by score, stable, so ties keep the replicate's
concatenation order; or in per-frame order) and takes the VOC all-point AP (:mod:`bm2cp.eval.ap`). The interval
at ``level`` is the ``(1 - level) / 2`` and ``(1 + level) / 2`` percentiles of the replicates' APs (linear
interpolation between order statistics, numpy's default). A replicate without any GT box has no AP: it is left
out of the percentiles and counted.

Paired difference of two sets of detections on the same frames (:func:`paired_replicates`): each replicate draws
the same units for both, so the interval is that of AP(A) - AP(B) over common resamples; the share of replicates
with a positive difference is reported with it (a description of the bootstrap distribution, not a p-value).

Draws: ``numpy.random.default_rng(seed)``, one ``integers(0, n, size=n)`` call per replicate in turn, units
numbered in order of first appearance; so one seed and the same frames give the same draws wherever they are
resampled (``bm2cp eval``, ``bm2cp score``, ``bm2cp compare``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterator

import numpy as np

from bm2cp.eval.ap import precision_recall, score_order, voc_ap
from bm2cp.eval.evaluator import MatchedFrames
from bm2cp.eval.scenes import Units

DEFAULT_REPLICATES = 1000
DEFAULT_SEED = 0
DEFAULT_LEVEL = 0.95
METHOD = "percentile bootstrap (Efron & Tibshirani 1993), units drawn with replacement"


class _Resampler:
    """One set of matched frames, laid out so that a replicate is a gather of contiguous unit segments.

    Frames are regrouped by unit (stable: stored order within a unit); unit u owns detections
    ``start[u] : start[u] + length[u]`` of the flat ``scores`` and of each row of ``tp`` (one row per threshold),
    and ``gt[u]`` GT boxes. ``rank`` is each detection's dense rank by descending score (equal scores, equal
    rank): sorting a replicate by ``rank * length + position`` (all keys distinct) is the evaluator's stable
    descending score order (:func:`~bm2cp.eval.ap.score_order`), with numpy's faster unstable sort.
    """

    def __init__(self, matched: MatchedFrames, units: Units) -> None:
        frames = len(matched.scores)
        if len(units.labels) != frames:
            raise ValueError(f"{len(units.labels)} unit labels for {frames} frames")
        numbers: dict[str, int] = {}
        unit_of = np.array([numbers.setdefault(label, len(numbers)) for label in units.labels], dtype=np.int64)
        self.num_units = len(numbers)
        self.global_sort = matched.global_sort
        self.thresholds = matched.iou_thresholds
        order = np.argsort(unit_of, kind="stable")
        counts = np.array([len(s) for s in matched.scores], dtype=np.int64)
        self.scores = np.concatenate([matched.scores[f] for f in order]) if frames else np.zeros(0)
        self.tp = np.stack([np.concatenate([matched.tp[t][f] for f in order]) if frames else np.zeros(0, bool)
                            for t in self.thresholds]).astype(bool)
        self.length = np.bincount(unit_of, weights=counts, minlength=self.num_units).astype(np.int64)
        self.start = np.cumsum(self.length) - self.length
        self.gt = np.bincount(unit_of, weights=matched.num_gt, minlength=self.num_units).astype(np.int64)
        self.rank = np.unique(-self.scores, return_inverse=True)[1].reshape(-1).astype(np.int64)

    def _ranked(self, idx: np.ndarray) -> np.ndarray:
        """The order of the replicate's detections ``idx`` that :func:`score_order` gives their scores."""
        n = len(idx)
        if n and len(self.rank) * n >= 1 << 62:  # a key could overflow int64 (beyond any real file)
            return score_order(self.scores[idx])
        return np.argsort(self.rank[idx] * n + np.arange(n, dtype=np.int64))

    def draws(self, *, replicates: int, seed: int) -> Iterator[np.ndarray]:
        """``replicates`` draws of ``num_units`` unit numbers with replacement (see the module docstring)."""
        rng = np.random.default_rng(seed)
        for _ in range(replicates):
            yield rng.integers(0, self.num_units, size=self.num_units)

    def ap(self, draw: np.ndarray) -> np.ndarray:
        """(T,) AP per threshold of the frames of units ``draw`` (in that order); NaN without GT."""
        num_gt = int(self.gt[draw].sum())
        if num_gt == 0:
            return np.full(len(self.thresholds), np.nan)
        lengths = self.length[draw]
        ends = np.cumsum(lengths)
        # Detection j of the replicate is detection start[u] + (j - first j of u) of the flat arrays.
        idx = np.repeat(self.start[draw] - (ends - lengths), lengths) + np.arange(int(ends[-1]))
        tp = self.tp[:, idx]
        if self.global_sort:
            tp = tp[:, self._ranked(idx)]
        return np.array([voc_ap(*precision_recall(row, num_gt)) for row in tp])


def _check(*, replicates: int, level: float) -> None:
    if replicates < 1:
        raise ValueError(f"replicates must be >= 1, got {replicates}")
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must be in (0, 1), got {level}")


def ap_replicates(matched: MatchedFrames, *, units: Units, replicates: int = DEFAULT_REPLICATES,
                  seed: int = DEFAULT_SEED) -> np.ndarray:
    """(R, T) AP of each bootstrap replicate (rows) at each of ``matched.iou_thresholds`` (columns); NaN for a
    replicate without GT. ``units.labels`` names each frame's unit, in the frames' order."""
    _check(replicates=replicates, level=DEFAULT_LEVEL)
    resampler = _Resampler(matched, units)
    out = np.full((replicates, len(matched.iou_thresholds)), np.nan)
    if resampler.num_units:
        for r, draw in enumerate(resampler.draws(replicates=replicates, seed=seed)):
            out[r] = resampler.ap(draw)
    return out


def paired_replicates(a: MatchedFrames, b: MatchedFrames, *, units: Units, replicates: int = DEFAULT_REPLICATES,
                      seed: int = DEFAULT_SEED) -> tuple[np.ndarray, np.ndarray]:
    """(R, T) AP of each replicate for ``a`` and for ``b``, both from the same draws of units (each replicate's
    frames are the same for both). ``a`` and ``b`` must be the same frames in the same order (same GT counts),
    matched at the same thresholds with the same ranking; ValueError otherwise."""
    _check(replicates=replicates, level=DEFAULT_LEVEL)
    if a.iou_thresholds != b.iou_thresholds or a.global_sort != b.global_sort:
        raise ValueError("both sets must be matched at the same IoU thresholds with the same ranking")
    if len(a.num_gt) != len(b.num_gt) or not np.array_equal(a.num_gt, b.num_gt):
        raise ValueError("both sets must hold the same frames with the same GT boxes")
    ra, rb = _Resampler(a, units), _Resampler(b, units)
    out_a = np.full((replicates, len(a.iou_thresholds)), np.nan)
    out_b = out_a.copy()
    if ra.num_units:
        for r, draw in enumerate(ra.draws(replicates=replicates, seed=seed)):
            out_a[r], out_b[r] = ra.ap(draw), rb.ap(draw)
    return out_a, out_b


def percentile_interval(values: np.ndarray, *, level: float = DEFAULT_LEVEL) -> tuple[float, float]:
    """The percentile interval at ``level`` of the finite ``values`` (NaN = an undefined replicate, left out);
    (NaN, NaN) when none is finite."""
    v = np.asarray(values, dtype=np.float64)
    v = v[~np.isnan(v)]
    if v.size == 0:
        return float("nan"), float("nan")
    lo, hi = np.percentile(v, [50.0 * (1.0 - level), 50.0 * (1.0 + level)])
    return float(lo), float(hi)


def _clean(value: float) -> float | None:
    return None if math.isnan(value) else float(value)


@dataclass(frozen=True, kw_only=True)
class APIntervals:
    """Bootstrap intervals of AP per IoU threshold.

    Attributes:
        iou_thresholds: the thresholds, as the evaluator's.
        level: the interval's nominal coverage (0.95).
        replicates, seed: the bootstrap's replicates and seed.
        units: what was resampled.
        lower, upper: threshold -> interval bounds, AP in [0, 1] (NaN when no replicate had GT).
        mean: threshold -> mean AP over the replicates with GT.
        undefined: replicates without any GT box (left out; the same for every threshold).
    """

    iou_thresholds: tuple[float, ...]
    level: float
    replicates: int
    seed: int
    units: Units
    lower: dict[float, float]
    upper: dict[float, float]
    mean: dict[float, float]
    undefined: int

    def to_dict(self) -> dict[str, Any]:
        """Plain dict for YAML/JSON: thresholds as strings ("0.5") as in ``ap``, NaN as None."""
        return {"method": METHOD, "level": self.level, "replicates": self.replicates, "seed": self.seed,
                **self.units.to_dict(), "undefined_replicates": self.undefined,
                "lower": {f"{t:g}": _clean(self.lower[t]) for t in self.iou_thresholds},
                "upper": {f"{t:g}": _clean(self.upper[t]) for t in self.iou_thresholds}}


def _mean(values: np.ndarray) -> float:
    v = values[~np.isnan(values)]
    return float(v.mean()) if v.size else float("nan")


def ap_intervals(matched: MatchedFrames, *, units: Units, replicates: int = DEFAULT_REPLICATES,
                 seed: int = DEFAULT_SEED, level: float = DEFAULT_LEVEL) -> APIntervals:
    """Percentile bootstrap intervals of AP over ``units`` (see the module docstring)."""
    _check(replicates=replicates, level=level)
    values = ap_replicates(matched, units=units, replicates=replicates, seed=seed)
    bounds = [percentile_interval(values[:, i], level=level) for i in range(values.shape[1])]
    ts = matched.iou_thresholds
    return APIntervals(iou_thresholds=ts, level=level, replicates=replicates, seed=seed, units=units,
                       lower={t: b[0] for t, b in zip(ts, bounds)}, upper={t: b[1] for t, b in zip(ts, bounds)},
                       mean={t: _mean(values[:, i]) for i, t in enumerate(ts)},
                       undefined=int(np.isnan(values[:, 0]).sum()) if ts else 0)


@dataclass(frozen=True, kw_only=True)
class APDifference:
    """Paired bootstrap of AP(A) - AP(B) per IoU threshold, both on the same resampled units.

    Attributes:
        iou_thresholds, level, replicates, seed, units: as :class:`APIntervals`.
        lower, upper: threshold -> interval bounds of the difference, in AP units (NaN when undefined).
        mean: threshold -> mean difference over the replicates with GT.
        share_positive: threshold -> share of those replicates with AP(A) - AP(B) > 0 (NaN when none).
        undefined: replicates without any GT box (left out).
    """

    iou_thresholds: tuple[float, ...]
    level: float
    replicates: int
    seed: int
    units: Units
    lower: dict[float, float]
    upper: dict[float, float]
    mean: dict[float, float]
    share_positive: dict[float, float]
    undefined: int

    def to_dict(self) -> dict[str, Any]:
        """Plain dict for YAML/JSON: thresholds as strings ("0.5"), NaN as None."""
        return {"method": f"paired {METHOD}, the same units for both", "level": self.level,
                "replicates": self.replicates, "seed": self.seed, **self.units.to_dict(),
                "undefined_replicates": self.undefined,
                "lower": {f"{t:g}": _clean(self.lower[t]) for t in self.iou_thresholds},
                "upper": {f"{t:g}": _clean(self.upper[t]) for t in self.iou_thresholds},
                "share_positive": {f"{t:g}": _clean(self.share_positive[t]) for t in self.iou_thresholds}}


def ap_difference(a: MatchedFrames, b: MatchedFrames, *, units: Units, replicates: int = DEFAULT_REPLICATES,
                  seed: int = DEFAULT_SEED, level: float = DEFAULT_LEVEL) -> APDifference:
    """Paired percentile bootstrap of AP(A) - AP(B) over ``units`` (see :func:`paired_replicates`)."""
    _check(replicates=replicates, level=level)
    va, vb = paired_replicates(a, b, units=units, replicates=replicates, seed=seed)
    diff = va - vb
    ts = a.iou_thresholds
    bounds = [percentile_interval(diff[:, i], level=level) for i in range(len(ts))]
    share = {}
    for i, t in enumerate(ts):
        defined = diff[~np.isnan(diff[:, i]), i]
        share[t] = float((defined > 0).mean()) if defined.size else float("nan")
    return APDifference(iou_thresholds=ts, level=level, replicates=replicates, seed=seed, units=units,
                        lower={t: b[0] for t, b in zip(ts, bounds)}, upper={t: b[1] for t, b in zip(ts, bounds)},
                        mean={t: _mean(diff[:, i]) for i, t in enumerate(ts)}, share_positive=share,
                        undefined=int(np.isnan(diff[:, 0]).sum()) if ts else 0)
