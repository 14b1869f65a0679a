import itertools

import pytest
import torch

from bm2cp.models.camera.lss import BM2CPCameraFeatures
from bm2cp.models.parts import CellModality
from bm2cp.models.zoo import build_model
from bm2cp_testkit import make_batch

TINY = {"camera": {"widths": [8, 16, 16], "head_channels": 16, "num_bins": 12, "depth_loss_weight": 1.0},
        "modal": {"token_grid": [4, 8]}}
SENSORS = {"lidar": (True, False), "camera": (False, True), "both": (True, True)}


@pytest.fixture(scope="module")
def model():
    torch.manual_seed(0)
    return build_model("bm2cp", TINY)


def _grad_norm(module):
    return sum(float(p.grad.abs().sum()) for p in module.parameters() if p.grad is not None)


@pytest.mark.parametrize("ego,nearby", list(itertools.product(SENSORS, SENSORS)))
def test_forward_backward_with_every_missing_sensor_combination(model, ego, nearby):
    lidar = [SENSORS[ego][0]] + [SENSORS[nearby][0]] * 2
    camera = [SENSORS[ego][1]] + [SENSORS[nearby][1]] * 2
    batch = make_batch(record_len=(3,), lidar=lidar, camera=camera, num_points=800, seed=7)
    model.train()
    model.zero_grad()
    out = model(batch)
    loss = model.loss(out, batch)
    assert torch.isfinite(loss.total) and "depth" in loss.terms
    loss.total.backward()
    assert all(torch.isfinite(p.grad).all() for p in model.parameters() if p.grad is not None)
    assert _grad_norm(model.head) > 0
    if any(camera):
        assert _grad_norm(model.camera_encoder.encoder.image_head) > 0  # camera features reach the loss
    # Depth messages: only from agents with LiDAR, only to agents with a camera; BEV messages: one per collaborator.
    for m in out.messages[0]:
        if m.kind == "depth":
            assert lidar[m.sender] and camera[m.receiver] and m.sender != m.receiver
    assert sorted(m.sender for m in out.messages[0] if m.kind == "bev") == [1, 2]
    # Without hybrid cells (one modality only) the preference threshold is uniformly 0.5: nothing below 0.5 sent.
    cam = out.camera
    assert cam is None or isinstance(cam, BM2CPCameraFeatures)
    if ego == nearby != "both":
        conf = torch.sigmoid(out.importance)
        assert bool(torch.all(conf[1:][out.comm_mask[1:] > 0] > 0.5))


def test_no_cameras_at_all_one_agent_and_two_samples(model):
    model.train()
    batch = make_batch(record_len=(1, 2), camera=[False] * 3, num_points=600, seed=2)
    assert batch.cameras is None
    out = model(batch)
    model.loss(out, batch).total.backward()
    assert out.messages[0] == [] and [m.kind for m in out.messages[1]] == ["bev"]
    # A LiDAR-only model (no camera encoder) reads the same batch; the fused map's cells are LiDAR or normal.
    lidar_only = build_model("bm2cp_lidar_only", TINY)
    fused = lidar_only.modal_fusion(lidar_only.lidar_encoder(batch.points), None)
    assert set(fused.modality.unique().tolist()) <= {int(CellModality.LIDAR), int(CellModality.NORMAL)}


@pytest.mark.parametrize(
    "name",
    ["bm2cp_modal_equal", "bm2cp_modal_none", "bm2cp_depth_none", "bm2cp_depth_ego", "bm2cp_collab_max",
     "bm2cp_collab_concat"],
)
def test_ablation_variants_run(name):
    torch.manual_seed(0)
    m = build_model(name, TINY).eval()
    batch = make_batch(record_len=(2,), num_points=600, seed=4)
    with torch.no_grad():
        out = m(batch)
        dets = m.postprocess(out, batch)
    assert len(dets) == 1 and out.head.cls_logits.shape[0] == 1
    depth_msgs = [x for x in out.messages[0] if x.kind == "depth"]
    assert (len(depth_msgs) > 0) == (name not in ("bm2cp_depth_none", "bm2cp_depth_ego"))


