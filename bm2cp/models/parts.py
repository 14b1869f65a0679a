"""Values flowing between the parts of a collaborative detector, and the interfaces of those parts.

A model (:class:`bm2cp.models.detector.CollaborativeDetector`) is a composition of parts chosen by config::

    points --LidarEncoder--> AgentFeatures ┐
    images --CameraEncoder-> CameraFeatures ┴-ModalFusion-> AgentFeatures --BEVBackbone--> AgentFeatures
      --Communication--> CommOutput (selected-cell mask + Messages) --receive + warp to ego--> (A_tot, C, H, W)
      --CollabFusion--> (B, C, H, W) ego BEV --Head--> HeadOutput --decode--> Detections

Either encoder may be absent from a model (``None``), and any agent may lack a sensor: an encoder still returns
one (zero) map per agent, with ``valid[a] = False`` and an all-zero ``occupancy`` for an agent without it, so
the later parts see fixed shapes and the modal fusion knows what is real.

Shapes: ``A_tot`` agents of the batch (sample 0's agents first, ego first in each sample), ``B`` samples,
``C`` channels, ``(ny, nx)`` BEV cells of the :class:`BEVGridSpec` in use. Feature maps are ``(C, ny, nx)``:
row ``iy`` <-> y, column ``ix`` <-> x, cell ``(iy, ix)`` centred at ``(x_min + (ix + .5) vx, y_min + (iy + .5) vy)``.
Frames: every per-agent map is in *that agent's own* LiDAR frame until the receiver warps it into the ego
frame; fused maps, head outputs and detections are in the ego LiDAR frame.
"""

from __future__ import annotations

import abc
import enum
from dataclasses import dataclass, field
from typing import Literal, Sequence

import torch
from torch import nn

from bm2cp.data.sample import Batch
from bm2cp.geometry.grid import BEVGridSpec
from bm2cp.models.comm.message import Message


# --------------------------------------------------------------------------------------------------- values
class CellModality(enum.IntEnum):
    """What sensed a BEV cell, in BM2CP's preference order (a larger value is preferred)."""

    NORMAL = 0  # neither sensor: features are zeros
    CAMERA = 1
    LIDAR = 2
    HYBRID = 3  # both


@dataclass
class CameraFilterResult:
    """What BM2CP's camera-voxel filter (paper Eq. 5) decided, on the modal fusion's grid (own frames).

    Attributes:
        weight: (A, 1, ny, nx) float soft keep weight in [0, 1] (1 off the scored cells).
        scored: (A, 1, ny, nx) bool: the camera-only cells the filter scored (those with a lifted camera
            feature, of agents with LiDAR tokens).
        grid: the grid of both maps.
    """

    weight: torch.Tensor
    scored: torch.Tensor
    grid: BEVGridSpec


@dataclass
class AgentFeatures:
    """One feature map per agent of a batch, each in that agent's own LiDAR frame.

    Attributes:
        bev: (A_tot, C, ny, nx) float BEV features on ``grid``; zeros where an agent has no data.
        grid: the grid of ``bev`` (of its ``(ny, nx)``; ``voxels`` use ``grid.nz`` layers).
        valid: (A_tot,) bool, False for an agent without the producing sensor(s).
        occupancy: (A_tot, 1, ny, nx) float in [0, 1]: 1 where the sensor covers the cell (LiDAR: non-empty
            pillar; camera: inside a valid camera's lifted frustum, whatever its predicted depth); all zeros for
            an invalid agent.
        voxels: optional (A_tot, C_v, nz, ny, nx) features before the collapse to BEV, for voxel-space modal
            fusion (BM2CP); ``None`` when the producer does not keep them.
        modality: optional (A_tot, 1, ny, nx) int64 :class:`CellModality` of each cell, set by modal fusion.
        camera_filter: optional :class:`CameraFilterResult` of a modal fusion that filters camera-only cells;
            the detector moves it onto the camera features it returns (for the filter's loss and probes).
    """

    bev: torch.Tensor
    grid: BEVGridSpec
    valid: torch.Tensor
    occupancy: torch.Tensor
    voxels: torch.Tensor | None = None
    modality: torch.Tensor | None = None
    camera_filter: CameraFilterResult | None = None

    @property
    def num_agents(self) -> int:
        return int(self.bev.shape[0])

    @property
    def channels(self) -> int:
        return int(self.bev.shape[1])


