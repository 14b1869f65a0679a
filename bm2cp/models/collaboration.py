"""How a detector's agents collaborate: strategy objects, each split at the V2X link.

Every strategy has two halves, so that a runtime can put a real channel between them (:mod:`bm2cp.runtime`):
``transmit`` runs what the agents compute before the link and returns the :class:`Transmission` (the
messages each sample's agents send); ``receive`` runs the ego's side on the messages that arrived, which
may be fewer than those sent (lost, late or rejected). ``CollaborativeDetector.forward`` is
``receive(transmit(batch), every message sent)``.

- :class:`NoCollaboration`: only each sample's ego is encoded and detected (No Fusion).
- :class:`EarlyFusion`: collaborators send raw points cropped to the ego range, the ego voxelises the merged
  cloud once (LiDAR only).
- :class:`LateFusion`: every agent detects alone; collaborators send boxes, the ego merges them by NMS.
  Training is single-agent: each agent's head is supervised with the sample's GT moved into its own frame.
  Both take an optional ``alone`` fusion: the trained collaborative fusion of an intermediate-fusion model,
  applied to each agent's map by itself (:func:`fuse_alone`) before its head, since that head was trained on
  fused maps (``bm2cp eval --fusion late`` / ``no_fusion`` on such a model).
- :class:`FeatureFusion`: intermediate fusion; ``communication`` picks the sent BEV cells, the ego warps what it
  received into its frame and ``fusion`` merges it before the head. A fusion with ``needs_context`` also gets
  each agent's type and delay and the communication's per-agent weights. A communication that needs confidence
  maps gets the head's scores on each agent's own map (``confidence_input="features"``) or on that map fused
  with itself alone (``"fused_alone"``), which is what the head is trained on wherever an ego fuses nothing.

The learned parts of a strategy (:meth:`Collaboration.parts`) are registered on the detector under their names
(``communication``, ``fusion``), so a checkpoint's keys do not depend on the strategy object.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Literal, get_args

import torch
from torch import nn

from bm2cp.data.sample import Batch
from bm2cp.models.comm.exchange import boxes_messages, merge_points, points_messages
from bm2cp.models.comm.message import Message
from bm2cp.models.comm.receive import receive_bev
from bm2cp.models.fusion.collab import fused_features
from bm2cp.models.parts import (
    AgentContext, AgentFeatures, CameraFeatures, CollabFusion, CommOutput, Communication, Detections, HeadOutput,
    ModelOutput, sample_offsets,
)
from bm2cp.models.select import select_agents, select_head

if TYPE_CHECKING:
    from bm2cp.models.detector import CollaborativeDetector

ConfidenceInput = Literal["features", "fused_alone"]
CONFIDENCE_INPUTS: tuple[str, ...] = get_args(ConfidenceInput)


@dataclass
class Transmission:
    """What the agents computed before the link.

    Attributes:
        messages: per sample, every message its agents send (depth, BEV cells, points or boxes), sender frames.
        features: per-agent maps after the backbone (own frames); None for early fusion (nothing encoded yet).
        camera: the camera encoder's output, when the model has one.
        comm: the feature communication's output (mask, importance, agent weights); intermediate fusion only.
        agent_head: per-agent head maps: late fusion's detections, a communication's confidence source.
    """

    messages: list[list[Message]]
    features: AgentFeatures | None = None
    camera: CameraFeatures | None = None
    comm: CommOutput | None = None
    agent_head: HeadOutput | None = None


class Collaboration(abc.ABC):
    """A collaboration strategy (module docstring)."""

    name: str

    def parts(self) -> dict[str, nn.Module]:
        """Learned parts the detector registers as its own submodules, by attribute name."""
        return {}

    def check(self, detector: CollaborativeDetector) -> None:
        """Raise ``ValueError`` when ``detector``'s encoders cannot collaborate this way."""

    @abc.abstractmethod
    def transmit(self, detector: CollaborativeDetector, batch: Batch, *,
                 received_depth: list[list[Message]] | None = None) -> Transmission:
        """The agents' side: encode and choose what to send (``received_depth``: depth messages from agents
        outside ``batch``, see :class:`~bm2cp.models.parts.CameraEncoder`)."""

    @abc.abstractmethod
    def receive(self, detector: CollaborativeDetector, batch: Batch, sent: Transmission,
                messages: list[list[Message]]) -> ModelOutput:
        """The ego's side on the ``messages`` that arrived (a subset of ``sent.messages``, per sample)."""


