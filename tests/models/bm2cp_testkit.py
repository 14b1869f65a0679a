"""Hand-made cooperative scenes for the BM2CP tests (tiny images, lite grid, seeded)."""

from __future__ import annotations

import math

import torch

from bm2cp.data.sample import Batch, CameraBatch
from bm2cp.models.parts import BEVGridSpec

LITE_GRID = BEVGridSpec(pc_range=(-51.2, -25.6, -3.0, 51.2, 25.6, 1.0), voxel_size=(0.8, 0.8, 4.0))

#: OpenCV camera axes (x right, y down, z forward) -> LiDAR axes (x forward, y left, z up) for a front camera.
FRONT = torch.tensor([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


def yaw_matrix(yaw: float) -> torch.Tensor:
    c, s = math.cos(yaw), math.sin(yaw)
    return torch.tensor([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def pose(x: float, y: float, yaw: float, z: float = 0.0) -> torch.Tensor:
    t = torch.eye(4)
    t[:3, :3] = yaw_matrix(yaw)
    t[:3, 3] = torch.tensor([x, y, z])
    return t


def camera_rig(num_agents: int, num_cams: int, *, height: int = 32, width: int = 48, focal: float = 24.0):
    """Intrinsics (A, N, 3, 3) and cam_to_lidar (A, N, 4, 4): camera n looks at yaw n * 2 pi / N, 1.5 m high."""
    k = torch.tensor([[focal, 0.0, (width - 1) / 2], [0.0, focal, (height - 1) / 2], [0.0, 0.0, 1.0]])
    intr = k.expand(num_agents, num_cams, 3, 3).clone()
    c2l = torch.eye(4).repeat(num_agents, num_cams, 1, 1)
    for n in range(num_cams):
        c2l[:, n, :3, :3] = yaw_matrix(2 * math.pi * n / num_cams) @ FRONT
        c2l[:, n, 2, 3] = 1.5
    return intr, c2l


def pixel_ray_point(intr: torch.Tensor, c2l: torch.Tensor, u: float, v: float, depth: float) -> torch.Tensor:
    """(3,) LiDAR-frame point at optical depth ``depth`` on the ray of image pixel (u, v)."""
    cam = torch.linalg.solve(intr.double(), torch.tensor([u, v, 1.0], dtype=torch.float64)) * depth
    return (c2l.double()[:3, :3] @ cam + c2l.double()[:3, 3]).float()


def random_points(n: int, *, seed: int, extent: float = 30.0) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    xyz = (torch.rand(n, 3, generator=g) - 0.5) * torch.tensor([2 * extent, extent, 2.0]) - torch.tensor([0, 0, 1.0])
    return torch.cat([xyz, torch.rand(n, 1, generator=g)], dim=1)


def make_batch(
    *,
    record_len: tuple[int, ...] = (3,),
    num_cams: int = 2,
    height: int = 32,
    width: int = 48,
    lidar: list[bool] | None = None,
    camera: list[bool] | None = None,
    num_points: int = 1500,
    seed: int = 0,
    gt_per_sample: int = 2,
) -> Batch:
    """A seeded batch; ``lidar`` / ``camera`` give per-agent sensor availability (default: all present)."""
    a_tot = sum(record_len)
    lidar = [True] * a_tot if lidar is None else lidar
    camera = [True] * a_tot if camera is None else camera
    g = torch.Generator().manual_seed(seed)
    to_ego = torch.eye(4).repeat(a_tot, 1, 1)
    start = 0
    for n in record_len:
        for j in range(1, n):
            to_ego[start + j] = pose(4.0 * j, (-1.0) ** j * 3.0, 0.2 * j)
        start += n
    points = [random_points(num_points, seed=seed * 100 + a) if lidar[a] else None for a in range(a_tot)]
    intr, c2l = camera_rig(a_tot, num_cams, height=height, width=width)
    has_cam = torch.tensor(camera)
    cams = None
    if has_cam.any():
        valid = has_cam[:, None].expand(a_tot, num_cams).clone()
        images = torch.randn(a_tot, num_cams, 3, height, width, generator=g) * valid[..., None, None, None]
        cams = CameraBatch(images=images, intrinsics=intr, cam_to_lidar=c2l, valid=valid)
    gts = []
    for _ in record_len:
        xy = (torch.rand(gt_per_sample, 2, generator=g) - 0.5) * torch.tensor([40.0, 20.0])
        gts.append(torch.cat([xy, torch.full((gt_per_sample, 1), -1.0), torch.tensor([[3.9, 1.6, 1.56]]).expand(gt_per_sample, 3),
                              torch.rand(gt_per_sample, 1, generator=g)], dim=1))
    return Batch(
        record_len=torch.tensor(record_len),
        to_ego=to_ego,
        points=points,
        cameras=cams,
        has_lidar=torch.tensor(lidar),
        has_camera=has_cam,
        gt_boxes=gts,
    )
