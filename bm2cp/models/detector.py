"""``CollaborativeDetector``: one model class, composed of parts, for every fusion strategy.

``share`` chooses what crosses the V2X link (everything else is the same composition of parts):
- ``"none"``: no collaboration; only each sample's ego is encoded and detected (No Fusion).
- ``"points"``: early fusion; collaborators send raw points (cropped to the ego range), the ego voxelises the
  merged cloud once. LiDAR only.
- ``"features"``: intermediate fusion; per-agent encoders + backbone, ``communication`` picks the sent BEV
  cells, the ego warps what it received into its frame and ``fusion`` merges it before the head (through
  ``ego_backbone`` first when one is given: F-Cooper fuses pillar features and runs the backbone after).
  A fusion with ``needs_context`` also gets each agent's type and delay (from the batch) and the
  communication's per-agent weights, as an :class:`~bm2cp.models.parts.AgentContext`.
  A communication that needs confidence maps gets the head's scores on each agent's own map
  (``confidence_input="features"``) or on that map fused with itself alone (``"fused_alone"``: each agent as a
  one-agent sample). The second is what the head is trained on wherever an ego fuses nothing: a learned
  fusion (attention with q/k/v/out projections and a residual) changes even a lone ego's map, so the head's
  scores on the raw map are not calibrated (collaborators' peaks near 0.2 where fused ones reach 0.8).
- ``"boxes"``: late fusion; every agent detects alone, collaborators send boxes, the ego merges by NMS.
  Training is single-agent: each agent's head is supervised with the sample's GT moved into its own frame
  with the clean pose (``samples[b].to_ego_clean``; the shared pose when samples are absent), keeping GT
  whose centre lies in the grid. Objects outside the ego's GT range are therefore never positives.
"""

from __future__ import annotations

from typing import Literal, Sequence, get_args

import torch
from torch import nn

from bm2cp.data.sample import Batch, CameraBatch
from bm2cp.models.agent_gt import agent_frame_gt
from bm2cp.models.comm.exchange import boxes_messages, exchange_points, merge_boxes
from bm2cp.models.backbones.identity import IdentityBackbone
from bm2cp.models.comm.receive import receive_bev
from bm2cp.models.fusion.collab import fused_features
from bm2cp.models.parts import (
    AgentContext,
    AgentFeatures,
    AuxiliaryLoss,
    BEVBackbone,
    CameraEncoder,
    CameraFeatures,
    CollabFusion,
    Communication,
    DetectionHead,
    Detections,
    HeadOutput,
    LidarEncoder,
    LossOutput,
    ModalFusion,
    ModelOutput,
    sample_offsets,
)

ShareLevel = Literal["none", "points", "features", "boxes"]
ConfidenceInput = Literal["features", "fused_alone"]
CONFIDENCE_INPUTS: tuple[str, ...] = get_args(ConfidenceInput)


def select_agents(batch: Batch, index: Sequence[int]) -> Batch:
    """A batch of one agent per sample (``index``: its row for each sample, e.g. the egos)."""
    idx = torch.as_tensor(list(index), dtype=torch.long, device=batch.to_ego.device)
    cams = batch.cameras
    if cams is not None:
        ci = idx.to(cams.images.device)
        cams = CameraBatch(cams.images[ci], cams.intrinsics[ci], cams.cam_to_lidar[ci], cams.valid[ci])
    return Batch(
        record_len=torch.ones(len(index), dtype=batch.record_len.dtype, device=batch.record_len.device),
        to_ego=batch.to_ego[idx],
        points=[batch.points[i] for i in index],
        cameras=cams,
        has_lidar=batch.has_lidar[idx.to(batch.has_lidar.device)],
        has_camera=batch.has_camera[idx.to(batch.has_camera.device)],
        gt_boxes=batch.gt_boxes,
        samples=batch.samples,
        is_infrastructure=batch.is_infrastructure[idx.to(batch.is_infrastructure.device)],
        time_delay=batch.time_delay[idx.to(batch.time_delay.device)],
    )


def select_head(out: HeadOutput, index: Sequence[int]) -> HeadOutput:
    """The maps of some rows of a head output."""
    idx = torch.as_tensor(list(index), dtype=torch.long, device=out.cls_logits.device)
    return HeadOutput(
        cls_logits=out.cls_logits[idx],
        box_reg=out.box_reg[idx],
        dir_logits=None if out.dir_logits is None else out.dir_logits[idx],
        grid=out.grid,
    )


