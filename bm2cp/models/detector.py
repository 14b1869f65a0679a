"""``CollaborativeDetector``: one model class, composed of parts, for every collaboration strategy.

What crosses the V2X link, and how the ego uses what arrives, is the ``collaboration`` strategy object
(:mod:`bm2cp.models.collaboration`: no fusion, early, late or intermediate feature fusion); everything else is
the same composition of parts. ``forward`` is the strategy's ``transmit`` then ``receive`` on every message
sent; a runtime with a real channel calls the two halves itself.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

import torch
from torch import nn

from bm2cp.data.sample import Batch
from bm2cp.models.agent_gt import agent_frame_gt
from bm2cp.models.backbones.identity import IdentityBackbone
from bm2cp.models.collaboration import Collaboration, Transmission
from bm2cp.models.comm.exchange import merge_boxes
from bm2cp.models.comm.message import Message
from bm2cp.models.parts import (
    AgentFeatures,
    AuxiliaryLoss,
    BEVBackbone,
    CameraEncoder,
    CameraFeatures,
    DetectionHead,
    Detections,
    LidarEncoder,
    LossOutput,
    ModalFusion,
    ModelOutput,
    sample_offsets,
)
from bm2cp.models.select import select_head


class CollaborativeDetector(nn.Module):
    """Composition of parts (see :mod:`bm2cp.models.parts`); ``forward`` / ``loss`` / ``postprocess``.

    Args:
        lidar_encoder, camera_encoder: either may be None, not both; with both, ``modal_fusion`` is required.
        modal_fusion: merges the two encoders' maps (also allowed with one encoder, e.g. BM2CP missing both).
        backbone: per-agent BEV network; head: detection head on the backbone's output grid.
        collaboration: the strategy (its learned parts become this module's ``communication`` / ``fusion``).
        aux_loss: optional extra loss (e.g. depth supervision).
        ego_backbone: network between what an ego detects on and the head: the fused ego map (feature
            fusion), the ego's own or merged map (no / early fusion) or each agent's map (late); None is the
            identity. With it, ``backbone`` runs per agent before the link (the identity for F-Cooper's fusion
            of pillar features, which then sends pillar cells).
    """

    def __init__(
        self,
        *,
        lidar_encoder: LidarEncoder | None,
        backbone: BEVBackbone,
        head: DetectionHead,
        collaboration: Collaboration,
        camera_encoder: CameraEncoder | None = None,
        modal_fusion: ModalFusion | None = None,
        aux_loss: AuxiliaryLoss | None = None,
        ego_backbone: BEVBackbone | None = None,
    ) -> None:
        super().__init__()
        if lidar_encoder is None and camera_encoder is None:
            raise ValueError("a detector needs a LiDAR or a camera encoder")
        if lidar_encoder is not None and camera_encoder is not None and modal_fusion is None:
            raise ValueError("a detector with both encoders needs a modal fusion")
        self.lidar_encoder = lidar_encoder
        self.camera_encoder = camera_encoder
        self.modal_fusion = modal_fusion
        self.backbone = backbone
        self.has_ego_backbone = ego_backbone is not None
        self.ego_backbone = IdentityBackbone(channels=backbone.out_channels) if ego_backbone is None else ego_backbone
        self.head = head
        self.aux_loss = aux_loss
        self.communication: nn.Module | None = None
        self.fusion: nn.Module | None = None
        self.set_collaboration(collaboration)

    def set_collaboration(self, collaboration: Collaboration) -> None:
        """Collaborate with ``collaboration`` from now on (its parts replace those of the same name)."""
        collaboration.check(self)
        for name, part in collaboration.parts().items():
            setattr(self, name, part)
        self.collaboration = collaboration

    @property
    def modalities(self) -> str:
        """``lidar``, ``camera`` or ``both``: which sensors the model reads."""
        if self.lidar_encoder is not None and self.camera_encoder is not None:
            return "both"
        return "lidar" if self.lidar_encoder is not None else "camera"

    def encode(
        self, points: Sequence[torch.Tensor | None], batch: Batch | None, *,
        received_depth: list[list[Message]] | None = None, backbone: bool = True,
    ) -> tuple[AgentFeatures, CameraFeatures | None]:
        """Encoders, modal fusion and backbone for each agent (own frames); ``received_depth``: see
        :class:`~bm2cp.models.parts.CameraEncoder`; ``backbone=False``: the maps before the backbone (a
        multi-scale collaboration runs the backbone's stages itself)."""
        lidar = None if self.lidar_encoder is None else self.lidar_encoder(points)
        camera = None
        if self.camera_encoder is not None and batch is not None:
            # Only encoders that lift with cooperative depth take received depth (agents run as processes).
            camera = (self.camera_encoder(batch) if received_depth is None
                      else self.camera_encoder(batch, received_depth=received_depth))
        if self.modal_fusion is not None:
            feats = self.modal_fusion(lidar, camera)
            if camera is not None and feats.camera_filter is not None:
                camera = replace(camera, camera_filter=feats.camera_filter)
        else:
            feats = lidar if lidar is not None else camera
        return (self.backbone(feats) if backbone else feats), camera

    def transmit(self, batch: Batch, *, received_depth: list[list[Message]] | None = None) -> Transmission:
        """The agents' side of the link: what each sample's agents send (``received_depth``: see
        :class:`~bm2cp.models.parts.CameraEncoder`)."""
        return self.collaboration.transmit(self, batch, received_depth=received_depth)

    def receive(self, batch: Batch, sent: Transmission, messages: list[list[Message]] | None = None) -> ModelOutput:
        """The ego's side on the messages that arrived (default: every message of ``sent``)."""
        return self.collaboration.receive(self, batch, sent, sent.messages if messages is None else messages)

    def forward(self, batch: Batch) -> ModelOutput:
        return self.receive(batch, self.transmit(batch))

    def loss(self, output: ModelOutput, batch: Batch) -> LossOutput:
        if output.head is not None:
            result = self.head.loss(output.head, batch.gt_boxes)
        else:  # late fusion: each agent's head on the GT in its own frame
            result = self.head.loss(output.agent_head, agent_frame_gt(batch, self.head.grid))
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
