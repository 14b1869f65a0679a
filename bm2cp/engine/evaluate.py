"""Evaluate a checkpoint: rebuild the model from the config stored in it, apply the evaluation settings
(split, collaboration switch, pose correction, localization noise, sensors, max agents, AP ranking), run
inference (sharded over ranks under ``torchrun``), score, and write the result file, the predictions file and
BEV pictures.

Everything that can be checked without the model and data is checked first: the checkpoint's metadata, the
settings, the device and every output path, so a bad input fails in one line before any inference. Results go
to ``<run>/eval/`` for a run's checkpoint and to ``./eval/<checkpoint name>/`` (the working directory)
otherwise: never next to a bare weights file, which may lie inside the installed package.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import torch
from torch.utils.data import DataLoader

from bm2cp.config import field_range
from bm2cp.data.cooperative import CooperativeConfig
from bm2cp.data.io import write_json, write_yaml
from bm2cp.data.names import check_name
from bm2cp.data.sensors import check_setting_fits_model
from bm2cp.engine import builders
from bm2cp.engine.checkpoint import MODEL_FILE, load_model_weights, read_model_metadata, resolve_checkpoint
from bm2cp.engine.checkpoint_checks import metadata_counter
from bm2cp.engine.distributed import init_distributed, env_dist_info, resolve_device, shutdown_distributed
from bm2cp.eval.scoring import Scores, score_frames, write_predictions
from bm2cp.engine.experiment import ExperimentConfig, check_device_available, check_model_params, experiment_from_yaml
from bm2cp.engine.fusion_switch import current_strategy, switch_fusion
from bm2cp.engine.inference import gather_frames, run_inference
from bm2cp.engine.sampling import ShardSampler
from bm2cp.eval.bootstrap import DEFAULT_REPLICATES, DEFAULT_SEED, ap_intervals
from bm2cp.eval.report import format_table, with_intervals
from bm2cp.eval.scenes import scenario_units
from bm2cp.errors import ConfigError
from bm2cp.output_paths import PathRole, check_no_clash, check_output_file, check_output_folder


@dataclass(kw_only=True)
class EvalRequest:
    """What to evaluate and how (the flags of ``bm2cp eval``); ``None`` keeps the trained setting."""

    path: Path
    overrides: list[str] = field(default_factory=list)
    split: str | None = None
    fusion: str | None = None
    pose_correction: bool = False  # BM2CP-robust: correct the shared poses first (bm2cp.models.robust)
    pose_boxes: str = "lidar"  # the sensors of each agent's own boxes for the correction: "lidar" or "all"
    noise_std: float | None = None
    sensors: str | None = None
    max_agents: int | None = None
    max_cameras: int | None = None
    global_sort: bool = True
    bootstrap: int = DEFAULT_REPLICATES  # replicates of AP's bootstrap interval over scenes (0: none)
    bootstrap_seed: int = DEFAULT_SEED
    batch_size: int | None = None
    device: str | None = None
    viz: int = 0
    save_predictions: Path | None = None
    out: Path | None = None
    name: Callable[[str], str] | None = None  # split -> default result file stem
    imports: list[str] = field(default_factory=list)  # --import: modules imported before the stored config's


@dataclass
class EvalReport:
    scores: Scores
    result: dict[str, Any]
    table: str
    result_path: Path
    predictions_path: Path | None
    pictures: list[Path]


def noise_overrides(std: float) -> list[str]:
    """``--noise-std``'s overrides: the common protocol, the same std in metres (x, y) and degrees (yaw)."""
    for name in ("noise_xy_std", "noise_yaw_std"):
        bounds = field_range(CooperativeConfig, name)
        if bounds is not None and not bounds.admits(std):
            raise ConfigError(f"--noise-std {std:g}: must be in {bounds} (data.cooperative.{name})")
    return [f"data.cooperative.noise_xy_std={std!r}", f"data.cooperative.noise_yaw_std={std!r}"]


def flag_overrides(req: EvalRequest) -> list[str]:
    """The evaluation flags that set config keys, as the ``KEY=VALUE`` overrides they stand for (one source of
    truth: the config's own validation applies to them)."""
    out = []
    if req.noise_std is not None:
        out += noise_overrides(req.noise_std)
    if req.sensors is not None:
        out.append(f"data.cooperative.sensors={json.dumps(req.sensors)}")
    if req.max_agents is not None:
        out.append(f"data.cooperative.max_agents={int(req.max_agents)}")
    if req.max_cameras is not None:
        out.append(f"data.cooperative.max_cameras={int(req.max_cameras)}")
    if req.batch_size is not None:
        out.append(f"optim.batch_size={int(req.batch_size)}")
    out.append(f"eval.global_sort={'true' if req.global_sort else 'false'}")
    return out


