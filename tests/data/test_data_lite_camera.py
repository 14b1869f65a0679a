"""The lite experiments' camera preprocessing keeps the aspect (fx == fy) and the image content under each
projected point; the experiment data section reads ``resize_size`` and ``sensor_dropout`` strictly."""

from pathlib import Path

import numpy as np
import pytest
import yaml

import bm2cp
from bm2cp.data.image_ops import fit_view
from bm2cp.data.sensors import SensorDropoutConfig
from bm2cp.data.types import CameraView
from bm2cp.engine.experiment import load_experiment
from bm2cp.errors import ConfigError

CONFIGS = Path(bm2cp.__file__).parent / "configs"
LITE = sorted((CONFIGS / "experiments").glob("lite-*.yaml"))


def _sim_camera(dataset: str) -> tuple[tuple[int, int], float]:
    """(H, W) and focal of the first camera of the simulator preset that writes ``dataset``."""
    cam = yaml.safe_load((CONFIGS / "sim" / f"{dataset}.yaml").read_text())["cameras"][0]
    return (int(cam["height"]), int(cam["width"])), float(cam["focal"])


def _sim_view(hw: tuple[int, int], focal: float, seed: int = 0) -> CameraView:
    h, w = hw
    k = np.array([[focal, 0.0, w / 2], [0.0, focal, h / 2], [0.0, 0.0, 1.0]])
    rng = np.random.default_rng(seed)
    return CameraView(name="camera0", image=rng.integers(0, 256, (h, w, 3), dtype=np.uint8), intrinsic=k,
                      cam_to_lidar=np.eye(4), depth=rng.uniform(1, 50, (h, w)).astype(np.float32))


@pytest.mark.parametrize("path", LITE, ids=[p.stem for p in LITE])
def test_lite_camera_input_keeps_aspect_and_content(path):
    data = load_experiment(path).data
    sim_hw, focal = _sim_camera(data.name)
    view = _sim_view(sim_hw, focal)
    resize = None if data.resize_size is None else tuple(data.resize_size)
    out = fit_view(view, tuple(data.image_size), resize_hw=resize)
    assert out.image.shape[:2] == tuple(data.image_size)
    assert out.intrinsic[0, 0] == pytest.approx(out.intrinsic[1, 1])
    scale = out.intrinsic[0, 0] / focal
    rng = np.random.default_rng(1)
    hits = 0
    for _ in range(200):  # 3-D points through source pixel centres, at random depths
        u, v = int(rng.integers(0, sim_hw[1])), int(rng.integers(0, sim_hw[0]))
        x = np.linalg.solve(view.intrinsic, [u, v, 1.0]) * rng.uniform(2, 50)
        p = out.intrinsic @ x
        u2, v2 = p[0] / p[2], p[1] / p[2]
        if not (0 <= round(u2) < out.width and 0 <= round(v2) < out.height):
            continue
        hits += 1
        if scale == 1.0:  # not resized: lands on a pixel centre that holds the source pixel
            assert abs(u2 - round(u2)) < 1e-6 and abs(v2 - round(v2)) < 1e-6
            np.testing.assert_array_equal(out.image[round(v2), round(u2)], view.image[v, u])
            assert out.depth[round(v2), round(u2)] == view.depth[v, u]
        else:  # resized: the point moves with the pixel grid, (u + 0.5) * scale - 0.5 less the crop offset
            top = round(sim_hw[0] * scale) - out.height  # bottom-aligned crop
            assert u2 == pytest.approx((u + 0.5) * scale - 0.5, abs=1e-6)
            assert v2 == pytest.approx((v + 0.5) * scale - 0.5 - top, abs=1e-6)
    assert hits > 100  # most of the image is kept


def test_resize_size_and_sensor_dropout_are_strict(tmp_path):
    path = LITE[0]
    cfg = load_experiment(path, ["data.sensor_dropout={lidar_prob: 0.2, camera_prob: 0.3, include_ego: false}"])
    assert cfg.data.sensor_dropout == SensorDropoutConfig(lidar_prob=0.2, camera_prob=0.3, include_ego=False)
    assert load_experiment(path).data.sensor_dropout is None  # off by default
    with pytest.raises(ConfigError, match="lidar_drop"):
        load_experiment(path, ["data.sensor_dropout={lidar_drop: 0.2}"])
    with pytest.raises(ConfigError, match="resize_size"):
        load_experiment(path, ["data.resize_size=[100, 256]"])
