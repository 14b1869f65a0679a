"""The fresh-data accuracy check of the packaged weights (the manifest's ``accuracy_check`` section).

One packaged model (the cheapest meaningful one, ``lite-no_fusion``) is built from its packaged experiment,
loaded with the packaged file, and evaluated on a small split simulated anew with the manifest's simulator
settings (``simulate``: preset, scenarios, frames, seed, overrides; the LiDAR-only model reads no images, so
the check renders none). Its AP at ``iou`` must reach ``ap_floor``. The floor lies between the AP of these
weights and the AP that the other packaged methods' weights reach in the same model on the same split
(``experiments/pretrained_manifest.py --measure`` measures both and sets it), so a file swapped for another
method's, or for random weights, falls below it.

The split is a function of its seed and settings: the same on every run of one machine; the ray casting of
another machine may place a few points differently, which the floor's margin absorbs.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import torch
from torch.utils.data import DataLoader

from bm2cp.errors import ConfigError


def check_settings(manifest: Mapping[str, Any]) -> dict[str, Any]:
    """The manifest's ``accuracy_check`` section, checked to hold what the check reads."""
    check = manifest.get("accuracy_check")
    need = ("weights", "experiment", "simulate", "split", "iou", "ap_floor")
    if not isinstance(check, dict) or any(k not in check for k in need):
        raise ConfigError(f"manifest: accuracy_check must be a mapping with {', '.join(need)}")
    return check


def simulate_split(out: str | Path, check: Mapping[str, Any]) -> Path:
    """Simulate the check's split into ``out`` (resumed when already there); returns the dataset root."""
    from bm2cp.sim.config import load_sim_config
    from bm2cp.sim.runner import RunPlan, run_plan

    sim = check["simulate"]
    cfg = load_sim_config(str(sim["preset"]), [str(o) for o in sim.get("overrides", [])])
    plan = RunPlan(counts={str(k): int(v) for k, v in sim["scenarios"].items()}, frames=int(sim["frames"]),
                   seed=int(sim["seed"]))
    run_plan(cfg=cfg, plan=plan, out=out, progress=False)
    return Path(out)


def check_config(check: Mapping[str, Any], data_root: str | Path):
    """The packaged experiment of the check on ``data_root``, on the CPU, loading in this process."""
    from bm2cp.commands.train import resolve_config
    from bm2cp.engine.experiment import load_experiment

    return load_experiment(resolve_config(str(check["experiment"])),
                           [f"data.root={Path(data_root).resolve()}", "run.device=cpu", "data.num_workers=0"])


def split_ap(model: torch.nn.Module, cfg, split: str) -> dict[float, float]:
    """AP (fractions) by IoU threshold of ``model`` on ``split`` of ``cfg``'s data, as ``bm2cp eval`` scores it."""
    from bm2cp.engine import builders
    from bm2cp.engine.inference import run_inference
    from bm2cp.eval.scoring import score_frames

    model.eval()
    dataset = builders.build_dataset(cfg, split, training=False, modalities=builders.model_modalities(model))
    if len(dataset) == 0:
        raise ConfigError(f"{cfg.data.dataset_root}: split {split!r} has no frames to check on")
    loader = DataLoader(dataset, batch_size=cfg.optim.batch_size, collate_fn=builders.build_collate(cfg),
                        generator=torch.Generator().manual_seed(cfg.run.seed))
    frames = run_inference(model, loader, list(range(len(dataset))), device=torch.device("cpu"), progress=False,
                           desc="accuracy check")
    return dict(score_frames(frames, cfg.eval).result.ap)


def packaged_ap(check: Mapping[str, Any], data_root: str | Path, *, weights: Path | None = None) -> float:
    """AP at the check's IoU (in points) of the check's experiment loaded with ``weights`` (default: the
    packaged file the check names) on the split at ``data_root``."""
    from bm2cp.engine.builders import build_model
    from bm2cp.engine.checkpoint import load_model_weights
    from bm2cp.pretrained import weights_path

    cfg = check_config(check, data_root)
    with torch.random.fork_rng(devices=[]):
        model = build_model(cfg)
    load_model_weights(model, weights or weights_path(str(check["weights"])), model_name=cfg.model.name)
    return 100.0 * split_ap(model, cfg, str(check["split"]))[float(check["iou"])]


__all__ = ["check_config", "check_settings", "packaged_ap", "simulate_split", "split_ap"]
