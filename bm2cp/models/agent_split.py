"""A detector split per agent, for agents that each run in their own process (:mod:`bm2cp.runtime.agents`).

``CollaborativeDetector.forward`` computes every agent of a sample in one batch. Deployed, each agent only
has its own sensors, plus what the others broadcast (poses, camera calibration) and what they send. The
same model parts then run in three calls per frame, for a sample of one cooperative frame (batch size 1):

1. :func:`depth_messages` (BM2CP's cooperative depth, a first round): agent ``row`` projects its own LiDAR
   into every other agent's cameras and sends each its depth bins.
2. :func:`collaborator_messages`: agent ``row`` encodes its own sensors, with the depth messages it received,
   and returns what it sends the ego (BEV cells, points or boxes, as its collaboration strategy says). It
   computes on a two-row view, ``[ego, row]``, in which the ego's sensors are absent: only the ego's pose
   (which the ego broadcasts) enters, as the sender -> ego transform.
3. :func:`ego_transmit` then :func:`ego_output`: the ego encodes itself alone, then fuses what arrived from
   the collaborators that took part (``present``), as if they were the sample's only collaborators.

Every agent's encoding (LiDAR, camera, modal fusion, backbone, confidence and selection) reads its own row
only, so the messages are the ones :meth:`CollaborativeDetector.transmit` produces for that row, and the
ego's output is ``forward``'s on the same messages, up to float rounding of batched convolutions
(``tests/models/test_agent_split.py`` checks both). Not split: When2com, whose handshake needs the ego's
request before a collaborator can answer.
"""

from __future__ import annotations

from dataclasses import replace

import torch

from bm2cp.data.sample import Batch, CameraBatch
from bm2cp.models.collaboration import Transmission
from bm2cp.models.comm.message import Message
from bm2cp.models.comm.when2com import When2comCommunication
from bm2cp.models.detector import CollaborativeDetector
from bm2cp.models.parts import HeadOutput, ModelOutput
from bm2cp.models.select import select_agents


def check_splittable(detector: CollaborativeDetector) -> None:
    """Raise ``ValueError`` for a detector whose agents cannot compute their messages alone."""
    if isinstance(getattr(detector.collaboration, "communication", None), When2comCommunication):
        raise ValueError("When2com's request / match handshake needs the ego's request first: "
                         "it cannot run as independent agent processes")


def _single(batch: Batch) -> None:
    if batch.batch_size != 1:
        raise ValueError(f"an agent process computes one cooperative frame at a time, got {batch.batch_size}")


def without_sensors(batch: Batch, rows: list[int]) -> Batch:
    """``batch`` with the LiDAR and cameras of ``rows`` removed (points None, images zeroed, both flags
    False); their poses and camera calibration stay, as what those agents broadcast."""
    points = [None if a in rows else p for a, p in enumerate(batch.points)]
    has_lidar, has_camera = batch.has_lidar.clone(), batch.has_camera.clone()
    has_lidar[rows], has_camera[rows] = False, False
    cams = batch.cameras
    if cams is not None:
        images = cams.images.clone()
        images[rows] = 0
        cams = CameraBatch(images, cams.intrinsics, cams.cam_to_lidar, cams.valid)
    return replace(batch, points=points, cameras=cams, has_lidar=has_lidar, has_camera=has_camera)


def depth_messages(detector: CollaborativeDetector, batch: Batch, row: int) -> list[Message]:
    """Round 1: the depth messages agent ``row`` sends the others of the sample (none without a camera
    model or for a depth mode that shares nothing)."""
    _single(batch)
    camera = detector.camera_encoder
    if camera is None or not hasattr(camera, "depth_messages"):
        return []
    return camera.depth_messages(batch, row)[0]


def _to_row(messages: list[Message], row: int, as_row: int) -> list[list[Message]]:
    return [[replace(m, receiver=as_row) for m in messages if m.kind == "depth" and m.receiver == row]]


def collaborator_messages(detector: CollaborativeDetector, batch: Batch, row: int,
                          received_depth: list[Message] = ()) -> list[Message]:
    """Round 2: what collaborator ``row`` (> 0) sends the ego, from its own sensors and the depth messages
    it received (``received_depth``, addressed to ``row``); senders are ``row``, receivers 0."""
    _single(batch)
    if row < 1:
        raise ValueError(f"row {row}: the ego (row 0) sends nothing to itself")
    view = without_sensors(select_agents(batch, [0, row], record_len=[2]), [0])
    sent = detector.transmit(view, received_depth=_to_row(list(received_depth), row, 1))
    return [replace(m, sender=row) for m in sent.messages[0] if m.sender == 1 and m.receiver == 0]


def ego_transmit(detector: CollaborativeDetector, batch: Batch, received_depth: list[Message] = ()) -> Transmission:
    """The ego's own encoding (row 0 alone), with the depth messages it received."""
    _single(batch)
    return detector.transmit(select_agents(batch, [0]), received_depth=_to_row(list(received_depth), 0, 0))


def _pad(t: torch.Tensor | None, n: int) -> torch.Tensor | None:
    if t is None:
        return None
    return torch.cat([t, t.new_zeros((n - t.shape[0],) + tuple(t.shape[1:]))])


def pad_transmission(own: Transmission, n: int) -> Transmission:
    """The ego's one-row transmission as an ``n``-row one: collaborator rows are zero and invalid (the ego
    side reads only its own rows of them, and the collaborators' messages)."""
    f, comm, head = own.features, own.comm, own.agent_head
    if f is not None:
        f = replace(f, bev=_pad(f.bev, n), valid=_pad(f.valid, n), occupancy=_pad(f.occupancy, n),
                    voxels=_pad(f.voxels, n), modality=_pad(f.modality, n))
    if comm is not None:
        comm = replace(comm, mask=_pad(comm.mask, n), importance=_pad(comm.importance, n),
                       agent_weights=_pad(comm.agent_weights, n))
    if head is not None:
        head = HeadOutput(cls_logits=_pad(head.cls_logits, n), box_reg=_pad(head.box_reg, n),
                          dir_logits=_pad(head.dir_logits, n), grid=head.grid)
    return Transmission(messages=own.messages, features=f, camera=None, comm=comm, agent_head=head)


def ego_output(detector: CollaborativeDetector, batch: Batch, own: Transmission, present: list[int],
               messages: list[Message]) -> tuple[ModelOutput, Batch]:
    """The ego's detections from its own transmission and the ``messages`` that arrived from the collaborator
    rows ``present``; returns the output and the batch it belongs to (rows ``[0] + present``), for
    :meth:`CollaborativeDetector.postprocess`."""
    _single(batch)
    rows = [0] + sorted(set(present) - {0})
    view = select_agents(batch, rows, record_len=[len(rows)])
    local = {r: k for k, r in enumerate(rows)}
    arrived = [replace(m, sender=local[m.sender]) for m in messages
               if m.receiver == 0 and m.kind != "depth" and m.sender in local]
    return detector.receive(view, pad_transmission(own, len(rows)), [arrived]), view
