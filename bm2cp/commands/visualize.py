"""Draw one cooperative frame of a dataset (OPV2V or DAIR-V2X-C layout) as PNG pictures.

Writes into --out: bev.png (every agent's points in the ego frame, coloured by agent, with the merged GT
boxes), cameras_<agent>.png (each agent's camera images with the GT boxes projected) and depth_<agent>.png
(its GT depth images, when the dataset has them). Without --scenario / --timestamp the first frame of the split
is drawn.

Example:
  bm2cp visualize data/opv2v-lite --split validate --scenario 2020_11_06_08_00_14 --timestamp 108 --out pics/
"""

from __future__ import annotations

import argparse
from pathlib import Path

from bm2cp.data.datasets import open_dataset
from bm2cp.data.io import write_image
from bm2cp.errors import ConfigError
from bm2cp.output_paths import check_output_folder
from bm2cp.viz.frame_viz import bev_image, camera_mosaic, depth_mosaic

NAME = "visualize"
HELP = "draw one frame of a dataset: BEV with boxes, cameras with projected boxes, depth"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("dataset", help="dataset root (OPV2V or DAIR-V2X-C layout)")
    parser.add_argument("--split", default="train", help="train / validate / test (default train)")
    parser.add_argument("--scenario", default=None, help="scenario name (default: the split's first)")
    parser.add_argument("--timestamp", type=int, default=None, help="frame number (default: the scenario's first)")
    parser.add_argument("--out", required=True, help="folder for the PNG files")
    parser.add_argument("--range", type=float, default=60.0, help="BEV half range in metres (default 60)")


def run(args: argparse.Namespace) -> int:
    check_output_folder(args.out, "--out")  # an existing file, a folder that cannot be written: before any reading
    reader = open_dataset(args.dataset)
    index = reader.index()
    scenarios = index.timestamps.get(args.split, {})
    if not scenarios:
        raise ConfigError(f"{args.dataset}: split {args.split!r} has no frames; splits: {sorted(index.timestamps)}")
    scenario = args.scenario if args.scenario is not None else next(iter(scenarios))
    if scenario not in scenarios:
        raise ConfigError(f"{args.dataset}: no scenario {scenario!r} in split {args.split!r}; "
                          f"first ones: {list(scenarios)[:5]}")
    stamps = scenarios[scenario]
    t = args.timestamp if args.timestamp is not None else stamps[0]
    if t not in stamps:
        raise ConfigError(f"{args.dataset}: scenario {scenario!r} has no timestamp {t}; "
                          f"it has {stamps[0]}..{stamps[-1]}")
    frame = reader.load(args.split, scenario, t)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / "bev.png"]
    write_image(written[0], bev_image(frame, half_range=args.range))
    for agent in frame.agents.values():
        cams = camera_mosaic(frame, agent)
        if cams is not None:
            written.append(out / f"cameras_{agent.agent_id}.png")
            write_image(written[-1], cams)
        depth = depth_mosaic(agent)
        if depth is not None:
            written.append(out / f"depth_{agent.agent_id}.png")
            write_image(written[-1], depth)
    print(f"visualize: {scenario} / {t}: wrote {', '.join(p.name for p in written)} to {out}")
    return 0
