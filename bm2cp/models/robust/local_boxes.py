"""Each agent's own boxes, in its own LiDAR frame, with a per-box uncertainty, from the trained detector itself.

Detection: every agent of the batch becomes its own one-agent sample and the whole trained model runs on it
(nothing crosses agents: no messages, no nearby depth); the boxes are decoded from the output the model
detects with (the fused map, or late fusion's per-agent maps). A one-agent sample goes through the trained
collaborative fusion as a sample whose collaborators are all out of range does in training; the head applied
straight to the per-agent backbone maps is not an option, since no loss ever trained it there. With
``sensors="lidar"`` (default, the paper's "single-agent 3D object detection ... with LiDAR voxel features") a
model with a LiDAR encoder sees no camera and takes its missing-camera path (BM2CP: LiDAR and normal voxels pass
the modal fusion by identity); ``sensors="all"`` keeps each agent's own cameras (BM2CP then lifts them with
its own LiDAR depth only). An agent without a sensor the detection uses gets ``None`` (it takes no part in the
pose graph and keeps its shared pose).

Uncertainty (our reading; CoAlign learns a variance head, our models have none): the greedy rotated NMS of the
head's decoding is re-run on its pre-NMS candidates, and each kept box's *cluster* is the candidates it
suppressed plus itself. The variances of ``x``, ``y`` and ``yaw`` are the score-weighted variances of the
cluster about its weighted mean (yaw differences taken modulo a half turn), each raised to a floor
(``floor_xy_std``, ``floor_yaw_std``): a box whose neighbouring anchors agree, or that has none, is trusted
only as far as the floor says. Only the diagonal is kept (the pose graph whitens per component).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from bm2cp.data.sample import Batch
from bm2cp.geometry.boxes import limit_period
from bm2cp.geometry.iou import bev_iou
from bm2cp.geometry.nms import rotated_nms
from bm2cp.models.select import select_agents
from bm2cp.models.robust.pose_graph import AgentBoxes


@dataclass(frozen=True, kw_only=True)
class LocalBoxesConfig:
    """Which local boxes are used for the correction, and the uncertainty floors.

    Attributes:
        sensors: ``"lidar"`` (LiDAR only when the model has a LiDAR encoder) or ``"all"`` (own sensors).
        min_score: boxes scoring below are neither sent nor used (the head's own threshold, 0.2, applies first;
            low-score boxes help: the robust loss and the mutual association absorb the false ones).
        floor_xy_std, floor_yaw_std: smallest std (m, rad) of a box's x / y and yaw.

    ``floor_xy_std`` 0.25 m was chosen with the pose graph's prior on validation frames (see
    :class:`~bm2cp.models.robust.pose_graph.PoseGraphConfig`); ``floor_yaw_std`` (5 deg) was not probed.
    """

    sensors: str = "lidar"
    min_score: float = 0.0
    floor_xy_std: float = 0.25
    floor_yaw_std: float = math.radians(5.0)

    def __post_init__(self) -> None:
        if self.sensors not in ("lidar", "all"):
            raise ValueError(f"local boxes sensors must be 'lidar' or 'all', got {self.sensors!r}")
        if not 0.0 <= self.min_score < 1.0:
            raise ValueError(f"local boxes min_score must be in [0, 1), got {self.min_score}")
        if not (self.floor_xy_std > 0 and self.floor_yaw_std > 0):
            raise ValueError("local boxes uncertainty floors must be > 0")


@dataclass(kw_only=True)
class LocalBoxes:
    """One agent's detections in its own LiDAR frame.

    Attributes:
        boxes: (K, 7) float64 ``(x, y, z, l, w, h, yaw)``, by descending score.
        scores: (K,) float64.
        variances: (K, 3) float64 ``(var_x, var_y, var_yaw)`` (m^2, rad^2), all >= the floors.
        cluster_sizes: (K,) int64 candidates in each box's cluster, the box included.
    """

    boxes: np.ndarray
    scores: np.ndarray
    variances: np.ndarray
    cluster_sizes: np.ndarray

    def __len__(self) -> int:
        return int(self.scores.shape[0])

    def graph_boxes(self) -> AgentBoxes:
        """The pose graph's observations of this agent."""
        return AgentBoxes.from_boxes(self.boxes, self.variances)

    def payload(self) -> torch.Tensor:
        """(K, 6) float32 ``(x, y, yaw, var_x, var_y, var_yaw)``: what the agent sends for the correction."""
        return torch.from_numpy(np.concatenate([self.boxes[:, [0, 1, 6]], self.variances], 1).astype(np.float32))


