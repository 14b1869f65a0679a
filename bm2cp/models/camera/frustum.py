"""Frustum geometry of the camera branch: feature-pixel rays, depth bins, and their points in a LiDAR frame.

Pixel convention (OpenCV): integer pixel coordinates are pixel centres, so image pixel ``(r, c)`` covers the
continuous square ``[c - 0.5, c + 0.5) x [r - 0.5, r + 0.5)``. With an encoder of stride ``s``, feature pixel
``(i, j)`` stands for the ``s x s`` block of image pixels ``rows s*i .. s*i + s - 1, cols s*j .. s*j + s - 1``,
whose centre is ``u = s*j + (s - 1) / 2``, ``v = s*i + (s - 1) / 2``. The same block is what
:mod:`bm2cp.models.depth.projection` assigns a LiDAR point to, so lifting and projected depth agree.

The intrinsics are those of the resized image (``CameraBatch.intrinsics``), so the rays cover the whole field of
view (the authors' release kept the original intrinsics after resizing, see REFERENCES.md section 6).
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