def test_overfit_with_cameras_learning():
    """Ego camera only, collaborator LiDAR only: the ego's image branch is its only sensor and its depth comes
    entirely from the collaborator's LiDAR; detection and depth losses must fall on a fixed batch."""
    torch.manual_seed(0)
    small = dict(TINY, grid={"pc_range": [-25.6, -12.8, -3.0, 25.6, 12.8, 1.0]})  # 64 x 32 cells keeps it fast
    m = build_model("bm2cp", small).train()
    batch = make_batch(record_len=(2,), lidar=[False, True], camera=[True, False], num_points=1500, seed=11,
                       height=32, width=64)
    opt = torch.optim.Adam(m.parameters(), lr=3e-3)
    first = last = None
    cam_before = [p.detach().clone() for p in m.camera_encoder.parameters()]
    for _ in range(25):
        opt.zero_grad()
        out = m(batch)
        loss = m.loss(out, batch)
        loss.total.backward()
        opt.step()
        first = first or loss.terms
        last = loss.terms
    target = out.camera.depth_target[0]
    assert int((target >= 0).sum()) > 10 and bool(torch.all(out.camera.depth_source[0][target >= 0] == 2))
    assert last["depth"] < 0.5 * first["depth"], (first, last)
    assert last["total"] < 0.5 * first["total"], (first, last)
    moved = sum(float((p.detach() - q).abs().sum()) for p, q in zip(m.camera_encoder.parameters(), cam_before))
    assert moved > 0


def test_config_presets_overrides_and_errors():
    from bm2cp.errors import ConfigError
    from bm2cp.models.bm2cp_config import bm2cp_config

    lite, full = bm2cp_config({}), bm2cp_config({"scale": "full"})
    assert lite.detector.pillars.channels == 32 and full.detector.pillars.channels == 64
    assert full.detector.grid.voxel_size == [0.4, 0.4, 4.0] and full.bm2cp.camera.num_bins == 48
    cfg = bm2cp_config({"camera": {"depth_mode": "ego", "num_bins": 98, "d_max": 100.0}, "collab": {"strategy": "max"}})
    assert (cfg.bm2cp.camera.depth_mode, cfg.bm2cp.camera.num_bins, cfg.bm2cp.collab.strategy) == ("ego", 98, "max")
    assert cfg.bm2cp.modal.strategy == "biased"  # untouched sections keep the preset
    pref = {"preference": {"train_selection": "random_topk", "importance_gradient": "head"}}
    comm = build_model("bm2cp", {**TINY, **pref}).communication
    assert (comm.train_selection, comm.importance_gradient) == ("random_topk", "head")
    for bad in ({"preference": {"importance_gradient": "all"}}, {"preference": {"train_selection": "every"}},
                {"cameraa": {}}, {"comm": {}}, {"camera": {"depth_mode": "bogus"}}, {"scale": "huge"},
                {"camera": {"d_min": 60.0}}, {"camera": {"occupancy_eps": 0.01}}, {"camera": {"z_range": [1.0, -3.0]}}):
        with pytest.raises(ConfigError):
            bm2cp_config(bad)


def test_depth_loss_is_on_in_the_presets_off_without_them_and_the_frustum_spans_the_grid_z():
    from bm2cp.models.bm2cp_config import CameraSettings, ModalSettings, bm2cp_config

    assert CameraSettings().depth_loss_weight == ModalSettings().filter_loss_weight == 0.0  # the paper's
    for scale in ("lite", "full"):
        cfg = bm2cp_config({"scale": scale})
        assert cfg.bm2cp.camera.depth_loss_weight == cfg.bm2cp.modal.filter_loss_weight == 1.0
        assert cfg.bm2cp.camera.z_range is None
    small = {k: v for k, v in TINY.items() if k != "camera"} | {"camera": {**TINY["camera"], "depth_loss_weight": 0.0}}
    m = build_model("bm2cp", small)
    grid = m.lidar_encoder.grid
    assert m.camera_encoder.z_range == (grid.pc_range[2], grid.pc_range[5])
    batch = make_batch(record_len=(2,), num_points=600, seed=4)
    loss = m.loss(m(batch), batch)
    assert "depth" not in loss.terms
    m = build_model("bm2cp", {**small, "camera": {**small["camera"], "z_range": [-2.0, 0.0]}})
    assert m.camera_encoder.z_range == (-2.0, 0.0)
