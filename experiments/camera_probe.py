"""Probe BM2CP's camera branch on a dataset split: camera coverage of LiDAR cells, camera BEV magnitudes, the
image trunk's gradient from the depth loss vs detection, and depth accuracy.

    OMP_NUM_THREADS=1 .venv/bin/python experiments/camera_probe.py --data /tmp/h2/sim --split test \
        [--weights bm2cp/pretrained/lite-bm2cp.safetensors] [--frames 3]

- coverage: share of LiDAR-occupied cells inside some valid camera's view that the modal fusion categorises
  hybrid (camera occupancy > 0). "Inside the view" is the independent reference: a cell centre, at any of 9
  heights spanning the grid's z range, projects inside the image with optical depth in [d_min, d_max].
- magnitude: percentiles of the per-cell L2 norm of the camera BEV (the encoder's ray mean, and the plain
  Lift-Splat sum it normalises) over the cells with depth mass > 0.01, against the mean norm of the LiDAR BEV
  over LiDAR-occupied cells.
- gradients: L2 norm of the gradient on the image trunk's parameters from the detection loss and from the
  depth cross entropy at weight 1, in training mode on the first (seeded) training-mode batch of ``--split``.
- depth: share of feature pixels whose predicted argmax bin centre is within 25 % of the true depth (the
  simulator's depth map at the pixel's block centre, mapped through the intrinsics; pixels with true depth in
  [d_min, d_max)), over all such pixels and over those lifted with predicted depth (no projected LiDAR); the
  same against the projected-LiDAR target bin; and the share of feature pixels lifted with predicted depth.
"""

from __future__ import annotations

import argparse

import torch

from bm2cp.engine.builders import build_collate, build_dataset
from safetensors.torch import load_file

from bm2cp.engine.checkpoint import read_model_metadata
from bm2cp.engine.experiment import experiment_from_yaml
from bm2cp.models.camera.depth_loss import depth_cross_entropy
from bm2cp.models.camera.frustum import feature_pixel_centres
from bm2cp.models.zoo import build_model


