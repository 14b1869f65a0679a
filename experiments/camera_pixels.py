"""How much of each GT box the ego cameras show, for the boxes the ego LiDAR misses and for the others.

    .venv/bin/python experiments/camera_pixels.py EXPERIMENT_OR_RUN [KEY=VALUE ...] [--split test] \
        [--min-points 5] [--every 1]

``EXPERIMENT_OR_RUN`` is a packaged experiment (``lite-bm2cp``), an experiment file or a run folder (its
``config.yaml``); ``KEY=VALUE`` overrides such as ``data.root=...`` change it. The dataset must carry the
simulator's depth images (the OPV2V layout: ``opv2v-lite``, or ``dair-lite-48-opv2v`` for the dair-lite scenes),
from which :func:`bm2cp.data.camera_visibility.visible_pixels` counts the pixels that back-project into each box.

Prints, for the camera-seen boxes with fewer than ``--min-points`` ego LiDAR points (those only a camera or a
collaborator can find) and for those with more, the count, the pixel percentiles, how many are shown by at
least 64 and :data:`bm2cp.eval.visibility.CAMERA_PIXELS` pixels, and their median distance. Reads no model.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from bm2cp.commands.train import resolve_config
from bm2cp.engine.builders import build_dataset
from bm2cp.engine.experiment import load_experiment
from bm2cp.errors import BM2CPError
from bm2cp.eval.visibility import CAMERA_PIXELS, box_visibility


def summary(name: str, pixels: np.ndarray, distance: np.ndarray) -> str:
    """One markdown row: count, pixel percentiles 10 / 50 / 90 / max, shown by >= 64 / CAMERA_PIXELS, distance."""
    if len(pixels) == 0:
        return f"| {name} | 0 | | | | | | | |"
    p10, p50, p90, top = np.percentile(pixels, [10, 50, 90, 100])
    return (f"| {name} | {len(pixels)} | {p10:.0f} | {p50:.0f} | {p90:.0f} | {top:.0f} | {int((pixels >= 64).sum())} | "
            f"{int((pixels >= CAMERA_PIXELS).sum())} | {np.median(distance):.1f} |")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("config", help="packaged experiment, experiment file or run folder")
    p.add_argument("overrides", nargs="*", metavar="KEY=VALUE")
    p.add_argument("--split", default="test")
    p.add_argument("--min-points", type=int, default=5, help="ego LiDAR points that make a box seen (default 5)")
    p.add_argument("--every", type=int, default=1, help="use every N-th frame (default 1: all)")
    args = p.parse_intermixed_args(argv)
    try:
        path = Path(args.config)
        cfg_path = path / "config.yaml" if path.is_dir() else resolve_config(args.config)
        cfg = load_experiment(cfg_path, list(args.overrides))
        dataset = build_dataset(cfg, args.split, training=False, modalities="both")
        few_px, few_d, rest_px, rest_d = [], [], [], []
        for k in range(0, len(dataset), max(args.every, 1)):
            vis = box_visibility(dataset[k], min_points=args.min_points)
            if vis.camera_pixels is None:
                raise BM2CPError(f"{cfg.data.dataset_root}: the ego cameras carry no depth image (the DAIR layout "
                                 "has none; write the same scenes with `bm2cp simulate --format opv2v`)")
            few = vis.camera_seen & (vis.ego_points < args.min_points)
            rest = vis.camera_seen & ~few
            few_px += vis.camera_pixels[few].tolist()
            few_d += vis.distance[few].tolist()
            rest_px += vis.camera_pixels[rest].tolist()
            rest_d += vis.distance[rest].tolist()
    except BM2CPError as exc:
        print(f"camera_pixels: error: {exc}", file=sys.stderr)
        return 2
    print(f"Pixels of the written images that show each camera-seen GT box ({args.split} split of "
          f"{cfg.data.dataset_root}, every {max(args.every, 1)} frame(s))\n")
    print(f"| boxes | count | p10 | median | p90 | max | >= 64 px | >= {CAMERA_PIXELS} px | median distance (m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    print(summary(f"camera-seen, < {args.min_points} ego LiDAR points", np.array(few_px), np.array(few_d)))
    print(summary(f"camera-seen, >= {args.min_points} ego LiDAR points", np.array(rest_px), np.array(rest_d)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
