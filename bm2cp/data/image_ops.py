"""Camera image preprocessing: resize (+ crop) to the model's input size with the matching intrinsic, normalisation.

Pixel convention: integer pixel indices name pixel *centres* (OpenCV), the image covers ``[-0.5, W - 0.5]``.
The resampler (Pillow) is centre-aligned, so resizing ``W -> W'`` maps ``u + 0.5 -> s (u + 0.5)`` with
``s = W' / W``, and cropping at ``(top, left)`` subtracts the offset. The intrinsic becomes ``K' = A @ K`` with
``A = [[sx, 0, (sx - 1) / 2 - left], [0, sy, (sy - 1) / 2 - top], [0, 0, 1]]``: a 3D point projects to the same
place of the scene before and after (the field's ``K * s``, as in the LSS and BM2CP image pipelines, drops the
half-pixel term; forgetting ``K'`` altogether is a bug of some releases). Depth maps are resized with nearest
neighbour so that no depth is blended across an object edge.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import torch
from PIL import Image

from bm2cp.data.types import CameraView

#: ImageNet statistics of the pretrained image encoders used by the field (RGB, images scaled to [0, 1]).
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


def resize_crop_intrinsic(
    intrinsic: np.ndarray, *, src_hw: tuple[int, int], resize_hw: tuple[int, int], crop_top_left: tuple[int, int] = (0, 0)
) -> np.ndarray:
    """(3, 3) intrinsic of an image of size ``src_hw`` resized to ``resize_hw`` then cropped at ``(top, left)``."""
    sy = resize_hw[0] / src_hw[0]
    sx = resize_hw[1] / src_hw[1]
    top, left = crop_top_left
    a = np.array([[sx, 0.0, (sx - 1.0) / 2.0 - left], [0.0, sy, (sy - 1.0) / 2.0 - top], [0.0, 0.0, 1.0]])
    return a @ np.asarray(intrinsic, dtype=np.float64)


def _check_crop(resize_hw: tuple[int, int], crop_box: tuple[int, int, int, int]) -> None:
    top, left, h, w = crop_box
    if h <= 0 or w <= 0 or top < 0 or left < 0 or top + h > resize_hw[0] or left + w > resize_hw[1]:
        raise ValueError(f"crop box (top, left, h, w) = {crop_box} is not inside the resized image {resize_hw}")


def resize_crop_array(array: np.ndarray, *, resize_hw: tuple[int, int], crop_box: tuple[int, int, int, int] | None,
                      nearest: bool = False) -> np.ndarray:
    """Resize an (H, W, 3) uint8 image (bilinear, antialiased) or an (H, W) float32 map (nearest) and crop it."""
    h, w = int(resize_hw[0]), int(resize_hw[1])
    if array.shape[:2] != (h, w):
        resample = Image.Resampling.NEAREST if nearest else Image.Resampling.BILINEAR
        array = np.asarray(Image.fromarray(array).resize((w, h), resample=resample))
    if crop_box is not None:
        _check_crop((h, w), crop_box)
        top, left, ch, cw = crop_box
        array = array[top:top + ch, left:left + cw]
    return np.ascontiguousarray(array)


def resize_crop_view(view: CameraView, *, resize_hw: tuple[int, int],
                     crop_box: tuple[int, int, int, int] | None = None) -> CameraView:
    """A new view: image (and depth) resized to ``resize_hw``, cropped to ``crop_box = (top, left, h, w)`` of the
    resized image, with the updated intrinsic. ``cam_to_lidar`` is unchanged (the camera does not move)."""
    crop_tl = (0, 0) if crop_box is None else (int(crop_box[0]), int(crop_box[1]))
    intrinsic = resize_crop_intrinsic(view.intrinsic, src_hw=(view.height, view.width), resize_hw=resize_hw,
                                      crop_top_left=crop_tl)
    image = resize_crop_array(view.image, resize_hw=resize_hw, crop_box=crop_box)
    depth = None
    if view.depth is not None:
        depth = resize_crop_array(view.depth.astype(np.float32), resize_hw=resize_hw, crop_box=crop_box, nearest=True)
    return dataclasses.replace(view, image=image, intrinsic=intrinsic, depth=depth)


def fit_view(view: CameraView, out_hw: tuple[int, int], *, resize_hw: tuple[int, int] | None = None) -> CameraView:
    """Resize to ``resize_hw`` (default ``out_hw``), then crop an ``out_hw`` window: bottom-aligned (the sky at the
    top carries the least), centred horizontally. ``view`` is returned unchanged when it already has ``out_hw``."""
    out_hw = (int(out_hw[0]), int(out_hw[1]))
    resize_hw = out_hw if resize_hw is None else (int(resize_hw[0]), int(resize_hw[1]))
    if (view.height, view.width) == out_hw == resize_hw:
        return view
    if out_hw[0] > resize_hw[0] or out_hw[1] > resize_hw[1]:
        raise ValueError(f"output size {out_hw} is larger than the resize size {resize_hw}")
    crop = None
    if out_hw != resize_hw:
        crop = (resize_hw[0] - out_hw[0], (resize_hw[1] - out_hw[1]) // 2, out_hw[0], out_hw[1])
    return resize_crop_view(view, resize_hw=resize_hw, crop_box=crop)


def normalize_images(images: np.ndarray | torch.Tensor) -> torch.Tensor:
    """(..., H, W, 3) uint8 RGB -> (..., 3, H, W) float32, scaled to [0, 1] and ImageNet-normalised."""
    t = torch.as_tensor(images)
    if t.dtype != torch.uint8 or t.shape[-1] != 3:
        raise ValueError(f"expected (..., H, W, 3) uint8 images, got {tuple(t.shape)} {t.dtype}")
    # (x / 255 - mean) / std as one multiply-add in the contiguous channels-last layout, then one transpose copy:
    # strided arithmetic on the channels-first view is several times slower.
    std = torch.tensor(IMAGENET_STD, dtype=torch.float32, device=t.device)
    mean = torch.tensor(IMAGENET_MEAN, dtype=torch.float32, device=t.device)
    t = t.to(torch.float32).mul_(1.0 / (255.0 * std)).sub_(mean / std)
    return t.movedim(-1, -3).contiguous()


def denormalize_images(images: torch.Tensor) -> torch.Tensor:
    """Inverse of :func:`normalize_images`: (..., 3, H, W) float -> (..., H, W, 3) uint8 (for pictures)."""
    mean = torch.tensor(IMAGENET_MEAN, dtype=images.dtype, device=images.device).view(3, 1, 1)
    std = torch.tensor(IMAGENET_STD, dtype=images.dtype, device=images.device).view(3, 1, 1)
    return ((images * std + mean).clamp(0, 1) * 255.0).round().to(torch.uint8).movedim(-3, -1)