def _of_kind(messages: list[list[Message]], kinds: tuple[str, ...]) -> list[list[Message]]:
    return [[m for m in msgs if m.kind in kinds] for msgs in messages]


def fuse_alone(fusion: CollabFusion, bev: torch.Tensor, *, is_infrastructure: torch.Tensor) -> torch.Tensor:
    """(A, C, H, W) maps -> (A, C, H, W): each agent's map fused by ``fusion`` with itself alone, i.e. what the
    head of an intermediate-fusion model reads wherever an ego fuses nothing. A fusion that needs context gets
    each agent's type (``is_infrastructure``, (A,) bool), no delay (an agent's data is current to itself) and
    weight 1 (a softmax over one agent)."""
    a = bev.shape[0]
    alone = torch.ones(a, dtype=torch.long, device=bev.device)
    context = {} if not fusion.needs_context else {"context": AgentContext(
        is_infrastructure=is_infrastructure, time_delay=torch.zeros(a, dtype=torch.long, device=bev.device),
        agent_weights=bev.new_ones(a))}
    return fusion(bev, bev.new_ones((a, 1) + tuple(bev.shape[2:])), alone, **context)


class _Alone(Collaboration):
    """A strategy whose agents detect alone; ``alone``: the trained fusion their maps pass through first."""

    def __init__(self, *, alone: CollabFusion | None = None) -> None:
        self.alone = alone

    def parts(self) -> dict[str, nn.Module]:
        return {} if self.alone is None else {"fusion": self.alone}

    def _own_maps(self, detector, feats: AgentFeatures, is_infrastructure: torch.Tensor) -> AgentFeatures:
        """Each agent's map as its head reads it: fused alone (if ``alone``), then the ego backbone (the
        identity unless fusing before it)."""
        if self.alone is not None:
            feats = replace(feats, bev=fuse_alone(self.alone, feats.bev, is_infrastructure=is_infrastructure))
        return detector.ego_backbone(feats)


class NoCollaboration(_Alone):
    name = "no_fusion"

    def transmit(self, detector: CollaborativeDetector, batch: Batch, *, received_depth=None) -> Transmission:
        egos = sample_offsets(batch.record_len)
        feats, cam = detector.encode([batch.points[i] for i in egos], select_agents(batch, egos))
        return Transmission(messages=[[] for _ in range(batch.batch_size)], features=feats, camera=cam)

    def receive(self, detector, batch, sent, messages) -> ModelOutput:
        egos = sample_offsets(batch.record_len)
        feats = self._own_maps(detector, sent.features, batch.is_infrastructure[egos])
        return ModelOutput(head=detector.head(feats.bev, feats.grid), messages=messages, camera=sent.camera)


class EarlyFusion(Collaboration):
    name = "early"

    def check(self, detector) -> None:
        if detector.lidar_encoder is None or detector.camera_encoder is not None:
            raise ValueError("early fusion exchanges LiDAR points: it needs a LiDAR encoder and no camera encoder")

    def transmit(self, detector, batch, *, received_depth=None) -> Transmission:
        return Transmission(messages=points_messages(batch.points, batch.record_len, batch.to_ego,
                                                     detector.lidar_encoder.grid))

    def receive(self, detector, batch, sent, messages) -> ModelOutput:
        egos = sample_offsets(batch.record_len)
        merged = [merge_points(batch.points[e], msgs) for e, msgs in zip(egos, messages)]
        feats, _ = detector.encode(merged, None)
        feats = detector.ego_backbone(feats)
        return ModelOutput(head=detector.head(feats.bev, feats.grid), messages=messages)