@dataclass
class CameraFeatures(AgentFeatures):
    """Camera BEV features (an :class:`AgentFeatures`) plus the depth distribution they were lifted with.

    Attributes:
        depth_logits: optional (A_tot, N_cam, D, h, w) per-pixel depth-bin logits of the encoder's feature
            resolution (for a depth loss / visualisation); ``None`` for encoders without explicit depth.
        depth_bins: optional (D + 1,) bin edges in metres along the camera z axis.
        messages: per sample, messages the encoder exchanged between agents (e.g. cooperative depth); the
            detector adds them to :attr:`ModelOutput.messages`. Empty when the encoder sends nothing.
    """

    depth_logits: torch.Tensor | None = None
    depth_bins: torch.Tensor | None = None
    messages: list[list[Message]] = field(default_factory=list)


@dataclass
class HeadOutput:
    """Dense anchor-head predictions on one grid (ego BEV for B samples, or per agent for A_tot maps).

    Attributes:
        cls_logits: (N, K, ny, nx) classification logits, K anchors per cell.
        box_reg: (N, K * 7, ny, nx) box residuals, anchor-major (anchor k uses channels 7k .. 7k + 6).
        dir_logits: optional (N, K * 2, ny, nx) two-bin direction logits.
        grid: the grid of these maps.
    """

    cls_logits: torch.Tensor
    box_reg: torch.Tensor
    dir_logits: torch.Tensor | None
    grid: BEVGridSpec

    def confidence(self) -> torch.Tensor:
        """(N, 1, ny, nx) sigmoid classification score, max over anchors (Where2comm's confidence map)."""
        return torch.sigmoid(self.cls_logits).amax(dim=1, keepdim=True)


@dataclass
class CommOutput:
    """What each agent transmits.

    Attributes:
        mask: (A_tot, 1, ny, nx) float: 1 on the cells whose features the ego fuses (a collaborator's sent
            cells; every cell for the ego, which needs no link to itself). Multiply-through keeps gradients
            for soft masks.
        messages: per sample, the messages of its links: what its collaborators sent its ego, and what the ego
            sent them where a handshake needs it (When2com's ``request``); all are counted as communication.
        importance: optional (A_tot, 1, ny, nx) logits of a communication's own importance map (BM2CP's
            ``f_cls``, trained by an auxiliary loss), every agent in its own frame.
        agent_weights: optional (A_tot,) float fusion weight of each agent chosen by the communication
            (When2com's attention ``a_j``, the ego's own included, 0 for an agent that takes no part); the
            detector passes it to a fusion in :attr:`AgentContext.agent_weights`.
    """

    mask: torch.Tensor
    messages: list[list[Message]]
    importance: torch.Tensor | None = None
    agent_weights: torch.Tensor | None = None


@dataclass
class AgentContext:
    """What a collaborative fusion may know of each agent besides its map (given when
    :attr:`CollabFusion.needs_context` is True), rows as the A_tot axis of the features.

    Attributes:
        is_infrastructure: (A_tot,) bool, True for a roadside unit (``Batch.is_infrastructure``).
        time_delay: (A_tot,) int64 frames by which the agent's data is older than its ego's (``Batch.time_delay``;
            0 for the ego).
        agent_weights: :attr:`CommOutput.agent_weights` of the communication, ``None`` when it gives none.
    """

    is_infrastructure: torch.Tensor
    time_delay: torch.Tensor
    agent_weights: torch.Tensor | None = None


@dataclass
class Detections:
    """Final boxes of one sample in its ego LiDAR frame.

    Attributes:
        boxes: (K, 7) float32 ``(x, y, z, l, w, h, yaw)``, K <= max_out, sorted by descending score.
        scores: (K,) float32 in (0, 1).
    """

    boxes: torch.Tensor
    scores: torch.Tensor

    def __len__(self) -> int:
        return int(self.scores.numel())


@dataclass
class ModelOutput:
    """What ``CollaborativeDetector.forward`` returns.

    Attributes:
        head: ego predictions, one map per sample (B), after collaborative fusion; ``None`` for late fusion,
            whose predictions are per agent only.
        agent_head: optional per-agent predictions (A_tot maps, each in its agent's frame) from features
            before fusion: late fusion's detections, Where2comm's confidence source.
        messages: per sample, what its collaborators sent the ego (BEV cells, points or boxes).
        comm_mask: optional (A_tot, 1, ny, nx) selected-cell mask of feature communication (for pictures).
        camera: the camera encoder's output when the model has one (depth logits for a depth loss).
        importance: the communication's importance logits (:attr:`CommOutput.importance`), when it has them.
        fused: optional (B, C, ny, nx) ego map the head reads after collaborative fusion (ego frames), for a
            loss on the fused feature (DiscoNet's distillation); set by intermediate fusion.
    """

    head: HeadOutput | None
    messages: list[list[Message]]
    agent_head: HeadOutput | None = None
    comm_mask: torch.Tensor | None = None
    camera: CameraFeatures | None = None
    importance: torch.Tensor | None = None
    fused: torch.Tensor | None = None


