"""How far BM2CP-robust's pose graph lands each collaborator from its true pose, per pose-graph setting and noise.

For ``--frames`` frames spread evenly over a split, each agent detects alone once (its LiDAR boxes,
:func:`~bm2cp.models.robust.local_boxes.detect_local`, which never reads poses); then for every shared-pose noise
std (the eval's ``--noise-std``: metres on x, y and degrees on yaw, the dataset's own seeded draws) and every
setting of the grid, the agent-object pose graph is solved from the noisy shared poses, and the corrected
collaborator -> ego transforms are compared with the clean ones. Settings: the prior std toward the shared pose
(``PoseGraphConfig.prior_xy_std``, ``prior_yaw_std``) and the boxes' uncertainty floor
(``LocalBoxesConfig.floor_xy_std``; a box's variance is its cluster spread, raised to the floor).

Output: one row per setting, the mean xy error (m) and yaw error (deg) over the collaborators at each noise
level, and their mean over the levels (the choice criterion, on validation); the uncorrected errors first.

    python experiments/pose_prior_probe.py runs/bm2cp data.root=data/opv2v-lite --split validate --frames 40
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import math
import sys
from pathlib import Path

import numpy as np
import torch

from bm2cp.engine import builders
from bm2cp.engine.evaluate import noise_overrides
from bm2cp.engine.experiment import load_experiment
from bm2cp.errors import BM2CPError
from bm2cp.models.robust import LocalBoxesConfig
from bm2cp.models.robust.corrected import pose_errors
from bm2cp.models.robust.local_boxes import LocalBoxes, detect_local
from bm2cp.models.robust.pose_graph import PoseGraphConfig, solve_pose_graph

#: Smallest floor the boxes are detected with; a probed floor raises their variances to its own square.
TINY = 1e-3


def floored(local: list[LocalBoxes | None], xy: float, yaw: float) -> list:
    """Pose-graph observations of each agent with its box variances raised to the floors (``None``: none)."""
    floor = np.array([xy ** 2, xy ** 2, yaw ** 2])
    return [None if d is None or len(d) == 0 else
            dataclasses.replace(d, variances=np.maximum(d.variances, floor)).graph_boxes() for d in local]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="a run folder (config.yaml + checkpoints/)")
    ap.add_argument("overrides", nargs="*", help="KEY=VALUE config overrides, e.g. data.root=...")
    ap.add_argument("--split", default="validate")
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--noise", type=float, nargs="+", default=[0.0, 0.2, 0.4, 0.6])
    ap.add_argument("--prior-xy", type=float, nargs="+", default=[0.25, 0.5, 1.0], help="m")
    ap.add_argument("--prior-yaw", type=float, nargs="+", default=[0.5, 1.0, 2.0], help="deg")
    ap.add_argument("--floor-xy", type=float, nargs="+", default=[0.25, 0.5, 1.0], help="m")
    args = ap.parse_args()
    torch.set_num_threads(1)
    overrides = [*args.overrides, "data.num_workers=0"]
    try:
        cfg, model, weights_file = builders.trained_model(args.run, overrides)
        modalities = builders.model_modalities(model)
        datasets = {n: builders.build_dataset(load_experiment(args.run / "config.yaml", overrides + noise_overrides(n)),
                                              args.split, training=False, modalities=modalities) for n in args.noise}
    except BM2CPError as err:
        sys.exit(str(err))
    model.eval()
    collate = builders.build_collate(cfg)
    boxes_cfg = LocalBoxesConfig(floor_xy_std=TINY, floor_yaw_std=TINY)
    some = next(iter(datasets.values()))
    frames = np.unique(np.linspace(0, len(some) - 1, min(args.frames, len(some))).round().astype(int)).tolist()
    grid = list(itertools.product(args.prior_xy, args.prior_yaw, args.floor_xy))
    # errors[(setting or None)][noise] = list of (A - 1, 2) arrays
    errors: dict = {key: {n: [] for n in args.noise} for key in [None, *grid]}
    yaw_floor = LocalBoxesConfig().floor_yaw_std
    for i in frames:
        clean_batch = collate([datasets[args.noise[0]][i]])
        with torch.no_grad():
            local = detect_local(model, clean_batch, config=boxes_cfg)
        observations = {f: floored(local, f, yaw_floor) for f in args.floor_xy}  # each floor once per frame
        for n, ds in datasets.items():
            sample = ds[i]
            if sample.num_agents < 2:
                continue
            shared = np.asarray(sample.to_ego, np.float64)
            clean = np.asarray(sample.to_ego_clean, np.float64)
            errors[None][n].append(pose_errors(shared, clean)[1:])
            for key in grid:
                pxy, pyaw, fxy = key
                graph = PoseGraphConfig(prior_xy_std=pxy, prior_yaw_std=math.radians(pyaw))
                result = solve_pose_graph(shared, observations[fxy], config=graph)
                errors[key][n].append(pose_errors(result.to_ego, clean)[1:])
    print(f"{weights_file} on {args.split}, {len(frames)} frames spread over it; mean collaborator pose error "
          "against the clean poses, xy m / yaw deg, per shared-pose noise std (m and deg)")
    print("| prior xy m | prior yaw deg | box floor xy m | " + " | ".join(f"noise {n:g}" for n in args.noise)
          + " | mean over noise |\n" + "|---" * (4 + len(args.noise)) + "|")
    rows = []
    for key in [None, *grid]:
        means = [np.concatenate(errors[key][n]).mean(0) if errors[key][n] else np.full(2, np.nan)
                 for n in args.noise]
        avg = np.mean(means, axis=0)
        label = "uncorrected | - | -" if key is None else f"{key[0]:g} | {key[1]:g} | {key[2]:g}"
        cells = " | ".join(f"{m[0]:.3f} / {math.degrees(m[1]):.3f}" for m in means)
        rows.append((key, avg))
        print(f"| {label} | {cells} | {avg[0]:.3f} / {math.degrees(avg[1]):.3f} |")
    best = min((r for r in rows if r[0] is not None), key=lambda r: r[1][0])
    print(f"\nsmallest mean xy error: prior xy {best[0][0]:g} m, prior yaw {best[0][1]:g} deg, box floor xy "
          f"{best[0][2]:g} m ({best[1][0]:.3f} m, {math.degrees(best[1][1]):.3f} deg)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