def in_view(batch, grid, d_min: float, d_max: float, levels: int = 9) -> torch.Tensor:
    """(A, ny, nx) bool: cell centre at some height of the grid's z range projects into a valid camera's image."""
    cams = batch.cameras
    (x0, y0, z0, x1, y1, z1), (vx, vy, _) = grid.pc_range, grid.voxel_size
    ny, nx = grid.shape
    xs = x0 + (torch.arange(nx, dtype=torch.float64) + 0.5) * vx
    ys = y0 + (torch.arange(ny, dtype=torch.float64) + 0.5) * vy
    zs = z0 + (torch.arange(levels, dtype=torch.float64) + 0.5) * (z1 - z0) / levels
    pts = torch.stack(torch.meshgrid(zs, ys, xs, indexing="ij")[::-1], dim=-1)  # (L, ny, nx, 3) x, y, z
    a_tot, n_cam, _, height, width = cams.images.shape
    out = torch.zeros(a_tot, ny, nx, dtype=torch.bool)
    for a in range(a_tot):
        for n in range(n_cam):
            if not bool(cams.valid[a, n]) or not bool(batch.has_camera[a]):
                continue
            l2c = torch.linalg.inv(cams.cam_to_lidar[a, n].double())
            cam = pts @ l2c[:3, :3].T + l2c[:3, 3]
            pix = cam @ cams.intrinsics[a, n].double().T
            z = cam[..., 2]
            u, v = pix[..., 0] / z.clamp(min=1e-9), pix[..., 1] / z.clamp(min=1e-9)
            ok = (z >= d_min) & (z <= d_max) & (u >= -0.5) & (u < width - 0.5) & (v >= -0.5) & (v < height - 0.5)
            out[a] |= ok.any(dim=0)
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--split", default="test")
    ap.add_argument("--weights", default="bm2cp/pretrained/lite-bm2cp.safetensors")
    ap.add_argument("--frames", type=int, default=3)
    args = ap.parse_args()
    torch.manual_seed(0)
    meta = read_model_metadata(args.weights)
    cfg = experiment_from_yaml(meta["config"], args.weights, [f"data.root={args.data}"])
    params = dict(cfg.model.params)
    params["camera"] = {**params.get("camera", {}), "depth_loss_weight": 1.0}
    model = build_model(cfg.model.name, params)
    # Parts changed since the packaged weights (new or reshaped) keep their init; the camera branch loads.
    own = model.state_dict()
    weights = {k: v for k, v in load_file(args.weights).items() if k in own and own[k].shape == v.shape}
    missing, _ = model.load_state_dict(weights, strict=False)
    print(f"weights: {len(weights)} loaded, {len(missing)} left at init (parts that changed shape or are new)")
    collate = build_collate(cfg)
    camera, lidar_enc = model.camera_encoder, model.lidar_encoder
    grid = lidar_enc.grid
    lifted: dict[str, torch.Tensor] = {}
    ray_mean = camera._lift_splat

    def capture(*, prob, feats, **kw):
        """The encoder's splat, also keeping the plain sum and the depth mass of each cell."""
        bev, rays = ray_mean(prob=prob, feats=feats, **kw)
        mass_mean, _ = ray_mean(prob=prob, feats=feats.new_ones(feats.shape[0], 1, *feats.shape[2:]), **kw)
        lifted.update(rays=rays, mass=mass_mean * rays, total=bev * rays)
        return bev, rays

    camera._lift_splat = capture

    hyb = vis = 0
    cam_norms, sum_norms, lidar_norms, ranges = [], [], [], []
    centres = camera.cell_centres.view(*grid.shape, 2)
    depth_ok = depth_n = pred_pixels = all_pixels = 0
    true_ok = {"all": 0, "predicted": 0}
    true_n = {"all": 0, "predicted": 0}
    data = build_dataset(cfg, args.split, training=False)
    model.eval()
    with torch.no_grad():
        for i in range(min(args.frames, len(data))):
            batch = collate([data[i]])
            lid, cam = lidar_enc(batch.points), camera(batch)
            lid_occ = (lid.occupancy[:, 0] > 0) & lid.valid[:, None, None]
            cam_occ = (cam.occupancy[:, 0] > 0) & cam.valid[:, None, None]
            view = in_view(batch, grid, camera.bins.d_min, camera.bins.d_max)
            vis += int((lid_occ & view).sum())
            hyb += int((lid_occ & view & cam_occ).sum())
            massy = lifted["mass"][:, 0] > 0.01
            cam_norms.append(cam.bev.norm(dim=1)[massy])
            sum_norms.append(lifted["total"].norm(dim=1)[massy])
            ranges.append(centres.norm(dim=-1).expand_as(massy)[massy])
            lidar_norms.append(lid.bev.norm(dim=1)[lid_occ])
            valid = batch.cameras.valid & batch.has_camera[:, None]
            centres = camera.bins.centers
            tgt, logits = cam.depth_target, cam.depth_logits
            has = tgt >= 0
            pred = centres[logits.argmax(dim=2)]
            true = centres[tgt.clamp(min=0)]
            depth_ok += int(((pred - true).abs() <= 0.25 * true)[has].sum())
            depth_n += int(has.sum())
            px = valid[:, :, None, None].expand_as(cam.depth_source)
            pred_pixels += int((cam.depth_source == 0)[px].sum())
            all_pixels += int(px.sum())
            h, w = logits.shape[-2:]
            uv = feature_pixel_centres(h, w, camera.encoder.stride, device=logits.device, dtype=torch.float64)
            pix = torch.cat([uv, torch.ones_like(uv[..., :1])], dim=-1)
            for a, agent in enumerate(data[i].agents):
                for n, view in enumerate(agent.cameras or []):
                    if view.depth is None or not bool(valid[a, n]):
                        continue
                    k_to = torch.as_tensor(view.intrinsic, dtype=torch.float64)
                    orig = pix @ (k_to @ torch.linalg.inv(batch.cameras.intrinsics[a, n].double())).T
                    dmap = torch.tensor(view.depth, dtype=torch.float64)
                    col = orig[..., 0].round().long().clamp(0, dmap.shape[1] - 1)
                    row = orig[..., 1].round().long().clamp(0, dmap.shape[0] - 1)
                    truth = dmap[row, col]
                    ok_px = (truth >= camera.bins.d_min) & (truth < camera.bins.d_max)
                    close = (pred[a, n].double() - truth).abs() <= 0.25 * truth
                    for key, where in (("all", ok_px), ("predicted", ok_px & (cam.depth_source[a, n] == 0))):
                        true_ok[key] += int(close[where].sum())
                        true_n[key] += int(where.sum())
    l_ = torch.cat(lidar_norms)
    print(f"coverage: {hyb}/{vis} = {hyb / max(vis, 1):.3f} of LiDAR cells in camera view are hybrid")
    for name, norms in (("ray mean", cam_norms), ("plain sum", sum_norms)):
        c = torch.cat(norms)
        q = torch.quantile(c, torch.tensor([0.1, 0.5, 0.9, 0.99])).tolist()
        print(f"camera BEV |f| ({name}) over {c.numel()} cells with mass > 0.01: p10 {q[0]:.3f} p50 {q[1]:.3f} "
              f"p90 {q[2]:.3f} p99 {q[3]:.3f}")
    r = torch.cat(ranges)
    for name, norms in (("ray mean", cam_norms), ("plain sum", sum_norms)):
        c = torch.cat(norms)
        near, far = float(c[r < 15].median()), float(c[r > 30].median())
        print(f"camera BEV |f| ({name}) median at < 15 m {near:.3f}, at > 30 m {far:.3f} (ratio {near / far:.1f})")
    print(f"LiDAR BEV |f| mean {float(l_.mean()):.3f} over {l_.numel()} occupied cells")
    for key in true_ok:
        print(f"depth vs true depth ({key} pixels): argmax within 25 %: {true_ok[key]}/{true_n[key]} = "
              f"{true_ok[key] / max(true_n[key], 1):.3f}")
    print(f"depth vs projected LiDAR bin: argmax within 25 %: {depth_ok}/{depth_n} = {depth_ok / max(depth_n, 1):.3f}; "
          f"pixels lifted with predicted depth {pred_pixels / max(all_pixels, 1):.3f}")

    train = build_dataset(cfg, args.split, training=True)
    batch = collate([train[0]])
    model.train()
    out = model(batch)
    trunk = [p for p in camera.encoder.trunk.parameters() if p.requires_grad]
    det = model.head.loss(out.head, batch.gt_boxes).total
    dep = depth_cross_entropy(out.camera.depth_logits, out.camera.depth_target)

    def gnorm(loss: torch.Tensor) -> float:
        grads = torch.autograd.grad(loss, trunk, retain_graph=True, allow_unused=True)
        return float(torch.sqrt(sum((g ** 2).sum() for g in grads if g is not None)))

    print(f"trunk gradient norm: detection {gnorm(det):.3f}, depth (weight 1) {gnorm(dep):.3f}")


if __name__ == "__main__":
    main()
