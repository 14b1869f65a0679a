import numpy as np
import pytest
import torch

from bm2cp.data.image_ops import (IMAGENET_MEAN, IMAGENET_STD, denormalize_images, fit_view, normalize_images,
                                  resize_crop_intrinsic, resize_crop_view)
from bm2cp.data.types import CameraView


def project(k: np.ndarray, x: np.ndarray) -> np.ndarray:
    uvw = x @ k.T
    return uvw[:, :2] / uvw[:, 2:3]


def view_with_dot(hw=(120, 160), dot=(60.5, 40.5)) -> CameraView:
    """A black image with a white 4x4 block whose centre is the continuous pixel ``dot`` (u, v)."""
    image = np.zeros((*hw, 3), dtype=np.uint8)
    u0, v0 = int(dot[0] - 1.5), int(dot[1] - 1.5)  # pixels u0..u0+3 have their centroid at dot
    image[v0:v0 + 4, u0:u0 + 4] = 255
    k = np.array([[100.0, 0.0, 80.0], [0.0, 100.0, 60.0], [0.0, 0.0, 1.0]])
    return CameraView(name="camera0", image=image, intrinsic=k, cam_to_lidar=np.eye(4),
                      depth=np.arange(hw[0] * hw[1], dtype=np.float32).reshape(hw))


def centroid(image: np.ndarray) -> np.ndarray:
    w = image[..., 0].astype(np.float64)
    vv, uu = np.mgrid[: w.shape[0], : w.shape[1]]
    return np.array([(w * uu).sum() / w.sum(), (w * vv).sum() / w.sum()])


@pytest.mark.parametrize("resize_hw, crop", [((60, 80), None), ((60, 80), (12, 10, 40, 64)), ((240, 320), (40, 60, 96, 128)),
                                             ((90, 100), None)])
def test_projection_follows_resize_and_crop(resize_hw, crop):
    view = view_with_dot()
    # A 3D point (camera frame) projecting onto the dot's centre.
    x = np.array([[(60.5 - 80.0) / 100.0 * 7.0, (40.5 - 60.0) / 100.0 * 7.0, 7.0]])
    np.testing.assert_allclose(project(view.intrinsic, x), [[60.5, 40.5]], atol=1e-12)
    out = resize_crop_view(view, resize_hw=resize_hw, crop_box=crop)
    h, w = (crop[2], crop[3]) if crop else resize_hw
    assert out.image.shape == (h, w, 3) and out.image.dtype == np.uint8 and out.depth.shape == (h, w)
    sx, sy = resize_hw[1] / 160, resize_hw[0] / 120
    top, left = (crop[0], crop[1]) if crop else (0, 0)
    uv = project(out.intrinsic, x)[0]
    # Same pixel up to scale: pixel centres follow (u' + 0.5) = s (u + 0.5), minus the crop offset.
    np.testing.assert_allclose(uv, [sx * 61.0 - 0.5 - left, sy * 41.0 - 0.5 - top], atol=1e-9)
    # And the image content agrees: the dot's centroid is where the new intrinsic projects the point.
    np.testing.assert_allclose(centroid(out.image), uv, atol=0.05 * max(1.0, 1 / sx))
    np.testing.assert_array_equal(out.cam_to_lidar, view.cam_to_lidar)
    assert set(np.unique(out.depth)) <= set(np.unique(view.depth))  # nearest: no blended depth


def test_intrinsic_formula_identity_and_composition():
    k = np.array([[335.64, 0, 400.0], [0, 335.64, 300.0], [0, 0, 1]])
    np.testing.assert_allclose(resize_crop_intrinsic(k, src_hw=(600, 800), resize_hw=(600, 800)), k)
    half = resize_crop_intrinsic(k, src_hw=(600, 800), resize_hw=(300, 400))
    np.testing.assert_allclose(half, [[167.82, 0, 199.75], [0, 167.82, 149.75], [0, 0, 1]])
    back = resize_crop_intrinsic(half, src_hw=(300, 400), resize_hw=(600, 800))
    np.testing.assert_allclose(back, k, atol=1e-12)


def test_fit_view_crops_bottom_centre_and_rejects_bigger_output():
    view = view_with_dot()
    same = fit_view(view, (120, 160))
    assert same is view
    out = fit_view(view, (48, 64), resize_hw=(60, 80))
    ref = resize_crop_view(view, resize_hw=(60, 80), crop_box=(12, 8, 48, 64))
    np.testing.assert_array_equal(out.image, ref.image)
    np.testing.assert_allclose(out.intrinsic, ref.intrinsic)
    with pytest.raises(ValueError, match="larger"):
        fit_view(view, (70, 80), resize_hw=(60, 80))
    with pytest.raises(ValueError, match="not inside"):
        resize_crop_view(view, resize_hw=(60, 80), crop_box=(30, 0, 40, 80))
    no_depth = CameraView(name="c", image=view.image, intrinsic=view.intrinsic, cam_to_lidar=np.eye(4))
    assert fit_view(no_depth, (30, 40)).depth is None


def test_normalize_and_back():
    img = np.zeros((2, 4, 5, 3), dtype=np.uint8)
    img[0, 1, 2] = (255, 0, 128)
    t = normalize_images(img)
    assert t.shape == (2, 3, 4, 5) and t.dtype == torch.float32
    assert t[0, 0, 1, 2].item() == pytest.approx((1.0 - IMAGENET_MEAN[0]) / IMAGENET_STD[0], rel=1e-6)
    assert t[1, 2, 0, 0].item() == pytest.approx(-IMAGENET_MEAN[2] / IMAGENET_STD[2], rel=1e-6)
    np.testing.assert_array_equal(denormalize_images(t).numpy(), img)
    with pytest.raises(ValueError, match="uint8"):
        normalize_images(img.astype(np.float32))