class CollaborativeDetector(nn.Module):
    """Composition of parts (see :mod:`bm2cp.models.parts`); ``forward`` / ``loss`` / ``postprocess``.

    Args:
        lidar_encoder, camera_encoder: either may be None, not both; with both, ``modal_fusion`` is required.
        modal_fusion: merges the two encoders' maps (also allowed with one encoder, e.g. BM2CP missing both).
        backbone: per-agent BEV network; head: detection head on the backbone's output grid.
        share: what crosses the link (module docstring).
        communication, fusion: required for ``share="features"``.
        aux_loss: optional extra loss (e.g. depth supervision).
        ego_backbone: network between what an ego detects on and the head: the fused ego map
            (``share="features"``), the ego's own or merged map (``none``, ``points``) or each agent's map
            (``boxes``); None is the identity. With it, ``backbone`` runs per agent before the link (the
            identity for F-Cooper's fusion of pillar features, which then sends pillar cells).
    """

    def __init__(
        self,
        *,
        lidar_encoder: LidarEncoder | None,
        backbone: BEVBackbone,
        head: DetectionHead,
        share: ShareLevel = "features",
        camera_encoder: CameraEncoder | None = None,
        modal_fusion: ModalFusion | None = None,
        communication: Communication | None = None,
        fusion: CollabFusion | None = None,
        aux_loss: AuxiliaryLoss | None = None,
        confidence_input: ConfidenceInput = "features",
        ego_backbone: BEVBackbone | None = None,
    ) -> None:
        super().__init__()
        if ego_backbone is not None and communication is not None and communication.needs_confidence:
            raise ValueError("a communication that needs the head's confidence cannot precede the ego backbone")
        if (fusion is not None and fusion.needs_context and communication is not None
                and communication.needs_confidence and confidence_input == "fused_alone"):
            raise ValueError("a fusion that needs the agents' context cannot score the fused_alone confidence maps")
        if confidence_input not in CONFIDENCE_INPUTS:
            raise ValueError(f"confidence_input must be one of {CONFIDENCE_INPUTS}, got {confidence_input!r}")
        if lidar_encoder is None and camera_encoder is None:
            raise ValueError("a detector needs a LiDAR or a camera encoder")
        if lidar_encoder is not None and camera_encoder is not None and modal_fusion is None:
            raise ValueError("a detector with both encoders needs a modal fusion")
        if share == "features" and (communication is None or fusion is None):
            raise ValueError("intermediate fusion needs a communication and a collaborative fusion part")
        if share == "points" and (lidar_encoder is None or camera_encoder is not None):
            raise ValueError("early fusion exchanges LiDAR points: it needs a LiDAR encoder and no camera encoder")
        if share not in ("none", "points", "features", "boxes"):
            raise ValueError(f"unknown share level {share!r}")
        self.lidar_encoder = lidar_encoder
        self.camera_encoder = camera_encoder
        self.modal_fusion = modal_fusion
        self.backbone = backbone
        self.ego_backbone = IdentityBackbone(channels=backbone.out_channels) if ego_backbone is None else ego_backbone
        self.communication = communication
        self.fusion = fusion
        self.head = head
        self.aux_loss = aux_loss
        self.share = share
        self.confidence_input = confidence_input

    @property
    def modalities(self) -> str:
        """``lidar``, ``camera`` or ``both``: which sensors the model reads."""
        if self.lidar_encoder is not None and self.camera_encoder is not None:
            return "both"
        return "lidar" if self.lidar_encoder is not None else "camera"

    def encode(
        self, points: Sequence[torch.Tensor | None], batch: Batch | None
    ) -> tuple[AgentFeatures, CameraFeatures | None]:
        """Encoders, modal fusion and backbone for each agent (own frames)."""
        lidar = None if self.lidar_encoder is None else self.lidar_encoder(points)
        camera = None if self.camera_encoder is None or batch is None else self.camera_encoder(batch)
        if self.modal_fusion is not None:
            feats = self.modal_fusion(lidar, camera)
        else:
            feats = lidar if lidar is not None else camera
        return self.backbone(feats), camera

    def forward(self, batch: Batch) -> ModelOutput:
        b = batch.batch_size
        egos = sample_offsets(batch.record_len)
        if self.share == "none":
            feats, cam = self.encode([batch.points[i] for i in egos], select_agents(batch, egos))
            feats = self.ego_backbone(feats)  # what the ego detects on (the identity unless fusing before it)
            return ModelOutput(head=self.head(feats.bev, feats.grid), messages=[[] for _ in range(b)], camera=cam)
        if self.share == "points":
            merged, messages = exchange_points(batch.points, batch.record_len, batch.to_ego, self.lidar_encoder.grid)
            feats, _ = self.encode(merged, None)
            feats = self.ego_backbone(feats)
            return ModelOutput(head=self.head(feats.bev, feats.grid), messages=messages)
        feats, cam = self.encode(batch.points, batch)
        extra = cam.messages if cam is not None and cam.messages else [[] for _ in range(b)]
        if self.share == "boxes":
            feats = self.ego_backbone(feats)  # every agent detects alone, as its own ego
            agent_head = self.head(feats.bev, feats.grid)
            ego_rows = set(egos)
            valid = feats.valid.tolist()
            others = [i for i in range(feats.num_agents) if i not in ego_rows and valid[i]]
            dets: list[Detections | None] = [None] * feats.num_agents
            for i, d in zip(others, self.head.decode(select_head(agent_head, others)) if others else []):
                dets[i] = d
            messages = boxes_messages(dets, batch.record_len, batch.to_ego)
            return ModelOutput(
                head=None, agent_head=agent_head, messages=[e + m for e, m in zip(extra, messages)], camera=cam
            )
        agent_head, confidence = None, None
        if self.communication.needs_confidence:
            agent_head = self.head(self._confidence_maps(feats.bev), feats.grid)
            confidence = agent_head.confidence()
        comm = self.communication(feats, record_len=batch.record_len, to_ego=batch.to_ego, confidence=confidence)
        maps, mask = receive_bev(feats, comm, batch.record_len)
        context = {} if not self.fusion.needs_context else {"context": AgentContext(
            is_infrastructure=batch.is_infrastructure, time_delay=batch.time_delay, agent_weights=comm.agent_weights)}
        ego = self.ego_backbone(fused_features(self.fusion(maps, mask, batch.record_len, **context), feats.grid))
        return ModelOutput(
            head=self.head(ego.bev, ego.grid),
            messages=[e + m for e, m in zip(extra, comm.messages)],
            agent_head=agent_head,
            comm_mask=comm.mask,
            camera=cam,
            importance=comm.importance,
            fused=ego.bev,
        )

    def _confidence_maps(self, bev: torch.Tensor) -> torch.Tensor:
        """The maps the confidence head reads: each agent's own, or fused with itself alone."""
        if self.confidence_input == "features":
            return bev
        a = bev.shape[0]
        alone = torch.ones(a, dtype=torch.long, device=bev.device)
        return self.fusion(bev, bev.new_ones((a, 1) + tuple(bev.shape[2:])), alone)

    def _agent_gt(self, batch: Batch) -> list[torch.Tensor]:
        """Each agent's GT in its own frame (late fusion's single-agent supervision)."""
        return agent_frame_gt(batch, self.head.grid)

    def loss(self, output: ModelOutput, batch: Batch) -> LossOutput:
        if output.head is not None:
            result = self.head.loss(output.head, batch.gt_boxes)
        else:
            result = self.head.loss(output.agent_head, self._agent_gt(batch))
        total, terms = result.total, dict(result.terms)
        if self.aux_loss is not None:
            for name, value in self.aux_loss(output, batch).items():
                total = total + value
                terms[name] = float(value.detach())
        terms["total"] = float(total.detach())
        return LossOutput(total=total, terms=terms)

    @torch.no_grad()
    def postprocess(self, output: ModelOutput, batch: Batch) -> list[Detections]:
        """Final detections of each sample's ego, in its ego frame."""
        if output.head is not None:
            return self.head.decode(output.head)
        egos = sample_offsets(batch.record_len)
        own = self.head.decode(select_head(output.agent_head, egos))
        return [
            merge_boxes(d, msgs, grid=self.head.grid, nms_iou=self.head.nms_iou, max_out=self.head.max_detections)
            for d, msgs in zip(own, output.messages)
        ]
