"""Frustum geometry of the camera branch: feature-pixel rays, depth bins, and their points in a LiDAR frame.

Pixel convention (OpenCV): integer pixel coordinates are pixel centres, so image pixel ``(r, c)`` covers the
continuous square ``[c - 0.5, c + 0.5) x [r - 0.5, r + 0.5)``. With an encoder of stride ``s``, feature pixel
``(i, j)`` stands for the ``s x s`` block of image pixels ``rows s*i .. s*i + s - 1, cols s*j .. s*j + s - 1``,
whose centre is ``u = s*j + (s - 1) / 2``, ``v = s*i + (s - 1) / 2``. The same block is what
:mod:`bm2cp.models.depth.projection` assigns a LiDAR point to, so lifting and projected depth agree.

The intrinsics are those of the resized image (``CameraBatch.intrinsics``), so the rays cover the whole field of
view (the authors' BM2CP release, github.com/byzhaoAI/BM2CP, kept the original intrinsics after resizing, so its
lifted rays cover only the top-left part of the image).
"""

from __future__ import annotations

import torch


def feature_pixel_centres(h: int, w: int, stride: int, *, device: torch.device, dtype: torch.dtype) -> torch.Tensor:
    """(h, w, 2) image coordinates ``(u, v)`` of the centre of each feature pixel's block (see module doc)."""
    off = (stride - 1) / 2.0
    v = torch.arange(h, device=device, dtype=dtype) * stride + off
    u = torch.arange(w, device=device, dtype=dtype) * stride + off
    vv, uu = torch.meshgrid(v, u, indexing="ij")
    return torch.stack([uu, vv], dim=-1)


def frustum_points(
    *,
    intrinsics: torch.Tensor,
    cam_to_lidar: torch.Tensor,
    depths: torch.Tensor,
    h: int,
    w: int,
    stride: int,
) -> torch.Tensor:
    """3-D points of every (camera, depth bin, feature pixel) in each camera's LiDAR frame.

    Args:
        intrinsics: (M, 3, 3) pinhole matrices in pixels of the resized image.
        cam_to_lidar: (M, 4, 4) OpenCV camera -> LiDAR frame.
        depths: (D,) depth of each bin along the optical axis, metres.
        h, w, stride: feature map size and encoder stride.

    Returns:
        (M, D, h, w, 3) points ``(x, y, z)`` in the LiDAR frame of the camera's agent.
    """
    dtype = intrinsics.dtype
    uv = feature_pixel_centres(h, w, stride, device=intrinsics.device, dtype=dtype)  # (h, w, 2)
    ones = torch.ones_like(uv[..., :1])
    pix = torch.cat([uv, ones], dim=-1)  # (h, w, 3) homogeneous pixel
    rays = torch.einsum("mij,hwj->mhwi", torch.linalg.inv(intrinsics), pix)  # (M, h, w, 3) with z = 1
    # R (d ray) + t = d (R ray) + t: rotate the h x w rays once, then scale by every bin depth.
    rays = torch.einsum("mij,mhwj->mhwi", cam_to_lidar[:, :3, :3].to(dtype), rays)
    trans = cam_to_lidar[:, None, None, None, :3, 3].to(dtype)
    return rays[:, None] * depths.to(dtype)[None, :, None, None, None] + trans


def frustum_coverage(
    *,
    intrinsics: torch.Tensor,
    cam_to_lidar: torch.Tensor,
    image_size: tuple[int, int],
    depth_range: tuple[float, float],
    cell_centres: torch.Tensor,
    z_range: tuple[float, float],
) -> torch.Tensor:
    """Which BEV cells each camera sees: the cell centre's vertical segment meets the camera's viewing frustum.

    The frustum is the convex solid of points with optical depth in ``depth_range`` whose projection lies on the
    image (``-0.5 <= u <= W - 0.5``, ``-0.5 <= v <= H - 0.5``, the pixel squares of the module doc); it is the
    intersection of six half-spaces, so clipping the segment ``(x, y, z_range[0]) .. (x, y, z_range[1])``
    against each (Cyrus-Beck) is exact. Geometry only: no depth prediction enters.

    Args:
        intrinsics: (M, 3, 3) pinhole matrices in pixels of the ``image_size = (H, W)`` image.
        cam_to_lidar: (M, 4, 4) OpenCV camera -> LiDAR frame.
        depth_range: ``(d_min, d_max)`` optical depth in metres.
        cell_centres: (N, 2) cell centres ``(x, y)`` in the LiDAR frame.
        z_range: z extent of the cells in the LiDAR frame.

    Returns:
        (M, N) bool.
    """
    k = intrinsics.double()
    height, width = image_size
    d_min, d_max = depth_range
    zero = torch.zeros_like(k[:, 0])
    depth = zero.clone()
    depth[:, 2] = 1.0
    # Half-spaces n . p_cam + c >= 0 in camera coordinates, each (M, 3) normal with (M,) offset.
    normals = torch.stack([depth, -depth, k[:, 0] + 0.5 * depth, (width - 0.5) * depth - k[:, 0],
                           k[:, 1] + 0.5 * depth, (height - 0.5) * depth - k[:, 1]], dim=1)  # (M, 6, 3)
    offsets = torch.tensor([-d_min, d_max, 0.0, 0.0, 0.0, 0.0], dtype=k.dtype, device=k.device).expand(k.shape[0], 6)
    # p_cam = R^T (p - t)  =>  n . p_cam + c = (R n) . p + (c - (R n) . t).
    rot, trans = cam_to_lidar[:, :3, :3].double(), cam_to_lidar[:, :3, 3].double()
    n_l = torch.einsum("mij,mkj->mki", rot, normals)  # (M, 6, 3)
    c_l = offsets - torch.einsum("mki,mi->mk", n_l, trans)
    xy = cell_centres.double().to(k.device)
    # Along the segment p(s) = (x, y, z_lo) + s (0, 0, z_hi - z_lo), s in [0, 1]: f(s) = f0 + s g.
    f0 = torch.einsum("mki,ni->mnk", n_l[..., :2], xy) + (c_l + n_l[..., 2] * z_range[0])[:, None]
    g = (n_l[..., 2] * (z_range[1] - z_range[0]))[:, None].expand_as(f0)
    root = -f0 / torch.where(g == 0, torch.ones_like(g), g)
    s_lo = torch.where(g > 0, root, torch.zeros_like(root)).amax(dim=-1).clamp(min=0.0)
    s_hi = torch.where(g < 0, root, torch.ones_like(root)).amin(dim=-1).clamp(max=1.0)
    parallel_ok = torch.where(g == 0, f0 >= 0, torch.ones_like(f0, dtype=torch.bool)).all(dim=-1)
    return parallel_ok & (s_lo <= s_hi)