@dataclass
class LevelMaps:
    """The maps of a BEV backbone's stages ("levels"), for a collaboration that fuses at every stage
    (:mod:`bm2cp.models.multiscale`).

    Attributes:
        maps: L tensors; level ``l`` is (N, C_l, ny_l, nx_l) on ``grids[l]``: ``C_l`` the backbone's
            ``filters[l]``, ``grids[l]`` its input grid downsampled by the stage's cumulative stride
            (lite: 1, 2, 4; full: 2, 4, 8). Level 0 is what a collaborator sends.
        grids: the L grids (the same metric range, coarser cells).
        masks: optional L tensors (N, 1, ny_l, nx_l) float, 1 where a row holds data the fusion may use: an
            ego's own cells (all), a collaborator's received level-0 cells and, at a coarser level computed from
            them, the cells over at least one of them (a level received dense: all its cells).
        frame: ``"sender"``: row ``a`` is in agent ``a``'s own frame (N = A_tot; what the receiver computes from
            a message); ``"ego"``: in its sample's ego frame (N = A_tot, after the warp at each level's
            resolution; or N = B, one fused map per sample, ``masks`` None).
        to_ego: optional (A_tot, 4, 4) float32 sender -> ego transform of each row, as sent with its message
            (the identity for an ego); set in the senders' frames, for the warp.
    """

    maps: list[torch.Tensor]
    grids: list[BEVGridSpec]
    masks: list[torch.Tensor] | None = None
    frame: Literal["sender", "ego"] = "sender"
    to_ego: torch.Tensor | None = None

    @property
    def num_levels(self) -> int:
        return len(self.maps)


@dataclass
class LossOutput:
    """A training loss: ``total`` for backward, ``terms`` (detached floats) for logging."""

    total: torch.Tensor
    terms: dict[str, float]


# ----------------------------------------------------------------------------------------------- interfaces
class LidarEncoder(nn.Module, abc.ABC):
    """Points -> BEV (and optionally voxel) features per agent, voxelising in the model on the points' device.

    ``forward(points)``: ``points`` has A_tot entries, each (N_i, 4) float32 ``x, y, z, intensity`` in the
    agent's own LiDAR frame or ``None`` (no LiDAR). Returns :class:`AgentFeatures` on :attr:`grid` with
    :attr:`out_channels` channels.
    """

    grid: BEVGridSpec
    out_channels: int

    @abc.abstractmethod
    def forward(self, points: Sequence[torch.Tensor | None]) -> AgentFeatures: ...


class CameraEncoder(nn.Module, abc.ABC):
    """Images -> BEV (and optionally voxel) features per agent (lift-splat), in each agent's LiDAR frame.

    ``forward(batch)`` reads ``batch.cameras`` (and may read ``batch.points`` / ``batch.to_ego`` for LiDAR
    depth guidance). An agent with ``has_camera = False`` gets a zero map with ``valid = False``. Returns
    :class:`CameraFeatures` on :attr:`grid` (which must equal the LiDAR encoder's when both exist).
    ``received_depth``: per sample, ``"depth"`` messages from agents outside the batch, addressed to its rows
    (sample-local receiver indices), for an agent computed in its own process; None: none.
    """

    grid: BEVGridSpec
    out_channels: int

    @abc.abstractmethod
    def forward(self, batch: Batch, *, received_depth: list[list[Message]] | None = None) -> CameraFeatures: ...


class ModalFusion(nn.Module, abc.ABC):
    """LiDAR and camera features of the same agents -> one map per agent.

    ``forward(lidar, camera)``: either may be ``None`` (the model has no such encoder); per agent, a missing
    sensor shows as ``valid = False``. Returns :class:`AgentFeatures` with :attr:`out_channels` channels,
    ``valid`` = either sensor valid, and ``modality`` filled when the fusion knows it.
    """

    out_channels: int

    @abc.abstractmethod
    def forward(self, lidar: AgentFeatures | None, camera: CameraFeatures | None) -> AgentFeatures: ...


class BEVBackbone(nn.Module, abc.ABC):
    """2D BEV network applied to every agent's map independently.

    ``forward(features)`` -> :class:`AgentFeatures` with :attr:`out_channels` channels on
    ``features.grid.downsample(self.stride)``; ``valid`` copied, ``occupancy`` / ``modality`` max-pooled.
    """

    out_channels: int
    stride: int

    @abc.abstractmethod
    def forward(self, features: AgentFeatures) -> AgentFeatures: ...