def evaluation_config(req: EvalRequest, metadata: dict[str, str], source: str) -> ExperimentConfig:
    """The stored config with the request's overrides and flags (:func:`flag_overrides`) applied; the
    request's ``imports`` are imported first, then the stored config's (:mod:`bm2cp.plugins`)."""
    from bm2cp.plugins import import_modules, merged

    import_modules(req.imports, where="--import")
    cfg = experiment_from_yaml(metadata.get("config", ""), f"{source} (stored config)",
                               list(req.overrides) + flag_overrides(req))
    cfg.imports = merged(cfg.imports, req.imports)
    check_model_params(cfg, f"{source} (stored config)")
    local_rank = env_dist_info().local_rank
    if req.device is not None:
        check_device_available(req.device, where="--device", local_rank=local_rank)
        cfg.run.device = req.device
    check_device_available(cfg.run.device, where=f"{source}: stored run.device (choose one with --device)",
                           local_rank=local_rank)
    return cfg


def default_result_path(weights: Path, run_dir: Path | None, stem: str) -> Path:
    """``<run>/eval/<stem>.yaml`` for a run's checkpoint, else ``./eval/<checkpoint name>/<stem>.yaml`` in the
    working directory (a bare weights file may be inside the installed package, which is no place to write)."""
    if run_dir is not None:
        return run_dir / "eval" / f"{stem}.yaml"
    name = weights.parent.name if weights.name == MODEL_FILE else weights.stem
    return Path.cwd() / "eval" / name / f"{stem}.yaml"


def checkpoint_inputs(weights: Path, run_dir: Path | None, cfg: ExperimentConfig) -> list[PathRole]:
    """What evaluating (or replaying) a checkpoint reads, or needs intact afterwards: the weights file, the run's
    ``config.yaml`` and ``checkpoints/`` folder (``--resume`` and later evaluations use them) and the dataset
    root (:func:`bm2cp.output_paths.check_no_clash`)."""
    roles = [PathRole("the checkpoint", weights), PathRole("the dataset root (data.root)", cfg.data.dataset_root,
                                                           folder=True)]
    if run_dir is not None:
        roles += [PathRole("the run's config", run_dir / "config.yaml"),
                  PathRole("the run's checkpoints folder", run_dir / "checkpoints", folder=True)]
    return roles


