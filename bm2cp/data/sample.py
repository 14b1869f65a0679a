"""Typed values between the cooperative sample builder, the collate step and the models.

Frames: every agent's points and cameras stay in that agent's own LiDAR frame; ``to_ego`` maps them into the
ego LiDAR frame with the poses the agents *share* (noisy when localization noise is on); GT is in the ego
frame computed from clean poses. ``A`` is the number of agents of a sample (ego first), ``A_tot`` the number
of agents in a batch (samples stacked one after another), ``B`` the number of samples.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import torch

from bm2cp.data.types import AgentFrame


@dataclass
class CooperativeSample:
    """One ego at one timestamp with its collaborators, after ego choice, range filtering, noise, missing
    sensors and augmentation.

    Attributes:
        scenario, timestamp: where it comes from.
        ego_id: dataset id of the ego agent.
        agents: ego first, then collaborators; a removed sensor is ``None`` in its ``AgentFrame``.
        to_ego: (A, 4, 4) float64 agent LiDAR -> ego LiDAR, from the shared (possibly noisy) poses, with the
            augmentation applied (``G @ T @ inv(G)``).
        to_ego_clean: (A, 4, 4) the same from clean poses.
        gt_boxes: (M, 7) float64 GT boxes in the (augmented) ego frame, inside the evaluation range.
        gt_ids: (M,) int64 object ids.
        augmentation: (4, 4) the augmentation ``G`` (flip / rotation / uniform scale) applied to every agent's
            points, boxes and camera extrinsics in its own frame; identity when none.
        time_delay: frames of delay applied to the collaborators' data (0 = none).
    """

    scenario: str
    timestamp: int
    ego_id: int
    agents: list[AgentFrame]
    to_ego: np.ndarray
    to_ego_clean: np.ndarray
    gt_boxes: np.ndarray
    gt_ids: np.ndarray
    augmentation: np.ndarray = field(default_factory=lambda: np.eye(4))
    time_delay: int = 0

    @property
    def num_agents(self) -> int:
        return len(self.agents)


@dataclass
class CameraBatch:
    """Images of all agents of a batch, resized to the model's input size (intrinsics updated accordingly).

    Attributes:
        images: (A_tot, N_cam, 3, H, W) float32, normalised RGB.
        intrinsics: (A_tot, N_cam, 3, 3) float32 in the pixels of ``images``.
        cam_to_lidar: (A_tot, N_cam, 4, 4) float32 camera (OpenCV axes) -> own LiDAR frame (augmentation applied).
        valid: (A_tot, N_cam) bool, False where an agent has no camera or fewer than N_cam cameras.
    """

    images: torch.Tensor
    intrinsics: torch.Tensor
    cam_to_lidar: torch.Tensor
    valid: torch.Tensor

    def to(self, device: torch.device | str) -> "CameraBatch":
        return CameraBatch(*(t.to(device) for t in (self.images, self.intrinsics, self.cam_to_lidar, self.valid)))


@dataclass
class Batch:
    """B cooperative samples collated for a model.

    Attributes:
        record_len: (B,) int64, agents per sample; agent tensors hold sample 0's agents, then sample 1's, ...
        to_ego: (A_tot, 4, 4) float32 agent LiDAR -> its sample's ego LiDAR (shared poses).
        points: A_tot entries, each (N_i, 4) float32 in the agent's own LiDAR frame, or ``None`` without LiDAR.
        cameras: images of all agents, or ``None`` when no agent of the batch has a camera.
        has_lidar, has_camera: (A_tot,) bool sensor availability.
        gt_boxes: B entries, (M_b, 7) float32 in the ego frame.
        samples: the source samples (metadata for evaluation and pictures).
        is_infrastructure: (A_tot,) bool, True for a roadside unit (``AgentFrame.is_infrastructure``); ``None``
            when built = every agent a vehicle.
        time_delay: (A_tot,) int64 frames by which an agent's data is older than its ego's
            (``CooperativeSample.time_delay`` for collaborators, 0 for the ego); ``None`` when built = no delay.
    """

    record_len: torch.Tensor
    to_ego: torch.Tensor
    points: list[torch.Tensor | None]
    cameras: CameraBatch | None
    has_lidar: torch.Tensor
    has_camera: torch.Tensor
    gt_boxes: list[torch.Tensor]
    samples: list[CooperativeSample] = field(default_factory=list)
    is_infrastructure: torch.Tensor | None = None
    time_delay: torch.Tensor | None = None

    def __post_init__(self) -> None:
        a, device = int(self.to_ego.shape[0]), self.to_ego.device
        if self.is_infrastructure is None:
            self.is_infrastructure = torch.zeros(a, dtype=torch.bool, device=device)
        if self.time_delay is None:
            self.time_delay = torch.zeros(a, dtype=torch.int64, device=device)
        if self.is_infrastructure.shape != (a,) or self.time_delay.shape != (a,):
            raise ValueError(f"is_infrastructure and time_delay need ({a},) entries, got "
                             f"{tuple(self.is_infrastructure.shape)} and {tuple(self.time_delay.shape)}")

    @property
    def batch_size(self) -> int:
        return int(self.record_len.numel())

    def to(self, device: torch.device | str) -> "Batch":
        return Batch(
            record_len=self.record_len.to(device),
            to_ego=self.to_ego.to(device),
            points=[None if p is None else p.to(device) for p in self.points],
            cameras=None if self.cameras is None else self.cameras.to(device),
            has_lidar=self.has_lidar.to(device),
            has_camera=self.has_camera.to(device),
            gt_boxes=[g.to(device) for g in self.gt_boxes],
            samples=self.samples,
            is_infrastructure=self.is_infrastructure.to(device),
            time_delay=self.time_delay.to(device),
        )
