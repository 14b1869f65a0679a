"""Global data augmentation of a cooperative sample: flip of y, rotation about z, uniform scaling.

One similarity transform ``G = S(s) @ Rz(theta) @ F`` (``F = diag(1, -1, 1)`` or the identity) is drawn per sample
and applied to *every* agent in its own LiDAR frame:

- points ``p <- G p``; own boxes and GT boxes: centre ``c <- G c``, sizes ``* s``, yaw ``-> theta -/+ yaw``;
- camera extrinsics ``cam_to_lidar <- G @ cam_to_lidar`` (images, intrinsics and depth maps are untouched);
- pairwise transforms ``to_ego <- G @ to_ego @ inv(G)``; LiDAR poses ``lidar_pose <- lidar_pose @ inv(G)`` (the
  world frame itself is not augmented, so ``vehicle_pose``, body -> world, is unchanged).

Why this is consistent (also for a flip, det G = -1, and for a scale): each agent's augmented frame is the image of
its old frame under the same map ``G``. A collaborator point ``p`` lands in the ego frame at ``T p`` before; after,
``(G T G^-1)(G p) = G (T p)``, the augmented ego-frame position of the same point, so what lies inside a box stays
inside it everywhere. Camera projection is unchanged: a point ``X' = G X`` maps to camera coordinates
``(G C)^-1 X' = C^-1 X``, so every pixel and depth (camera frame, metres of the *unscaled* camera) keep their
meaning, and lifting a pixel at depth d with ``G C`` gives ``G`` of the old lifted point. Poses stay consistent:
``inv(P_e G^-1) (P_i G^-1) = G inv(P_e) P_i G^-1``. Consumers must therefore invert ``cam_to_lidar``, ``to_ego``
and poses with a general matrix inverse, never as ``R^T`` (they may be scaled or mirrored).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from bm2cp.config import ranged
from bm2cp.data.sample import CooperativeSample
from bm2cp.data.types import AgentFrame, CameraView
from bm2cp.errors import ConfigError


@dataclass(kw_only=True)
class AugmentConfig:
    """Ranges of the global augmentation (the field's PointPillars defaults).

    Attributes:
        flip_prob: probability of mirroring the y axis (left/right flip).
        rotation_deg: rotation about z drawn uniformly in ``[-rotation_deg, rotation_deg]`` degrees.
        scale_range: uniform scale drawn in ``[low, high]``.
    """

    flip_prob: float = ranged(0.5, ge=0.0, le=1.0)
    rotation_deg: float = ranged(45.0, ge=0.0, le=180.0)
    scale_range: tuple[float, float] = ranged((0.95, 1.05), gt=0.0, le=10.0)

    def __post_init__(self) -> None:
        if not 0.0 <= self.flip_prob <= 1.0:
            raise ConfigError(f"augment.flip_prob: {self.flip_prob} is not in [0, 1]")
        if self.rotation_deg < 0:
            raise ConfigError(f"augment.rotation_deg: {self.rotation_deg} is negative")
        low, high = self.scale_range
        if not 0.0 < low <= high:
            raise ConfigError(f"augment.scale_range: {self.scale_range} is not 0 < low <= high")


def similarity_matrix(*, flip: bool, rotation: float, scale: float) -> np.ndarray:
    """4x4 ``G = S(scale) @ Rz(rotation) @ F(flip)``; rotation in radians, F mirrors y."""
    c, s = math.cos(rotation), math.sin(rotation)
    g = np.eye(4)
    g[:2, :2] = [[c, -s], [s, c]]
    if flip:
        g[:3, 1] *= -1.0
    g[:3, :3] *= scale
    return g


def sample_augmentation(config: AugmentConfig, rng: np.random.Generator) -> np.ndarray:
    """Draw one ``G`` (4x4 float64) from ``config`` with ``rng``."""
    flip = bool(rng.random() < config.flip_prob)
    rotation = math.radians(float(rng.uniform(-config.rotation_deg, config.rotation_deg)))
    scale = float(rng.uniform(*config.scale_range))
    return similarity_matrix(flip=flip, rotation=rotation, scale=scale)


def covering_range(pc_range: tuple[float, ...], config: AugmentConfig) -> tuple[float, ...]:
    """The axis-aligned range holding every point that some ``G`` drawn from ``config`` maps into ``pc_range``.

    A box whose corners all land inside ``pc_range`` after augmentation has all its corners inside this range
    before it, so a label filter on this range loses nothing that the final ``pc_range`` filter (after the
    augmentation) would keep. x, y: the rectangle's corners under ``Rz(-theta)`` for theta in
    ``[-rotation_deg, rotation_deg]`` (extremes at the ends or where a coordinate's derivative vanishes),
    mirrored in y when a flip can be drawn, divided by the scales; z: divided by the scales.
    """
    x0, y0, z0, x1, y1, z1 = (float(v) for v in pc_range)
    t = math.radians(config.rotation_deg)
    corners = np.array([[x0, y0], [x0, y1], [x1, y0], [x1, y1]])
    angles = [-t, t]
    for cx, cy in corners:  # d/dtheta of x and of y under Rz(-theta) vanish at these angles (mod pi)
        for base in (math.atan2(cy, cx), math.atan2(-cx, cy)):
            for k in range(-2, 3):
                a = base + k * math.pi
                if -t <= a <= t:
                    angles.append(a)
    pts = []
    for a in angles:  # preimage under Rz(a): rotate by -a
        c, s_ = math.cos(a), math.sin(a)
        pts.append(corners @ np.array([[c, -s_], [s_, c]]))
    xy = np.concatenate(pts)
    if config.flip_prob > 0:
        xy = np.concatenate([xy, xy * [1.0, -1.0]])
    scales = [1.0 / config.scale_range[0], 1.0 / config.scale_range[1]]
    out_lo = [min(float(xy[:, k].min()) * q for q in scales) for k in range(2)]
    out_hi = [max(float(xy[:, k].max()) * q for q in scales) for k in range(2)]
    z_lo, z_hi = min(z0 * q for q in scales), max(z1 * q for q in scales)
    return (out_lo[0], out_lo[1], z_lo, out_hi[0], out_hi[1], z_hi)


def _scale_of(g: np.ndarray) -> float:
    """Uniform scale of a similarity's 3x3 part."""
    return float(np.cbrt(abs(np.linalg.det(g[:3, :3]))))


def transform_boxes_similarity(boxes: np.ndarray, g: np.ndarray) -> np.ndarray:
    """Boxes (N, 7) ``(x, y, z, l, w, h, yaw)`` under a similarity ``g`` whose z axis maps to +z.

    The heading vector ``(cos yaw, sin yaw, 0)`` is mapped by ``g`` (a mirror reverses the yaw's sense); sizes are
    multiplied by the scale. A mirrored box is the same box: its corner set is symmetric about its own x-z plane.
    """
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 7)
    scale = _scale_of(g)
    out = boxes.copy()
    out[:, :3] = boxes[:, :3] @ g[:3, :3].T + g[:3, 3]
    out[:, 3:6] = boxes[:, 3:6] * scale
    heading = np.stack([np.cos(boxes[:, 6]), np.sin(boxes[:, 6])], axis=1) @ g[:2, :2].T
    out[:, 6] = np.arctan2(heading[:, 1], heading[:, 0])
    return out


def _affine(xyz: np.ndarray, g: np.ndarray) -> np.ndarray:
    """(N, 3) points under a 4x4 ``g`` in float64. einsum stays single-threaded: a BLAS matmul of this thin shape
    spins up threads that, in DataLoader workers on a busy CPU, cost 10x more than the arithmetic."""
    return np.einsum("nj,ij->ni", xyz.astype(np.float64), g[:3, :3]) + g[:3, 3]


def _augment_camera(view: CameraView, g: np.ndarray) -> CameraView:
    return dataclasses.replace(view, cam_to_lidar=g @ view.cam_to_lidar)


def _augment_agent(agent: AgentFrame, g: np.ndarray, g_inv: np.ndarray) -> AgentFrame:
    points = agent.points
    if points is not None:
        points = points.copy()
        points[:, :3] = _affine(points[:, :3], g)
    cameras = None if agent.cameras is None else [_augment_camera(v, g) for v in agent.cameras]
    return dataclasses.replace(
        agent,
        points=points,
        cameras=cameras,
        boxes=transform_boxes_similarity(agent.boxes, g),
        lidar_pose=agent.lidar_pose @ g_inv,
    )


def apply_augmentation(sample: CooperativeSample, g: np.ndarray) -> CooperativeSample:
    """A new sample with ``g`` applied to every agent (own frame), the GT and the pairwise transforms.

    ``sample.augmentation`` becomes ``g @ sample.augmentation`` so that repeated application composes. The input
    sample is not modified.
    """
    g = np.asarray(g, dtype=np.float64)
    if g.shape != (4, 4):
        raise ValueError(f"augmentation must be a 4x4 matrix, got shape {g.shape}")
    g_inv = np.linalg.inv(g)
    return dataclasses.replace(
        sample,
        agents=[_augment_agent(a, g, g_inv) for a in sample.agents],
        to_ego=g @ sample.to_ego @ g_inv,
        to_ego_clean=g @ sample.to_ego_clean @ g_inv,
        gt_boxes=transform_boxes_similarity(sample.gt_boxes, g),
        augmentation=g @ sample.augmentation,
    )


@dataclass(kw_only=True)
class Augmenter:
    """Draws and applies one global augmentation per sample; picklable (holds only its config)."""

    config: AugmentConfig

    def __call__(self, sample: CooperativeSample, rng: np.random.Generator) -> CooperativeSample:
        return apply_augmentation(sample, sample_augmentation(self.config, rng))