def evaluate_checkpoint(
    req: EvalRequest,
    *,
    build_model: Callable[[ExperimentConfig], torch.nn.Module] = builders.build_model,
    build_dataset: Callable[..., Any] = builders.build_dataset,
    build_collate: Callable[[ExperimentConfig], Callable] = builders.build_collate,
) -> EvalReport | None:
    """Run the evaluation of ``req``; returns the report on rank 0 (``None`` on other ranks)."""
    weights, run_dir = resolve_checkpoint(req.path)
    metadata = read_model_metadata(weights)
    cfg = evaluation_config(req, metadata, str(weights))
    split = req.split or cfg.data.test_split
    stem = req.name(split) if req.name is not None else split
    out = req.out if req.out is not None else default_result_path(weights, run_dir, stem)
    out_what = "result file" if req.out is None else "--out"
    check_output_file(out, out_what)
    if req.save_predictions is not None:
        check_output_file(req.save_predictions, "--save-predictions")
    viz = out.parent / f"{out.stem}_viz" if req.viz > 0 else None
    if viz is not None:
        check_output_folder(viz, "--viz folder")
    check_no_clash(inputs=checkpoint_inputs(weights, run_dir, cfg),
                   outputs=[PathRole(out_what, out), PathRole("--save-predictions", req.save_predictions),
                            PathRole("--viz folder", viz, folder=True)])

    device = resolve_device(cfg.run.device, env_dist_info())
    info = init_distributed(device)
    try:
        model = build_model(cfg)
        check_setting_fits_model(cfg.data.cooperative.sensor_setting, builders.model_modalities(model),
                                 model=cfg.model.name,
                                 where="--sensors" if req.sensors is not None else "data.cooperative.sensors")
        load_model_weights(model, weights, model_name=cfg.model.name)
        strategy = current_strategy(model)
        if req.fusion is not None:
            strategy = switch_fusion(model, req.fusion, model_name=cfg.model.name)
        if req.pose_correction:
            from bm2cp.models.robust import LocalBoxesConfig, PoseCorrectionConfig, pose_corrected

            try:
                boxes = LocalBoxesConfig(sensors=req.pose_boxes)
            except ValueError as exc:
                raise ConfigError(f"--pose-boxes: {exc}") from None
            model = pose_corrected(model, model_name=cfg.model.name, config=PoseCorrectionConfig(boxes=boxes))
            strategy = f"{strategy} + pose-corrected ({req.pose_boxes} boxes)"
        model.to(device)
        dataset = build_dataset(cfg, split, training=False, modalities=builders.model_modalities(model))
        if len(dataset) == 0:
            raise ConfigError(f"{cfg.data.dataset_root}: split {split!r} has no frames to evaluate")
        shard = ShardSampler(len(dataset), rank=info.rank, world_size=info.world_size)
        loader = DataLoader(dataset, batch_size=cfg.optim.batch_size, sampler=shard, collate_fn=build_collate(cfg),
                            num_workers=cfg.data.num_workers, pin_memory=device.type == "cuda",
                            generator=torch.Generator().manual_seed(cfg.run.seed))
        frames = run_inference(model, loader, shard.indices, device=device,
                               progress=info.is_main and cfg.run.progress, desc=f"eval {split}")
        frames = gather_frames(frames, device)
    finally:
        shutdown_distributed()
    if not info.is_main:
        return None

    scores = score_frames(frames, cfg.eval)
    coop = cfg.data.cooperative
    setting = {
        "checkpoint": str(weights), "model": cfg.model.name,
        "checkpoint_epoch": metadata_counter(weights, metadata, "epoch") or 0,
        "checkpoint_step": metadata_counter(weights, metadata, "step") or 0,
        "dataset": str(cfg.data.dataset_root.resolve()), "split": split, "collaboration": strategy,
        "noise_xy_std": coop.noise_xy_std, "noise_yaw_std_deg": coop.noise_yaw_std, "sensors": str(coop.sensor_setting),
        "max_agents": coop.max_agents, "max_cameras": coop.max_cameras, "comm_range": coop.comm_range,
        "pose_correction": bool(req.pose_correction),
    }
    if req.pose_correction:
        setting["pose_boxes"] = req.pose_boxes
    intervals = None
    if req.bootstrap > 0 and scores.matched is not None:
        intervals = ap_intervals(scores.matched, units=scenario_units(scenarios=[f.scenario for f in frames]),
                                 replicates=req.bootstrap, seed=req.bootstrap_seed)
    result = {**setting, **with_intervals(scores.to_dict(), intervals)}
    if req.pose_correction and info.world_size == 1:  # diagnostic vs clean poses, this process's frames only
        result["pose_errors"] = model.summary()
    out.parent.mkdir(parents=True, exist_ok=True)
    (write_json if out.suffix.lower() == ".json" else write_yaml)(out, result)

    if req.save_predictions is not None:
        req.save_predictions.parent.mkdir(parents=True, exist_ok=True)
        write_predictions(req.save_predictions, frames, split=split, metadata=setting)

    pictures: list[Path] = []
    if req.viz > 0:
        from bm2cp.viz.bev_plot import plot_frame

        folder = out.parent / f"{out.stem}_viz"
        for f in frames[: req.viz]:
            scenario = check_name(folder, f.scenario, "scenario name")  # from the dataset: never a path escape
            path = folder / f"{f.index:05d}_{scenario}_{f.timestamp:06d}.png"
            plot_frame(path, f, dataset[f.index], pc_range=coop.pc_range)
            pictures.append(path)

    table = format_table(scores.result, title=f"{cfg.model.name} on {split} ({strategy}) -- {weights}",
                         intervals=intervals)
    if scores.mean_value_elements is not None and scores.result.comm_frames:
        table += f"\nfeature values only: mean {scores.mean_value_elements:.1f}/frame"
    errors = result.get("pose_errors") or {}
    if errors:
        table += (f"\npose error of {errors['collaborators']} collaborators vs clean poses: "
                  f"xy {errors['xy_error_before_m']:.3f} -> {errors['xy_error_after_m']:.3f} m, "
                  f"yaw {errors['yaw_error_before_deg']:.3f} -> {errors['yaw_error_after_deg']:.3f} deg")
    return EvalReport(scores=scores, result=result, table=table, result_path=out,
                      predictions_path=req.save_predictions, pictures=pictures)
