"""Regenerate ``bm2cp/pretrained/manifest.yaml``, the record of the packaged lite weights.

    python experiments/pretrained_manifest.py                  # hashes, configs, commits, test AP
    python experiments/pretrained_manifest.py --measure 1,2,3,4 # also re-measure the fresh-data AP floor

Per packaged file it writes the sha256 and size, the experiment and model (and the epochs and steps stored in
the file), the commit of the code that trained it and the commit that holds this version of the file, the
arguments the training ran with beyond the experiment, and the test AP it reached, read from the committed
result file named next to the figures (``experiments/results/second-machine/<method>.yaml``: ``bm2cp eval`` of
these weights on the test split of the data command below, 160 frames). The training commits are those of
the weights' record (``bm2cp/pretrained/README.md``, ``experiments/results/second-machine/RUNS.md``).

``accuracy_check`` (:mod:`bm2cp.pretrained.check`) is kept as it is unless ``--measure SEEDS`` is given: then,
on a split simulated with each seed, the packaged model's AP is measured with its own weights, with the
weights of every other packaged method that load strictly into it (early fusion's file has its keys; F-Cooper's,
whose ``ego_backbone`` is read as its ``backbone``; the others hold keys it has not) and with random weights. The
floor is set on the check's own seed (the first one given) midway between its own weights and the best other
weights, rounded down to 0.1 point.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bm2cp.pretrained import FOLDER, MANIFEST  # noqa: E402

FORMAT = "bm2cp-pretrained-manifest-v1"
RESULTS = "experiments/results/second-machine"
DATA = {
    "simulate": "bm2cp simulate --preset opv2v-lite --out data/opv2v-lite --scenarios train=12,validate=3,test=4 "
                "--frames 40 --seed 2023 --workers 2",
    "train": "OMP_NUM_THREADS=1 bm2cp train lite-<method> data.root=data/opv2v-lite data.num_workers=0 "
             "--out runs/<method>",
    "eval": "bm2cp eval runs/<method> --split test",
}
#: The code commit each packaged file was trained with, and the arguments beyond its experiment
#: (bm2cp/pretrained/README.md's table; experiments/results/second-machine/RUNS.md).
TRAINED_WITH = {
    "no_fusion": ("d9eca13", []),
    "early": ("2cd207a", []),
    "attention": ("2cd207a", []),
    "max": ("2cd207a", []),
    "disconet": ("2cd207a", ["model.params.distill.teacher=<the lite-early run>"]),
    "where2comm": ("2cd207a", []),
    "concat": ("2cd207a", []),
    "bm2cp": ("2cd207a", []),
    "v2vnet": ("7e8bcb4", []),
    "cobevt": ("7e8bcb4", []),
    "v2xvit": ("7e8bcb4", []),
}
#: What a file's figures need said besides their source.
NOTES = {
    "no_fusion": "trained on another machine than the rest; its AP there, on that machine's test split of the same "
                 "command: 81.28 / 70.71 / 33.30 (experiments/results/lite-2026-12-17.md)",
    "disconet": "its frozen teacher: the run whose weights are lite-early.safetensors (RUNS.md: runs/lite12/early)",
}
#: The check's settings when the manifest has none yet (the floor is then measured with --measure).
DEFAULT_CHECK = {
    "weights": "lite-no_fusion", "experiment": "lite-no_fusion",
    "simulate": {"preset": "opv2v-lite", "scenarios": {"test": 6}, "frames": 10, "seed": 1,
                 "overrides": ["cameras=[]"]},
    "split": "test", "iou": 0.5,
}


def git(*args: str) -> str | None:
    try:
        out = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return out.stdout.strip() or None


def sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def committed_in(path: Path) -> str | None:
    """The last commit that touched ``path``, when it holds the file as it is now."""
    rel = path.relative_to(ROOT).as_posix()
    commit = git("log", "-1", "--format=%H", "--", rel)
    if commit is None or git("rev-parse", f"{commit}:{rel}") != git("hash-object", rel):
        return None
    return commit


def entry(path: Path) -> dict[str, Any]:
    from bm2cp.engine.checkpoint import read_model_metadata

    meta = read_model_metadata(path)
    method = meta["model"]
    stem = path.stem
    if stem != f"lite-{method}":
        raise SystemExit(f"{path}: holds a {method!r} model, expected lite-{stem[len('lite-'):]}")
    commit, args = TRAINED_WITH[method]
    source = f"{RESULTS}/{method}.yaml"
    result = yaml.safe_load((ROOT / source).read_text())
    if result.get("model") != method or int(result.get("checkpoint_step", -1)) != int(meta["step"]):
        raise SystemExit(f"{source}: not the result of these weights (model {result.get('model')!r}, step "
                         f"{result.get('checkpoint_step')}; the file: {method!r}, step {meta['step']})")
    return {
        "sha256": sha256(path),
        "bytes": path.stat().st_size,
        "experiment": stem,
        "model": method,
        "epochs": int(meta["epoch"]),
        "steps": int(meta["step"]),
        "trained_with_commit": git("rev-parse", "--verify", f"{commit}^{{commit}}") or commit,
        "train_args": args,
        "committed_in": committed_in(path),
        "test_ap": {k: round(100 * float(v), 2) for k, v in result["ap"].items()},
        "test_split": {"frames": int(result["num_frames"]), "gt_boxes": int(result["num_gt"])},
        "test_ap_source": source,
        **({"note": NOTES[method]} if method in NOTES else {}),
    }


def other_weights(own: dict, path: Path) -> dict | None:
    """``path``'s tensors under the keys of ``own`` (``ego_backbone.`` read as ``backbone.``) when they are
    exactly those keys with those shapes (they load strictly: a swapped file), else None."""
    from safetensors.torch import load_file

    tensors = {k.replace("ego_backbone.", "backbone.", 1): v for k, v in load_file(str(path)).items()}
    fits = set(tensors) == set(own) and all(tuple(own[k].shape) == tuple(v.shape) for k, v in tensors.items())
    return tensors if fits else None


def measure(check: dict, seeds: list[int]) -> dict:
    import torch

    from bm2cp.engine.builders import build_model
    from bm2cp.pretrained.check import check_config, packaged_ap, simulate_split, split_ap

    iou = float(check["iou"])
    table: dict[int, dict[str, float]] = {}
    for seed in seeds:
        settings = {**check, "simulate": {**check["simulate"], "seed": seed}}
        with tempfile.TemporaryDirectory() as tmp:
            root = simulate_split(tmp, settings)
            row = {"own weights": round(packaged_ap(settings, root), 2)}
            cfg = check_config(settings, root)
            torch.manual_seed(0)
            model = build_model(cfg)
            own = model.state_dict()
            for path in sorted(FOLDER.glob("lite-*.safetensors")):
                if path.stem == check["weights"]:
                    continue
                mapped = other_weights(own, path)
                if mapped is not None:
                    model.load_state_dict(mapped, strict=True)
                    row[f"{path.stem} weights"] = round(100 * split_ap(model, cfg, check["split"])[iou], 2)
            torch.manual_seed(0)
            row["random weights"] = round(100 * split_ap(build_model(cfg), cfg, check["split"])[iou], 2)
        table[seed] = row
        print(f"seed {seed}: {row}", flush=True)
    first = table[seeds[0]]
    best_other = max(v for k, v in first.items() if k != "own weights")
    floor = math.floor(10 * (first["own weights"] + best_other) / 2) / 10
    return {**check, "simulate": {**check["simulate"], "seed": seeds[0]}, "ap_floor": floor,
            "measured": {"ap_at_iou": iou, "by_seed": table,
                         "margin_points": {"below_own": round(first["own weights"] - floor, 2),
                                           "above_best_other": round(floor - best_other, 2)}}}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--measure", default=None, metavar="SEEDS",
                        help="re-measure the accuracy check's floor on these comma-separated seeds (the first is "
                        "the check's)")
    parser.add_argument("--out", type=Path, default=MANIFEST, help=f"manifest file (default {MANIFEST})")
    args = parser.parse_args(argv)

    old = yaml.safe_load(args.out.read_text()) if args.out.is_file() else {}
    check = dict(old.get("accuracy_check") or DEFAULT_CHECK)
    if args.measure:
        check = measure(check, [int(s) for s in args.measure.split(",")])
    elif "ap_floor" not in check:
        raise SystemExit("the manifest has no accuracy_check floor yet: run with --measure SEEDS")
    manifest = {
        "format": FORMAT,
        "data": DATA,
        "weights": {p.name: entry(p) for p in sorted(FOLDER.glob("lite-*.safetensors"))},
        "accuracy_check": check,
    }
    header = ("# The record of the packaged lite weights (bm2cp/pretrained/__init__.py says what each field is).\n"
              "# Generated by experiments/pretrained_manifest.py; edit that script, not this file.\n")
    args.out.write_text(header + yaml.safe_dump(manifest, sort_keys=False, width=200))
    print(f"wrote {args.out} ({len(manifest['weights'])} files, AP floor {check['ap_floor']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