class Communication(nn.Module, abc.ABC):
    """Decides which BEV cells each collaborator sends its ego and packs them into messages.

    ``forward(features, *, record_len, to_ego, confidence)``: ``features`` are the per-agent maps (own
    frames), ``record_len`` (B,), ``to_ego`` (A_tot, 4, 4) sender -> ego transforms (sent with each message),
    ``confidence`` optional (A_tot, 1, ny, nx) per-agent confidence in [0, 1], given when
    :attr:`needs_confidence` is True. Returns :class:`CommOutput`. A communication that selects cells computes
    only its selection and packs it with :func:`bm2cp.models.comm.send.send_cells` (the ego and invalid-agent
    rules every BEV communication shares).

    ``reads_maps``: whether the selection reads ``features.bev`` itself (an importance head, a learned key);
    False for one that reads only ``confidence`` / ``occupancy`` / ``valid``. A multi-scale collaboration
    (:mod:`bm2cp.models.multiscale`) gives such a communication the level-0 maps it sends and computes no
    per-agent full map for it.
    """

    needs_confidence: bool = False
    reads_maps: bool = True

    @abc.abstractmethod
    def forward(
        self,
        features: AgentFeatures,
        *,
        record_len: torch.Tensor,
        to_ego: torch.Tensor,
        confidence: torch.Tensor | None,
    ) -> CommOutput: ...


class CollabFusion(nn.Module, abc.ABC):
    """Per-sample fusion of the ego's map and the received, already warped, collaborator maps.

    ``forward(features, mask, record_len)``: ``features`` (A_tot, C, ny, nx) in each sample's *ego* frame
    (ego first per sample), ``mask`` (A_tot, 1, ny, nx) 1 where a map holds received data (0 outside the
    sender's view / unsent cells), ``record_len`` (B,). Returns (B, :attr:`out_channels`, ny, nx).
    A fusion with :attr:`needs_context` True is called with a keyword ``context`` (:class:`AgentContext`) too.
    """

    out_channels: int
    needs_context: bool = False

    @abc.abstractmethod
    def forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor: ...


class DetectionHead(nn.Module, abc.ABC):
    """Dense head with its targets, loss and decoding.

    ``forward(bev (N, C, ny, nx), grid)`` -> :class:`HeadOutput`; ``loss(out, gt_boxes)`` with N GT tensors
    (M_n, 7) in the frame of the maps -> :class:`LossOutput`; ``decode(out)`` -> N :class:`Detections`
    (score threshold, rotated NMS, range filter) in the frame of the maps.

    Attributes: ``grid`` (the grid of its maps), ``nms_iou`` and ``max_detections`` (reused by late fusion's
    merge of received boxes).
    """

    grid: BEVGridSpec
    nms_iou: float
    max_detections: int

    @abc.abstractmethod
    def forward(self, bev: torch.Tensor, grid: BEVGridSpec) -> HeadOutput: ...

    @abc.abstractmethod
    def loss(self, out: HeadOutput, gt_boxes: Sequence[torch.Tensor]) -> LossOutput: ...

    @abc.abstractmethod
    def decode(self, out: HeadOutput) -> list[Detections]: ...


class AuxiliaryLoss(nn.Module, abc.ABC):
    """An extra training loss next to the head's (e.g. BM2CP's depth loss).

    ``forward(output, batch)`` -> name -> weighted scalar loss; the detector adds them to the total and logs
    each under its name.
    """

    @abc.abstractmethod
    def forward(self, output: ModelOutput, batch: Batch) -> dict[str, torch.Tensor]: ...


def split_by_sample(x: torch.Tensor, record_len: torch.Tensor) -> list[torch.Tensor]:
    """Split an (A_tot, ...) tensor into B tensors of (A_b, ...) along dim 0."""
    return list(torch.split(x, [int(n) for n in record_len.tolist()], dim=0))


def sample_offsets(record_len: torch.Tensor) -> list[int]:
    """Index of each sample's ego agent in the A_tot axis (B values)."""
    counts = [int(n) for n in record_len.tolist()]
    return [int(sum(counts[:i])) for i in range(len(counts))]


__all__ = [
    "AgentContext",
    "AgentFeatures",
    "AuxiliaryLoss",
    "BEVBackbone",
    "BEVGridSpec",
    "CameraEncoder",
    "CameraFeatures",
    "CellModality",
    "CollabFusion",
    "CommOutput",
    "Communication",
    "DetectionHead",
    "Detections",
    "HeadOutput",
    "LevelMaps",
    "LidarEncoder",
    "LossOutput",
    "Message",
    "ModalFusion",
    "ModelOutput",
    "sample_offsets",
    "split_by_sample",
]
