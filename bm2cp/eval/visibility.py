"""Who sees each GT box, and recall split by it: where collaboration helps and where a fusion hurts.

A GT box is *seen* by an agent when at least ``min_points`` of its LiDAR points fall inside the box. Ego
points are in the ego frame already; a collaborator's points are moved there with the clean pose
(``sample.to_ego_clean``, the frame the GT is in), so noise settings do not change who sees what. Boxes seen by
the ego and a collaborator are further split by the relative yaw of the two agents (the largest over the
collaborators that see the box). A warp rotates where features lie but not what the channels mean, which
were learned in the sender's frame; a parameter-free fusion such as element-wise max may not reconcile
channels from views about 90 degrees apart, and this split shows whether that costs detections.

Two more splits, not exclusive with the groups: boxes an ego camera sees (:func:`seen_by_camera`, needs the
sample's camera views; with a depth image, occluded boxes do not count) while the ego LiDAR has fewer than
``min_points`` points on them (where only the camera, or a collaborator, can find the box), and the BEV
distance of the box centre from the ego (:data:`DISTANCE_BINS`). The camera split is split again by how much
of the box the camera shows (:func:`visible_pixels`, with depth images only): a box is "seen" from 4 pixels,
and :data:`CAMERA_PIXELS` is about one cell of the lite camera trunk's feature map (stride 8 on the
256 x 144 resize of dair-lite's 480 x 270 images: 15 x 15 written pixels).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from bm2cp.data.camera_visibility import SEEN_PIXELS, seen_by_camera, visible_pixels
from bm2cp.data.sample import CooperativeSample
from bm2cp.geometry.boxes import points_in_boxes
from bm2cp.geometry.iou import bev_iou

GROUPS = ("ego only", "ego and others", "others only", "nobody")
YAW_BINS = ((0.0, 30.0), (30.0, 150.0), (150.0, 180.0))
#: BEV distance bins (m) of the box centre from the ego LiDAR; the last is open.
DISTANCE_BINS = ((0.0, 20.0), (20.0, 35.0), (35.0, float("inf")))
#: Visible pixels (written image) from which a camera-seen box counts as shown well (module docstring).
CAMERA_PIXELS = 256
EXTRA = ("ego camera, few ego points", f"ego camera >= {CAMERA_PIXELS} px, few ego points") + tuple(
    f"{int(lo)}-{int(hi)} m" if hi != float("inf") else f">= {int(lo)} m" for lo, hi in DISTANCE_BINS)


@dataclass(frozen=True)
class BoxVisibility:
    """Per GT box of one sample (M boxes, the sample's order).

    Attributes:
        ego_points: (M,) int, ego LiDAR points inside the box.
        other_points: (M,) int, collaborators' points inside the box (summed over collaborators).
        relative_yaw_deg: (M,) float in [0, 180], the largest ego-collaborator yaw difference among the
            collaborators that see the box; 0 where none does.
        camera_seen: (M,) bool, an ego camera sees the box (False without ego cameras).
        distance: (M,) float, BEV distance (m) of the box centre from the ego LiDAR.
        camera_pixels: (M,) int, the most pixels of the box any ego camera shows (:func:`visible_pixels`);
            None where an ego camera has no depth image (the pixel split is then empty).
    """

    ego_points: np.ndarray
    other_points: np.ndarray
    relative_yaw_deg: np.ndarray
    camera_seen: np.ndarray
    distance: np.ndarray
    camera_pixels: np.ndarray | None = None

    def extra(self, min_points: int = 5) -> np.ndarray:
        """(len(EXTRA), M) bool membership of the :data:`EXTRA` splits."""
        few = self.ego_points < min_points
        shown = np.zeros_like(few) if self.camera_pixels is None else self.camera_pixels >= CAMERA_PIXELS
        rows = [self.camera_seen & few, self.camera_seen & shown & few]
        rows += [(self.distance >= lo) & (self.distance < hi) for lo, hi in DISTANCE_BINS]
        return np.stack(rows) if len(self.distance) else np.zeros((len(EXTRA), 0), dtype=bool)

    def groups(self, min_points: int = 5) -> np.ndarray:
        """(M,) int index into :data:`GROUPS`."""
        ego = self.ego_points >= min_points
        others = self.other_points >= min_points
        return np.where(ego & ~others, 0, np.where(ego & others, 1, np.where(others, 2, 3)))


def box_visibility(sample: CooperativeSample, *, min_points: int = 5) -> BoxVisibility:
    """Count each agent's points in each GT box of ``sample`` (see the module docstring for the frames)."""
    gt = np.asarray(sample.gt_boxes, dtype=np.float64).reshape(-1, 7)
    m = len(gt)
    ego = np.zeros(m, dtype=np.int64)
    others = np.zeros(m, dtype=np.int64)
    yaw = np.zeros(m, dtype=np.float64)
    for j, agent in enumerate(sample.agents):
        pts = agent.points
        if pts is None or len(pts) == 0 or m == 0:
            continue
        xyz = np.asarray(pts, dtype=np.float64)[:, :3]
        if j == 0:
            ego += points_in_boxes(xyz, gt).sum(0)
            continue
        t = np.asarray(sample.to_ego_clean[j], dtype=np.float64)
        count = points_in_boxes(xyz @ t[:3, :3].T + t[:3, 3], gt).sum(0)
        others += count
        dyaw = abs(float(np.degrees(np.arctan2(t[1, 0], t[0, 0]))))
        yaw = np.where(count >= min_points, np.maximum(yaw, dyaw), yaw)
    seen, pixels = ego_camera_visibility(sample)
    return BoxVisibility(ego_points=ego, other_points=others, relative_yaw_deg=yaw, camera_seen=seen,
                         distance=np.hypot(gt[:, 0], gt[:, 1]), camera_pixels=pixels)


def ego_camera_visibility(sample: CooperativeSample) -> tuple[np.ndarray, np.ndarray | None]:
    """(M,) bool: an ego camera sees the GT box (:func:`seen_by_camera`), and (M,) int: the most pixels any ego
    camera shows of it (:func:`visible_pixels`; None where an ego camera has no depth image). Each camera's
    pixels are counted once: with a depth image, seen is ``pixels >= min_pixels``."""
    gt = np.asarray(sample.gt_boxes, dtype=np.float64).reshape(-1, 7)
    m = len(gt)
    seen = np.zeros(m, dtype=bool)
    pixels: np.ndarray | None = np.zeros(m, dtype=np.int64)
    for cam in (sample.agents[0].cameras or []) if m else []:
        if cam.depth is None:
            seen |= seen_by_camera(cam, gt)
            pixels = None
            continue
        count = visible_pixels(cam, gt)
        seen |= count >= SEEN_PIXELS
        if pixels is not None:
            pixels = np.maximum(pixels, count)
    return seen, pixels


def detected(pred_boxes: np.ndarray, pred_scores: np.ndarray, gt_boxes: np.ndarray, *, iou_threshold: float,
             score_threshold: float) -> np.ndarray:
    """(M,) bool: a detection scoring above ``score_threshold`` overlaps the GT box with BEV IoU >= the threshold.

    A recall diagnostic, not AP: a detection may cover several GT boxes (there is no one-to-one matching).
    """
    gt = np.asarray(gt_boxes, dtype=np.float64).reshape(-1, 7)
    keep = np.asarray(pred_scores) > score_threshold
    boxes = np.asarray(pred_boxes, dtype=np.float64).reshape(-1, 7)[keep]
    if len(gt) == 0 or len(boxes) == 0:
        return np.zeros(len(gt), dtype=bool)
    return bev_iou(boxes, gt).max(0) >= iou_threshold


@dataclass
class GroupRecall:
    """Hits and totals per visibility group, and per relative-yaw bin of the ``ego and others`` group."""

    hits: np.ndarray
    totals: np.ndarray
    yaw_hits: np.ndarray
    yaw_totals: np.ndarray
    extra_hits: np.ndarray
    extra_totals: np.ndarray

    @staticmethod
    def empty() -> "GroupRecall":
        g, y, e = len(GROUPS), len(YAW_BINS), len(EXTRA)
        return GroupRecall(*(np.zeros(n, dtype=np.int64) for n in (g, g, y, y, e, e)))

    def add(self, hit: np.ndarray, visibility: BoxVisibility, *, min_points: int = 5) -> None:
        g = visibility.groups(min_points)
        for k in range(len(GROUPS)):
            self.totals[k] += int((g == k).sum())
            self.hits[k] += int((hit & (g == k)).sum())
        both = g == 1
        for k, (lo, hi) in enumerate(YAW_BINS):
            inside = both & (visibility.relative_yaw_deg >= lo)
            inside &= (visibility.relative_yaw_deg < hi) if k < len(YAW_BINS) - 1 else \
                (visibility.relative_yaw_deg <= hi)
            self.yaw_totals[k] += int(inside.sum())
            self.yaw_hits[k] += int((hit & inside).sum())
        extra = visibility.extra(min_points)
        self.extra_totals += extra.sum(axis=1)
        self.extra_hits += (extra & hit).sum(axis=1)

    @staticmethod
    def _rates(hits: np.ndarray, totals: np.ndarray) -> list[float | None]:
        return [None if t == 0 else float(h) / float(t) for h, t in zip(hits, totals)]

    def recall(self) -> list[float | None]:
        return self._rates(self.hits, self.totals)

    def yaw_recall(self) -> list[float | None]:
        return self._rates(self.yaw_hits, self.yaw_totals)

    def extra_recall(self) -> list[float | None]:
        return self._rates(self.extra_hits, self.extra_totals)


def group_recall(frames: Iterable[tuple[np.ndarray, np.ndarray, np.ndarray, BoxVisibility]], *,
                 iou_threshold: float = 0.5, score_threshold: float = 0.2, min_points: int = 5) -> GroupRecall:
    """Accumulate :class:`GroupRecall` over ``(pred_boxes, pred_scores, gt_boxes, visibility)`` per frame."""
    out = GroupRecall.empty()
    for boxes, scores, gt, vis in frames:
        hit = detected(boxes, scores, gt, iou_threshold=iou_threshold, score_threshold=score_threshold)
        out.add(hit, vis, min_points=min_points)
    return out


def table_header() -> str:
    cols = list(GROUPS) + [f"both, yaw {int(lo)}-{int(hi)} deg" for lo, hi in YAW_BINS] + list(EXTRA)
    return "| predictions | " + " | ".join(cols) + " |\n|---|" + "---|" * len(cols)


def table_row(name: str, r: GroupRecall) -> str:
    def cell(v: float | None) -> str:
        return "" if v is None else f"{100 * v:.1f}"

    return f"| {name} | " + " | ".join(cell(v) for v in r.recall() + r.yaw_recall() + r.extra_recall()) + " |"


def totals_row(r: GroupRecall) -> str:
    counts: Sequence[int] = list(r.totals) + list(r.yaw_totals) + list(r.extra_totals)
    return "| GT boxes | " + " | ".join(str(int(c)) for c in counts) + " |"
