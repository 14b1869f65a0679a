"""Collate :class:`CooperativeSample` s into a :class:`Batch` for the models.

Agents of all samples are stacked one after another (sample 0's agents, ego first, then sample 1's ...), with
``record_len`` giving the count per sample. Cameras become one :class:`CameraBatch` of ``N_cam`` slots per agent,
``N_cam`` = the most cameras any agent of the batch has; a slot without a camera (an agent with fewer cameras or
none) is ``valid = False`` and holds a zero image, an identity intrinsic and an identity extrinsic, so a model that
inverts every matrix never meets a singular one. Images are resized (with their intrinsics) to ``image_hw`` when
they are not already at it. :class:`Collator` is a picklable callable for ``DataLoader(collate_fn=...)``; the
collate runs in the worker processes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from bm2cp.data.image_ops import fit_view, normalize_images
from bm2cp.data.sample import Batch, CameraBatch, CooperativeSample
from bm2cp.data.types import AgentFrame, CameraView


def _points_tensor(agent: AgentFrame, where: str) -> torch.Tensor | None:
    if agent.points is None:
        return None
    pts = np.asarray(agent.points)
    if pts.ndim != 2 or pts.shape[1] != 4:
        raise ValueError(f"{where}: points must have shape (N, 4), got {pts.shape}")
    pts = np.ascontiguousarray(pts, dtype=np.float32)
    if not pts.flags.writeable:  # torch cannot share a read-only buffer safely
        pts = pts.copy()
    return torch.from_numpy(pts)


def _camera_batch(agents: list[AgentFrame], image_hw: tuple[int, int] | None,
                  resize_hw: tuple[int, int] | None) -> CameraBatch | None:
    views: list[list[CameraView]] = [a.cameras or [] for a in agents]
    n_cam = max((len(v) for v in views), default=0)
    if n_cam == 0:
        return None
    if image_hw is None:
        first = next(v[0] for v in views if v)
        image_hw = (first.height, first.width)
    h, w = image_hw
    n_agents = len(agents)
    images = np.zeros((n_agents, n_cam, h, w, 3), dtype=np.uint8)
    intrinsics = np.tile(np.eye(3, dtype=np.float32), (n_agents, n_cam, 1, 1))
    extrinsics = np.tile(np.eye(4, dtype=np.float32), (n_agents, n_cam, 1, 1))
    valid = np.zeros((n_agents, n_cam), dtype=bool)
    for i, agent_views in enumerate(views):
        for j, view in enumerate(agent_views):
            if (view.height, view.width) != (h, w):  # the dataset usually resized already
                view = fit_view(view, (h, w), resize_hw=resize_hw)
            images[i, j] = view.image
            intrinsics[i, j] = view.intrinsic
            extrinsics[i, j] = view.cam_to_lidar
            valid[i, j] = True
    valid_t = torch.from_numpy(valid)
    images_t = normalize_images(torch.from_numpy(images))
    images_t[~valid_t] = 0.0
    return CameraBatch(images=images_t, intrinsics=torch.from_numpy(intrinsics),
                       cam_to_lidar=torch.from_numpy(extrinsics), valid=valid_t)


def collate(samples: list[CooperativeSample], *, image_hw: tuple[int, int] | None = None,
            resize_hw: tuple[int, int] | None = None) -> Batch:
    """B samples -> one :class:`Batch` (shapes in :mod:`bm2cp.data.sample`).

    Args:
        samples: at least one sample.
        image_hw: image size (H, W) of the batch; ``None`` = the size of the first camera image.
        resize_hw: resize size before the crop to ``image_hw`` (see :func:`~bm2cp.data.image_ops.fit_view`).
    """
    if not samples:
        raise ValueError("collate needs at least one sample")
    agents = [a for s in samples for a in s.agents]
    points = [_points_tensor(a, f"scenario {s.scenario} frame {s.timestamp} agent {a.agent_id}")
              for s in samples for a in s.agents]
    to_ego = torch.from_numpy(np.concatenate([np.asarray(s.to_ego).reshape(-1, 4, 4) for s in samples])
                              .astype(np.float32))
    return Batch(
        record_len=torch.tensor([s.num_agents for s in samples], dtype=torch.int64),
        to_ego=to_ego,
        points=points,
        cameras=_camera_batch(agents, image_hw, resize_hw),
        has_lidar=torch.tensor([a.has_lidar for a in agents], dtype=torch.bool),
        has_camera=torch.tensor([a.has_camera for a in agents], dtype=torch.bool),
        gt_boxes=[torch.from_numpy(np.asarray(s.gt_boxes, dtype=np.float32).reshape(-1, 7)) for s in samples],
        samples=list(samples),
        is_infrastructure=torch.tensor([a.is_infrastructure for a in agents], dtype=torch.bool),
        time_delay=torch.tensor([0 if k == 0 else s.time_delay for s in samples for k in range(s.num_agents)],
                                dtype=torch.int64),
    )


@dataclass(kw_only=True)
class Collator:
    """``collate`` with a fixed image size, for ``DataLoader(collate_fn=Collator(image_hw=...))``."""

    image_hw: tuple[int, int] | None = None
    resize_hw: tuple[int, int] | None = None

    def __call__(self, samples: list[CooperativeSample]) -> Batch:
        return collate(samples, image_hw=self.image_hw, resize_hw=self.resize_hw)