def nms_clusters(boxes: np.ndarray, scores: np.ndarray, *, iou_threshold: float,
                 max_out: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Greedy rotated NMS and, for every candidate, the kept box that suppressed it.

    Args:
        boxes: (L, 7) candidates; scores: (L,).
    Returns:
        keep (K,) int64 indices of the kept boxes by descending score (as :func:`rotated_nms`), and owner (L,)
        int64 position in ``keep`` of the box that kept (itself) or suppressed each candidate: the first kept box
        in score order, ahead of the candidate, overlapping it above ``iou_threshold``; -1 when none (cut by
        ``max_out``).
    """
    boxes, scores = np.asarray(boxes, np.float64).reshape(-1, 7), np.asarray(scores, np.float64).reshape(-1)
    keep = rotated_nms(boxes, scores, iou_threshold, max_out=max_out)
    owner = np.full(len(scores), -1, np.int64)
    if len(keep) == 0:
        return keep, owner
    rank = np.empty(len(scores), np.int64)
    rank[np.argsort(-scores, kind="stable")] = np.arange(len(scores))
    hit = (bev_iou(boxes[keep], boxes) > iou_threshold) & (rank[keep][:, None] < rank[None, :])
    has = hit.any(axis=0)
    owner[has] = np.argmax(hit[:, has], axis=0)
    owner[keep] = np.arange(len(keep))
    return keep, owner


def cluster_variances(boxes: np.ndarray, scores: np.ndarray, keep: np.ndarray, owner: np.ndarray, *,
                      floor_xy_std: float, floor_yaw_std: float) -> tuple[np.ndarray, np.ndarray]:
    """(K, 3) floored score-weighted variances of x, y, yaw of each kept box's cluster, and (K,) cluster sizes."""
    k = len(keep)
    var = np.zeros((k, 3))
    sizes = np.bincount(owner[owner >= 0], minlength=k).astype(np.int64)
    members = owner >= 0
    if members.any():
        o, w = owner[members], scores[members]
        d = boxes[members][:, [0, 1, 6]] - boxes[keep][o][:, [0, 1, 6]]
        d[:, 2] = limit_period(d[:, 2], period=math.pi)  # half-turn symmetric: a flipped direction bin is no spread
        sw = np.bincount(o, w, k)
        mean = np.stack([np.bincount(o, w * d[:, c], k) for c in range(3)], 1) / sw[:, None]
        var = np.stack([np.bincount(o, w * (d[:, c] - mean[o, c]) ** 2, k) for c in range(3)], 1) / sw[:, None]
    floor = np.array([floor_xy_std ** 2, floor_xy_std ** 2, floor_yaw_std ** 2])
    return np.maximum(var, floor), sizes


def local_detection_batch(model: nn.Module, batch: Batch, *, sensors: str = "lidar") -> tuple[Batch, list[bool]]:
    """Every agent of ``batch`` as its own one-agent sample (cameras removed for ``sensors="lidar"`` when the
    model reads LiDAR), and whether each agent has a sensor the detection uses."""
    single = select_agents(batch, list(range(len(batch.points))))
    has_lidar_encoder = getattr(model, "lidar_encoder", None) is not None
    lidar = [p is not None and bool(h) for p, h in zip(single.points, single.has_lidar.tolist())]
    if sensors == "lidar" and has_lidar_encoder:
        single = dataclasses.replace(single, cameras=None, has_camera=torch.zeros_like(single.has_camera))
        return single, lidar
    camera = single.has_camera.tolist() if getattr(model, "camera_encoder", None) is not None else [False] * len(lidar)
    return single, [(has_lidar_encoder and li) or bool(c) for li, c in zip(lidar, camera)]


@torch.no_grad()
def detect_local(model: nn.Module, batch: Batch, *,
                 config: LocalBoxesConfig = LocalBoxesConfig()) -> list[LocalBoxes | None]:
    """A_tot entries: each agent's boxes in its own frame, ``None`` for an agent without the sensor(s) used.

    ``model`` is a :class:`~bm2cp.models.detector.CollaborativeDetector` whose head has ``decode_candidates``;
    the batch's poses are not read.
    """
    single, usable = local_detection_batch(model, batch, sensors=config.sensors)
    output = model(single)
    head = model.head
    maps = output.head if output.head is not None else output.agent_head  # late fusion: per-agent maps
    x0, y0, _, x1, y1, _ = maps.grid.pc_range
    out: list[LocalBoxes | None] = []
    for ok, (b, s) in zip(usable, head.decode_candidates(maps)):
        if not ok:
            out.append(None)
            continue
        b, s = b.detach().cpu().double().numpy(), s.detach().cpu().double().numpy()
        keep, owner = nms_clusters(b, s, iou_threshold=head.nms_iou, max_out=head.max_detections)
        var, sizes = cluster_variances(b, s, keep, owner, floor_xy_std=config.floor_xy_std,
                                       floor_yaw_std=config.floor_yaw_std)
        kb, ks = b[keep].reshape(-1, 7), s[keep]
        use = (ks >= config.min_score) & (kb[:, 0] >= x0) & (kb[:, 0] < x1) & (kb[:, 1] >= y0) & (kb[:, 1] < y1)
        out.append(LocalBoxes(boxes=kb[use], scores=ks[use], variances=var[use], cluster_sizes=sizes[use]))
    return out
