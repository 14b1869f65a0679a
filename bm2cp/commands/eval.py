"""Evaluate a trained model: AP at BEV IoU 0.3 / 0.5 / 0.7 and communication volume on a split.

RUN_DIR_OR_CHECKPOINT is a run folder (its best checkpoint, else its last), a checkpoint folder
(checkpoints/step-*/) or its model.safetensors; the model and data settings come from the config stored in
the checkpoint, changed by the flags below and by KEY=VALUE overrides (e.g. data.root=/data/OPV2V):

    bm2cp eval runs/bm2cp                                   # test split, the trained setting
    bm2cp eval runs/bm2cp --noise-std 0.4 --out noise-0.4.yaml
    bm2cp eval runs/bm2cp --noise-std 0.4 --pose-correction # BM2CP-robust: poses corrected first
    bm2cp eval runs/bm2cp --sensors ego=camera,nearby=lidar # missing-sensor table row
    bm2cp eval runs/bm2cp --fusion no_fusion --viz 5 --save-predictions preds.npz

AP ranks detections globally by score (--per-frame-order: the older per-frame order), each AP with its 95 %
bootstrap interval over scenes (--bootstrap N replicates, 0 for none; `ap_interval` in the result). Communication
is what the collaborators sent the ego per frame (elements = values + indices, bytes, and log2 of the mean elements,
the paper's Comm column). The result is printed as a table and written to --out (.yaml or .json; default
<run>/eval/<split>[...].yaml for a run, else ./eval/<checkpoint name>/<split>[...].yaml in the working
directory). --save-predictions writes the evaluator's predictions file (bm2cp score reads it); --viz N draws
the first N frames in BEV (GT green, detections red) next to the result file. Output paths, the checkpoint and
the settings are checked before any inference. The modules the checkpoint's stored config imports (a method or
part of another package, bm2cp.plugins) are imported first; --import MODULE adds one.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from bm2cp.commands.arguments import add_bootstrap_arguments, add_import_argument, number, positive_int
from bm2cp.errors import ConfigError

NAME = "eval"
HELP = "evaluate a trained model (AP@0.3/0.5/0.7, communication volume)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("path", type=Path, metavar="RUN_DIR_OR_CHECKPOINT")
    parser.add_argument("overrides", nargs="*", metavar="KEY=VALUE", help="config overrides, e.g. data.root=...")
    parser.add_argument("--split", default=None, help="split to evaluate (default: the config's test split)")
    parser.add_argument("--fusion", default=None, metavar="NAME",
                        help="evaluate with another collaboration strategy: no_fusion, late, early (LiDAR-only "
                        "models), max (intermediate-fusion models); no_fusion and late on an intermediate-fusion "
                        "model pass each agent's map through its trained fusion alone")
    parser.add_argument("--pose-correction", action="store_true",
                        help="BM2CP-robust: correct the shared poses with an agent-object pose graph on each "
                        "agent's own detections before collaborating (any collaborating model; training-free)")
    parser.add_argument("--pose-boxes", choices=("lidar", "all"), default="lidar",
                        help="with --pose-correction: each agent's own boxes come from its LiDAR alone (default, "
                        "the paper's; a camera model's missing-camera path) or from all its own sensors")
    parser.add_argument("--noise-std", type=number, default=None, metavar="M",
                        help="localization noise std on collaborators: M metres on x, y and M degrees on yaw")
    parser.add_argument("--sensors", default=None, metavar="SETTING",
                        help="sensor availability, e.g. ego=camera,nearby=lidar (see bm2cp.data.sensors)")
    parser.add_argument("--max-agents", type=positive_int, default=None, metavar="N",
                        help="at most N agents per sample, ego included")
    parser.add_argument("--max-cameras", type=positive_int, default=None, metavar="N",
                        help="only each agent's first N cameras (dataset order)")
    parser.add_argument("--per-frame-order", action="store_true",
                        help="rank detections in per-frame order as the older code did (default: global)")
    add_bootstrap_arguments(parser)
    parser.add_argument("--save-predictions", type=Path, default=None, metavar="FILE",
                        help="write per-frame detections and GT (.npz) for bm2cp score")
    parser.add_argument("--viz", type=int, default=0, metavar="N", help="draw the first N frames in BEV")
    parser.add_argument("--batch-size", type=positive_int, default=None, help="default: the training batch size")
    parser.add_argument("--device", default=None, help="auto, cpu, cuda, cuda:<i> (default: the config's)")
    parser.add_argument("--out", type=Path, default=None, metavar="RESULT", help="result file (.yaml / .json)")
    add_import_argument(parser)


def _tagged_name(split: str, args: argparse.Namespace) -> str:
    tags = [split]
    if args.fusion:
        tags.append(f"fusion-{args.fusion}")
    if args.pose_correction:
        tags.append("pose-corrected" if args.pose_boxes == "lidar" else f"pose-corrected-{args.pose_boxes}")
    if args.noise_std is not None:
        tags.append(f"noise-{args.noise_std:g}")
    if args.sensors:
        tags.append("sensors-" + args.sensors.replace("=", "-").replace(",", "_").replace(":", ""))
    if args.max_agents is not None:
        tags.append(f"agents-{args.max_agents}")
    if args.max_cameras is not None:
        tags.append(f"cameras-{args.max_cameras}")
    if args.per_frame_order:
        tags.append("per-frame")
    return "_".join(tags)


def run(args: argparse.Namespace) -> int:
    from bm2cp.engine.evaluate import EvalRequest, evaluate_checkpoint

    for item in args.overrides:
        if "=" not in item:
            raise ConfigError(f"argument {item!r}: expected KEY=VALUE (did you mean a flag?)")
    if args.pose_boxes != "lidar" and not args.pose_correction:
        raise ConfigError(f"--pose-boxes {args.pose_boxes}: only meaningful with --pose-correction")
    if args.viz < 0:
        raise ConfigError(f"--viz {args.viz}: must be >= 0")
    if args.out is not None and args.out.suffix.lower() not in (".yaml", ".yml", ".json"):
        raise ConfigError(f"--out {args.out}: use a .yaml, .yml or .json file name")
    request = EvalRequest(path=args.path, overrides=list(args.overrides), split=args.split, fusion=args.fusion,
                          pose_correction=args.pose_correction, pose_boxes=args.pose_boxes,
                          noise_std=args.noise_std, sensors=args.sensors, max_agents=args.max_agents,
                          max_cameras=args.max_cameras,
                          global_sort=not args.per_frame_order, bootstrap=args.bootstrap,
                          bootstrap_seed=args.bootstrap_seed, batch_size=args.batch_size, device=args.device,
                          viz=args.viz, save_predictions=args.save_predictions, out=args.out,
                          name=lambda split: _tagged_name(split, args), imports=list(args.imports))
    report = evaluate_checkpoint(request)
    if report is None:  # not rank 0 under torchrun
        return 0
    print(report.table)
    print(f"wrote {report.result_path}", file=sys.stderr)
    if report.predictions_path is not None:
        print(f"wrote {report.predictions_path}", file=sys.stderr)
    if report.pictures:
        print(f"wrote {len(report.pictures)} picture(s) to {report.pictures[0].parent}", file=sys.stderr)
    return 0

