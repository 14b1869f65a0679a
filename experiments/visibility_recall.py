"""Recall split by who sees each GT box (ego only / ego and others / others only / nobody), from predictions files.

    .venv/bin/python experiments/visibility_recall.py RUN_DIR PRED.npz [PRED.npz ...] [KEY=VALUE ...] \
        [--iou 0.5] [--score 0.2] [--min-points 5]

``RUN_DIR`` gives the dataset (its ``config.yaml``, changed by ``KEY=VALUE`` overrides such as
``data.root=...``); the split is the predictions files' (their metadata). The ``PRED.npz`` files are
``bm2cp eval --save-predictions`` outputs of the same split; their frames are matched to the dataset by frame id
and their GT must equal the dataset's. The GT boxes seen by the ego and by a collaborator are also split by the
relative yaw of the two agents. Prints a markdown table (recall in percent), with the GT counts as last row,
then one of how tightly the detections that find each box (BEV IoU >= 0.1) localise it, per group
(:mod:`bm2cp.eval.localization`).

``--depth-root DIR``: who-sees-what by camera is read from the same scenes written in the OPV2V layout at DIR
(``lite48.sh data`` writes ``dair-lite-48-opv2v`` beside ``dair-lite-48``), whose depth images tell hidden
boxes and how many pixels show each box; frames are matched by scene and order within it, and their GT must
agree. Without depth images (the DAIR layout has none) a box counts as camera-seen when its centre is in view,
hidden or not, and the pixel split stays empty.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

from bm2cp.engine.builders import build_dataset
from bm2cp.eval.scoring import frame_id
from bm2cp.engine.experiment import load_experiment
from bm2cp.errors import BM2CPError
from bm2cp.eval.predictions import load_predictions
from bm2cp.eval.localization import group_localization, localization_header, localization_rows
from bm2cp.eval.visibility import (box_visibility, ego_camera_visibility, group_recall, table_header, table_row,
                                   totals_row)


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(argv)
    except BM2CPError as exc:  # bad files and configs: one line naming the file, no traceback
        print(f"visibility_recall: error: {exc}", file=sys.stderr)
        return 2


def _main(argv: list[str] | None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", type=Path, help="run folder whose config.yaml names the dataset")
    p.add_argument("items", nargs="+", metavar="PRED.npz | KEY=VALUE")
    p.add_argument("--iou", type=float, default=0.5, help="BEV IoU a detection needs (default 0.5)")
    p.add_argument("--score", type=float, default=0.2, help="score a detection needs (default 0.2)")
    p.add_argument("--min-points", type=int, default=5, help="points that make a box seen (default 5)")
    p.add_argument("--depth-root", type=Path, default=None,
                   help="the same scenes in the OPV2V layout, with depth images: camera visibility from there")
    args = p.parse_intermixed_args(argv)  # files, overrides and options in any order
    overrides = [i for i in args.items if "=" in i]
    paths = [Path(i) for i in args.items if "=" not in i]
    if not paths:
        p.error("no predictions file given")
    sets = [load_predictions(path) for path in paths]
    splits = {str(s.metadata.get("split", "test")) for s in sets}
    if len(splits) != 1:
        p.error(f"the predictions files come from different splits: {sorted(splits)}")
    split = splits.pop()
    cfg = load_experiment(args.run / "config.yaml", overrides)
    dataset = build_dataset(cfg, split, training=False, modalities="both")  # cameras: the camera-seen split
    position = {frame_id(split, s, t): k for k, (s, t) in enumerate(dataset.frames)}

    wanted = sorted({f.frame_id for s in sets for f in s.frames})
    unknown = [i for i in wanted if i not in position]
    if unknown:
        p.error(f"{paths[0]}: frame {unknown[0]!r} (and {len(unknown) - 1} more) is not in split {split!r} "
                f"of {cfg.data.dataset_root}")
    gt_boxes, visibility = {}, {}
    for i in wanted:  # one pass over the data; only the GT and the counts are kept, not the point clouds
        sample = dataset[position[i]]
        gt_boxes[i] = np.asarray(sample.gt_boxes).reshape(-1, 7)
        visibility[i] = box_visibility(sample, min_points=args.min_points)
    if args.depth_root is not None:
        _camera_visibility_from(args.depth_root, cfg, split, list(dataset.frames), wanted, position, gt_boxes,
                                visibility, p)

    print(f"Recall (%) at BEV IoU {args.iou}, score > {args.score}; a box is seen with >= {args.min_points} "
          f"LiDAR points of an agent ({split} split of {cfg.data.dataset_root})\n")
    print(table_header())
    for path, s in zip(paths, sets):
        for f in s.frames:
            gt = gt_boxes[f.frame_id]
            if gt.shape != f.gt_boxes.shape or not np.allclose(gt, f.gt_boxes, atol=1e-4):
                p.error(f"{path}: frame {f.frame_id!r} has GT that differs from the dataset's "
                        f"({len(f.gt_boxes)} boxes against {len(gt)}); was it written with other data settings?")
        r = group_recall(((f.pred_boxes, f.pred_scores, f.gt_boxes, visibility[f.frame_id]) for f in s.frames),
                         iou_threshold=args.iou, score_threshold=args.score, min_points=args.min_points)
        print(table_row(path.stem, r))
    print(totals_row(r))  # every file has the same GT (checked above)

    print(f"\nLocalisation of each GT box's best-overlapping detection (score > {args.score}, BEV IoU >= 0.1); "
          "offsets in the GT box frame\n")
    print(localization_header())
    for path, s in zip(paths, sets):
        groups = group_localization(((f.pred_boxes, f.pred_scores, f.gt_boxes, visibility[f.frame_id])
                                     for f in s.frames), score_threshold=args.score, min_points=args.min_points)
        print("\n".join(localization_rows(path.stem, groups)))
    return 0


def _camera_visibility_from(root: Path, cfg, split: str, frames: list[tuple[str, str]], wanted: list[str],
                            position: dict[str, int], gt_boxes: dict, visibility: dict,
                            p: argparse.ArgumentParser) -> None:
    """Replace each wanted frame's camera fields by those of the same frame (scene, order in it) under ``root``."""
    other = build_dataset(dataclasses.replace(cfg, data=dataclasses.replace(cfg.data, root=str(root))), split,
                          training=False, modalities="both")

    def by_scene(pairs) -> dict[str, list[int]]:
        out: dict[str, list[int]] = {}
        for k in sorted(range(len(pairs)), key=lambda k: (pairs[k][0], int(pairs[k][1]))):
            out.setdefault(pairs[k][0], []).append(k)
        return out

    ours, theirs = by_scene(frames), by_scene(other.frames)
    for i in wanted:
        scene = frames[position[i]][0]
        if len(theirs.get(scene, [])) != len(ours[scene]):
            p.error(f"{root}: scene {scene!r} has {len(theirs.get(scene, []))} {split} frames, "
                    f"{cfg.data.dataset_root} has {len(ours[scene])}")
        n = ours[scene].index(position[i])
        sample = other[theirs[scene][n]]
        gt = np.asarray(sample.gt_boxes, dtype=np.float64).reshape(-1, 7)
        ours_gt = gt_boxes[i]
        # the layouts list the same boxes in different orders: match them by centre
        dist = np.linalg.norm(ours_gt[:, None, :3] - gt[None, :, :3], axis=-1) if len(gt) else np.zeros((0, 0))
        match = dist.argmin(1) if len(gt) else np.zeros(0, np.int64)
        if gt.shape != ours_gt.shape or (len(gt) and (dist[np.arange(len(gt)), match].max() > 1e-3
                                                       or len(set(match.tolist())) != len(gt))):
            p.error(f"{root}: frame {n} of scene {scene!r} has other GT than {i!r} "
                    f"({len(gt)} boxes against {len(ours_gt)}); is it the same simulation?")
        seen, pixels = ego_camera_visibility(sample)  # the camera fields only: no point counts
        visibility[i] = dataclasses.replace(visibility[i], camera_seen=seen[match],
                                            camera_pixels=None if pixels is None else pixels[match])


if __name__ == "__main__":
    sys.exit(main())