class LateFusion(_Alone):
    name = "late"

    def agent_heads(self, detector, batch, *, received_depth=None) -> tuple[AgentFeatures, CameraFeatures | None,
                                                                           HeadOutput]:
        """Every agent's map as its head reads it, the camera output and the head's maps (own frames)."""
        feats, cam = detector.encode(batch.points, batch, received_depth=received_depth)
        feats = self._own_maps(detector, feats, batch.is_infrastructure)  # every agent detects as its own ego
        return feats, cam, detector.head(feats.bev, feats.grid)

    def transmit(self, detector, batch, *, received_depth=None) -> Transmission:
        feats, cam, agent_head = self.agent_heads(detector, batch, received_depth=received_depth)
        ego_rows = set(sample_offsets(batch.record_len))
        valid = feats.valid.tolist()
        others = [i for i in range(feats.num_agents) if i not in ego_rows and valid[i]]
        dets: list[Detections | None] = [None] * feats.num_agents
        for i, d in zip(others, detector.head.decode(select_head(agent_head, others)) if others else []):
            dets[i] = d
        depth = cam.messages if cam is not None and cam.messages else [[] for _ in range(batch.batch_size)]
        boxes = boxes_messages(dets, batch.record_len, batch.to_ego)
        return Transmission(messages=[d + m for d, m in zip(depth, boxes)], features=feats, camera=cam,
                            agent_head=agent_head)

    def receive(self, detector, batch, sent, messages) -> ModelOutput:
        return ModelOutput(head=None, agent_head=sent.agent_head, messages=messages, camera=sent.camera)


class FeatureFusion(Collaboration):
    """Intermediate fusion with a ``communication`` (what is sent) and a collaborative ``fusion``."""

    name = "features"

    def __init__(self, *, communication: Communication, fusion: CollabFusion,
                 confidence_input: ConfidenceInput = "features") -> None:
        if confidence_input not in CONFIDENCE_INPUTS:
            raise ValueError(f"confidence_input must be one of {CONFIDENCE_INPUTS}, got {confidence_input!r}")
        if fusion.needs_context and communication.needs_confidence and confidence_input == "fused_alone":
            raise ValueError("a fusion that needs the agents' context cannot score the fused_alone confidence maps")
        self.communication = communication
        self.fusion = fusion
        self.confidence_input = confidence_input

    def parts(self) -> dict[str, nn.Module]:
        return {"communication": self.communication, "fusion": self.fusion}

    def check(self, detector) -> None:
        if detector.has_ego_backbone and self.communication.needs_confidence:
            raise ValueError("a communication that needs the head's confidence cannot precede the ego backbone")

    def transmit(self, detector, batch, *, received_depth=None) -> Transmission:
        feats, cam = detector.encode(batch.points, batch, received_depth=received_depth)
        agent_head, confidence = None, None
        if self.communication.needs_confidence:
            agent_head = detector.head(self._confidence_maps(feats.bev), feats.grid)
            confidence = agent_head.confidence()
        comm = self.communication(feats, record_len=batch.record_len, to_ego=batch.to_ego, confidence=confidence)
        depth = cam.messages if cam is not None and cam.messages else [[] for _ in range(batch.batch_size)]
        return Transmission(messages=[d + m for d, m in zip(depth, comm.messages)], features=feats, camera=cam,
                            comm=comm, agent_head=agent_head)

    def receive(self, detector, batch, sent, messages) -> ModelOutput:
        feats, comm = sent.features, sent.comm
        maps, mask = receive_bev(feats, replace(comm, messages=_of_kind(messages, ("bev",))), batch.record_len)
        context = {} if not self.fusion.needs_context else {"context": AgentContext(
            is_infrastructure=batch.is_infrastructure, time_delay=batch.time_delay, agent_weights=comm.agent_weights)}
        ego = detector.ego_backbone(fused_features(self.fusion(maps, mask, batch.record_len, **context), feats.grid))
        return ModelOutput(
            head=detector.head(ego.bev, ego.grid), messages=messages, agent_head=sent.agent_head,
            comm_mask=comm.mask, camera=sent.camera, importance=comm.importance, fused=ego.bev,
        )

    def _confidence_maps(self, bev: torch.Tensor) -> torch.Tensor:
        """The maps the confidence head reads: each agent's own, or fused with itself alone."""
        if self.confidence_input == "features":
            return bev
        # the constructor refuses a fusion that needs context here: the per-agent types are not passed in
        return fuse_alone(self.fusion, bev, is_infrastructure=torch.zeros(bev.shape[0], dtype=torch.bool,
                                                                          device=bev.device))
