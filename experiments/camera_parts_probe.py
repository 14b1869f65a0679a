"""Whether BM2CP's camera parts do their jobs, measured on a split: depth accuracy and the camera filter.

    .venv/bin/python experiments/camera_parts_probe.py RUN_DIR [--split validate] [--frames N] [KEY=VALUE ...]

``RUN_DIR`` is a trained run of ``bm2cp`` (or a variant; its config and best / last checkpoint), or a packaged
``.safetensors`` file; ``KEY=VALUE`` overrides (``data.root=...``) apply to its config. The model runs in
evaluation mode on ``N`` evenly spaced frames of the split (0 = all) and the probe prints:

- **depth**: at every valid camera's feature pixels whose true depth (the simulator's depth image at the
  pixel block's centre, mapped through the intrinsics) lies in ``[d_min, d_max)``, the share whose *expected*
  depth (``sum_b p(b) centre(b)`` of the predicted distribution, before the projected LiDAR replaces it) and
  whose argmax bin centre are within 25 % of the truth; over the pixels lifted with predicted depth (no
  projected LiDAR: the pixels the depth head decides), over those with projected depth, and over the predicted
  pixels on GT objects within 50 m of their agent (the pixel's true 3-D point inside a GT box, boxes in the
  agent's own frame). Also the share of valid pixels lifted with predicted depth.
- **filter**: over the camera-only cells the filter scores (``CameraFilterResult.scored``), the share kept by
  the test-time mask (``weight > threshold``), for cells on a GT footprint of their agent and for the others,
  and their ratio; the mean weight of each.

Needs a dataset written with depth images (``bm2cp simulate`` writes them by default).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import DataLoader

from bm2cp.engine import builders
from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata, resolve_checkpoint
from bm2cp.engine.experiment import experiment_from_yaml, load_experiment
from bm2cp.errors import BM2CPError
from bm2cp.geometry.boxes import points_in_boxes
from bm2cp.models.agent_gt import agent_frame_gt
from bm2cp.models.camera.frustum import feature_pixel_centres
from bm2cp.models.comm.importance import box_footprint
from bm2cp.models.depth.cooperative import SOURCE_PREDICTED

#: Relative depth error that counts as correct; GT objects farther than this from their agent are left out.
TOLERANCE, OBJECT_RANGE = 0.25, 50.0


def _load(run: Path, overrides: list[str]):
    if run.suffix == ".safetensors":
        cfg = experiment_from_yaml(read_model_metadata(run)["config"], run, overrides)
        weights = run
    else:
        weights, _ = resolve_checkpoint(run)
        cfg = load_experiment(run / "config.yaml", overrides)
    model = builders.build_model(cfg)
    load_model_weights(model, weights, model_name=cfg.model.name)
    return cfg, model.eval()


class Tally:
    """Counts of correct / all per named group."""

    def __init__(self) -> None:
        self.ok: dict[str, int] = {}
        self.n: dict[str, int] = {}

    def add(self, name: str, correct: torch.Tensor, where: torch.Tensor) -> None:
        self.ok[name] = self.ok.get(name, 0) + int(correct[where].sum())
        self.n[name] = self.n.get(name, 0) + int(where.sum())

    def line(self, name: str) -> str:
        n = self.n.get(name, 0)
        return f"{self.ok.get(name, 0)}/{n} = {self.ok.get(name, 0) / max(n, 1):.3f}"


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(argv)
    except BM2CPError as exc:
        print(f"camera_parts_probe: error: {exc}", file=sys.stderr)
        return 2


def _main(argv: list[str] | None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path)
    p.add_argument("overrides", nargs="*", metavar="KEY=VALUE")
    p.add_argument("--split", default="validate")
    p.add_argument("--frames", type=int, default=0, help="N evenly spaced frames only (0 = all)")
    args = p.parse_intermixed_args(argv)
    cfg, model = _load(args.run, args.overrides)
    camera = model.camera_encoder
    if camera is None:
        p.error(f"{args.run}: the model has no camera encoder")
    dataset = builders.build_dataset(cfg, args.split, training=False, modalities=builders.model_modalities(model))
    n = len(dataset) if args.frames <= 0 else min(args.frames, len(dataset))
    idx = np.linspace(0, len(dataset) - 1, n).round().astype(int).tolist() if n < len(dataset) else range(n)
    collate = builders.build_collate(cfg)
    bins = camera.bins
    centres = bins.centers
    stride = camera.encoder.stride
    depth, filt = Tally(), Tally()
    weights = {"object": [], "background": []}
    pred_px = all_px = 0
    with torch.no_grad():
        for i in idx:
            sample = dataset[i]
            batch = collate([sample])
            out = model(batch)
            cam = out.camera
            if cam is None or cam.depth_logits is None:
                continue
            gt = agent_frame_gt(batch, model.lidar_encoder.grid)
            # Filter: scored camera-only cells on / off their agent's GT footprint.
            res = cam.camera_filter
            if res is not None:
                foot = torch.stack([box_footprint(g, res.grid) for g in gt]).unsqueeze(1)
                kept = res.weight > camera_threshold(model)
                for name, where in (("object", res.scored & foot), ("background", res.scored & ~foot)):
                    filt.add(name, kept, where)
                    weights[name].append(res.weight[where])
            # Depth.
            prob = torch.softmax(cam.depth_logits, dim=2)  # (A, N, D, h, w)
            expected = (prob * centres.view(1, 1, -1, 1, 1)).sum(dim=2)
            argmax = centres[cam.depth_logits.argmax(dim=2)]
            valid = batch.cameras.valid & batch.has_camera[:, None]
            h, w = expected.shape[-2:]
            uv = feature_pixel_centres(h, w, stride, device=expected.device, dtype=torch.float64)
            pix = torch.cat([uv, torch.ones_like(uv[..., :1])], dim=-1)  # (h, w, 3) resized-image pixels
            for a, agent in enumerate(sample.agents):
                boxes = gt[a].numpy()
                near = boxes[np.hypot(boxes[:, 0], boxes[:, 1]) < OBJECT_RANGE] if len(boxes) else boxes
                for c, view in enumerate(agent.cameras or []):
                    if view.depth is None or not bool(valid[a, c]):
                        continue
                    k = batch.cameras.intrinsics[a, c].double()
                    orig = pix @ (torch.as_tensor(view.intrinsic, dtype=torch.float64) @ torch.linalg.inv(k)).T
                    dmap = torch.as_tensor(np.asarray(view.depth), dtype=torch.float64)
                    col = orig[..., 0].round().long().clamp(0, dmap.shape[1] - 1)
                    row = orig[..., 1].round().long().clamp(0, dmap.shape[0] - 1)
                    truth = dmap[row, col]
                    ok = (truth >= bins.d_min) & (truth < bins.d_max)
                    predicted = cam.depth_source[a, c] == SOURCE_PREDICTED
                    pred_px += int(predicted.sum())
                    all_px += predicted.numel()
                    ray = pix @ torch.linalg.inv(k).T  # (h, w, 3), z = 1
                    c2l = batch.cameras.cam_to_lidar[a, c].double()
                    pts = (ray * truth[..., None]) @ c2l[:3, :3].T + c2l[:3, 3]
                    on_obj = torch.from_numpy(points_in_boxes(pts.reshape(-1, 3).numpy(), near).any(axis=1)
                                              if len(near) else np.zeros(h * w, dtype=bool)).view(h, w)
                    for est, e in (("expected", expected[a, c].double()), ("argmax", argmax[a, c].double())):
                        close = (e - truth).abs() <= TOLERANCE * truth
                        depth.add(f"{est} predicted", close, ok & predicted)
                        depth.add(f"{est} projected", close, ok & ~predicted)
                        depth.add(f"{est} predicted on objects", close, ok & predicted & on_obj)
    print(f"{args.run} on {args.split}, {len(idx)} frames")
    print(f"pixels lifted with predicted depth: {pred_px}/{all_px} = {pred_px / max(all_px, 1):.3f}")
    for name in ("predicted", "projected", "predicted on objects"):
        print(f"depth within {TOLERANCE:.0%} ({name} pixels): expected {depth.line('expected ' + name)}, "
              f"argmax {depth.line('argmax ' + name)}")
    if filt.n:
        rate = {k: filt.ok.get(k, 0) / max(filt.n.get(k, 0), 1) for k in ("object", "background")}
        total = sum(filt.ok.values()) / max(sum(filt.n.values()), 1)
        mean = {k: float(torch.cat(v).mean()) if v and sum(t.numel() for t in v) else float("nan")
                for k, v in weights.items()}
        print(f"filter keeps {total:.3f} of {sum(filt.n.values())} scored camera-only cells: object "
              f"{filt.line('object')} (mean weight {mean['object']:.3f}), background {filt.line('background')} "
              f"(mean weight {mean['background']:.3f}); object / background keep ratio "
              f"{rate['object'] / max(rate['background'], 1e-9):.2f}")
    return 0


def camera_threshold(model) -> float:
    """The camera filter's test-time keep threshold (``modal.filter_threshold``)."""
    return float(model.modal_fusion.filter.threshold)


if __name__ == "__main__":
    raise SystemExit(main())
