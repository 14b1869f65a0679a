"""Project LiDAR points into cameras and keep the nearest one per feature pixel (vectorised scatter-min).

Mapping (paper appendix A): ``p_cam = E p_lidar`` with ``E = inv(cam_to_lidar) @ T_src_to_own`` (a nearby
agent's points first go through the pairwise transform into the camera owner's LiDAR frame), then
``(u, v) = (K p_cam)_{xy} / z_cam`` and the depth is ``z_cam`` (distance along the optical axis, the quantity
the depth bins discretise).

Which feature pixel a point falls into: the image pixel holding ``(u, v)`` is ``(floor(v + 0.5), floor(u + 0.5))``
(integer coordinates are pixel centres); points outside the ``H x W`` image or behind the camera
(``z_cam <= 0``) are dropped; the feature pixel is that image pixel divided by the encoder stride (integer
division), i.e. the ``stride x stride`` block of :mod:`bm2cp.models.camera.frustum`. A feature pixel's depth is
the minimum ``z_cam`` over all points falling into it (the nearest surface is the one the pixel sees; farther
points are occluded), and ``inf`` where no point falls.
"""

from __future__ import annotations

import torch


def project_min_depth(
    *,
    points: torch.Tensor,
    lidar_to_cam: torch.Tensor,
    intrinsics: torch.Tensor,
    image_size: tuple[int, int],
    feature_size: tuple[int, int],
    stride: int,
) -> torch.Tensor:
    """Nearest depth per feature pixel of each camera.

    Args:
        points: (N, >=3) points in the source LiDAR frame.
        lidar_to_cam: (M, 4, 4) source LiDAR frame -> OpenCV camera frame, one per camera.
        intrinsics: (M, 3, 3) pinhole matrices in pixels of the (resized) image.
        image_size: (H, W) of the image in pixels.
        feature_size: (h, w) of the depth head's feature map.
        stride: encoder stride (``h = ceil(H / stride)``).

    Returns:
        (M, h, w) float32 minimum depth in metres, ``inf`` where no point falls.
    """
    m = lidar_to_cam.shape[0]
    height, width = image_size
    h, w = feature_size
    out = torch.full((m * h * w,), float("inf"), dtype=torch.float32, device=lidar_to_cam.device)
    if points.shape[0] == 0 or m == 0:
        return out.view(m, h, w)
    n = points.shape[0]
    # One (M, 3, 4) projection K @ E[:3]: rows give (u z, v z, z) since the last row of K is (0, 0, 1).
    proj = intrinsics.to(lidar_to_cam.dtype) @ lidar_to_cam[:, :3, :]
    xyz = points[:, :3].to(proj.dtype)
    img = torch.einsum("mij,nj->mni", proj[:, :, :3], xyz) + proj[:, None, :, 3]  # (M, N, 3)
    z = img[..., 2].reshape(-1)
    front = torch.nonzero(z > 1e-6, as_tuple=False).reshape(-1)  # cull points behind each camera first
    img = img.reshape(-1, 3).index_select(0, front)
    z = z.index_select(0, front)
    col = torch.floor(img[:, 0] / z + 0.5)
    row = torch.floor(img[:, 1] / z + 0.5)
    ok = (col >= 0) & (col < width) & (row >= 0) & (row < height)
    cam_idx = torch.div(front, n, rounding_mode="floor")
    fi = (row.clamp(0, height - 1).long() // stride).clamp(max=h - 1)
    fj = (col.clamp(0, width - 1).long() // stride).clamp(max=w - 1)
    flat = (cam_idx * h + fi) * w + fj
    out.scatter_reduce_(0, flat[ok], z[ok].float(), reduce="amin", include_self=True)
    return out.view(m, h, w)
