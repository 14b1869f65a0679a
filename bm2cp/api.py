"""The public Python API: the few calls a script needs, each the library path of one ``bm2cp`` command.

    from bm2cp import api

    data = api.simulate("data/demo", scenarios={"train": 2, "validate": 1, "test": 1}, frames=8)
    packaged = api.load_model("lite-no_fusion")                 # packaged weights: model, config, file
    report = api.evaluate("lite-no_fusion", data_root=data)     # = bm2cp eval; report.result, report.table
    cfg = api.experiment("lite-attention", overrides=[f"data.root={data}", "optim.epochs=1"])
    model = api.build_model(cfg)                                # untrained, as `bm2cp train` builds it
    summary = api.train(cfg, out="runs/attention")              # = bm2cp train
    trained = api.load_model(summary.run_dir)                   # a run folder, checkpoint or weights file

Contracts:

- An *experiment* is a packaged experiment name (``lite-bm2cp``; :func:`experiments` lists them), the path of
  an experiment YAML, or an :class:`~bm2cp.engine.experiment.ExperimentConfig`; ``overrides`` are the
  ``KEY=VALUE`` strings of the command line, ``imports`` the modules of ``--import`` (:mod:`bm2cp.plugins`).
- A *source* of weights is a packaged name (``lite-no_fusion``; :func:`pretrained` lists them), a run folder
  (its best checkpoint, else its last), a checkpoint folder or a ``model.safetensors``. The model is rebuilt
  from the config stored with the weights (its ``imports:`` imported first) and loaded strictly.
- Bad input raises :class:`~bm2cp.errors.BM2CPError` subclasses with one-line messages, as the commands
  print them; nothing here calls ``sys.exit``.

Defaults (batch sizes, bootstrap replicates, output paths, devices) are those of the commands, read from the
same places.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Mapping, Sequence

if TYPE_CHECKING:
    import torch

    from bm2cp.engine.evaluate import EvalReport
    from bm2cp.engine.experiment import ExperimentConfig
    from bm2cp.engine.trainer import TrainSummary

@dataclass(frozen=True)
class LoadedModel:
    """Trained weights in their model: ``model`` (in eval mode, on the asked device), the ``config`` stored
    with them, and the ``weights`` file they came from."""

    model: torch.nn.Module
    config: ExperimentConfig
    weights: Path


def experiments() -> list[str]:
    """The packaged experiment names (``bm2cp/configs/experiments``)."""
    from bm2cp.commands.train import packaged_configs

    return packaged_configs()


def pretrained() -> list[str]:
    """The packaged weights, by name (``lite-<method>``; their record: ``bm2cp/pretrained/manifest.yaml``)."""
    from bm2cp.pretrained import names

    return names()


def pretrained_weights(name: str) -> Path:
    """The file of the packaged weights ``name`` (``lite-no_fusion``)."""
    from bm2cp.pretrained import weights_path

    return weights_path(name)


def available_models() -> list[str]:
    """Every registered method (bm2cp's and those of imported or entry-point packages)."""
    from bm2cp.models.zoo import available_models as zoo_models

    return zoo_models()


def import_modules(modules: Sequence[str]) -> None:
    """Import modules of other packages that register methods or parts (what ``--import`` does)."""
    from bm2cp.plugins import import_modules as do_import

    do_import(list(modules), where="imports")


def experiment(name_or_path: str | Path, *, overrides: Sequence[str] = (),
               imports: Sequence[str] = ()) -> ExperimentConfig:
    """The experiment config of a packaged name or YAML file with ``overrides``, its ``imports:`` and
    ``imports`` imported (the latter added to the config), checked as ``bm2cp train`` checks it."""
    from bm2cp.commands.arguments import apply_imports
    from bm2cp.commands.train import resolve_config
    from bm2cp.engine.experiment import check_model_params, load_experiment

    path = resolve_config(str(name_or_path))
    cfg = load_experiment(path, list(overrides))
    apply_imports(cfg, list(imports))
    check_model_params(cfg, str(path))
    return cfg


def _config(exp: str | Path | ExperimentConfig, overrides: Sequence[str], imports: Sequence[str]) -> ExperimentConfig:
    from bm2cp.engine.experiment import ExperimentConfig

    if isinstance(exp, ExperimentConfig):
        if overrides:
            raise TypeError("overrides apply to an experiment name or file; change an ExperimentConfig directly")
        import_modules(list(imports))
        return exp
    return experiment(exp, overrides=overrides, imports=imports)


def build_model(exp: str | Path | ExperimentConfig, *, overrides: Sequence[str] = (),
                imports: Sequence[str] = ()) -> torch.nn.Module:
    """The model of an experiment with freshly initialised weights (torch's generator seeded with
    ``run.seed``, as training seeds it; the caller's random state is left as it was)."""
    import torch

    from bm2cp.engine.builders import build_model as build

    cfg = _config(exp, overrides, imports)
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(cfg.run.seed)
        return build(cfg)


def _weights_source(source: str | Path) -> Path:
    """A packaged name -> its file; any other source as a path."""
    from bm2cp.pretrained import names, weights_path

    text = str(source)
    if text in names() and not Path(text).exists():
        return weights_path(text)
    return Path(source)


def load_model(source: str | Path, *, overrides: Sequence[str] = (), imports: Sequence[str] = (),
               device: str = "cpu") -> LoadedModel:
    """The trained model of ``source`` (packaged name, run folder, checkpoint or weights file), rebuilt from
    its stored config with ``overrides``, loaded strictly, in eval mode on ``device`` (``auto``: CUDA when
    present)."""
    import torch

    from bm2cp.engine.builders import build_model as build
    from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata, resolve_checkpoint
    from bm2cp.engine.distributed import env_dist_info, resolve_device
    from bm2cp.engine.experiment import check_device_available, experiment_from_yaml

    weights, _ = resolve_checkpoint(_weights_source(source))
    import_modules(list(imports))
    cfg = experiment_from_yaml(read_model_metadata(weights).get("config", ""), f"{weights} (stored config)",
                               list(overrides))
    check_device_available(device, where="device")
    with torch.random.fork_rng(devices=[]):  # the weights replace the initialisation: leave the caller's RNG
        model = build(cfg)
    load_model_weights(model, weights, model_name=cfg.model.name)
    return LoadedModel(model=model.eval().to(resolve_device(device, env_dist_info())), config=cfg, weights=weights)


def train(exp: str | Path | ExperimentConfig, *, out: str | Path | None = None, overrides: Sequence[str] = (),
          imports: Sequence[str] = (), resume: bool = False) -> TrainSummary:
    """Train an experiment into the run folder ``out`` (default: ``run.out_dir``, else ``runs/<name>``), as
    ``bm2cp train`` does (``resume``: continue from the folder's last checkpoint)."""
    from bm2cp.commands.train import resolve_config
    from bm2cp.engine.experiment import ExperimentConfig
    from bm2cp.engine.trainer import train as run_training

    config_file = None if isinstance(exp, ExperimentConfig) else resolve_config(str(exp))
    cfg = _config(exp, overrides, imports)
    if out is not None:
        cfg.run.out_dir = str(out)
    return run_training(cfg, run_dir=Path(cfg.run.out_dir), resume=resume, config_file=config_file)


def evaluate(source: str | Path, *, split: str | None = None, data_root: str | Path | None = None,
             overrides: Sequence[str] = (), imports: Sequence[str] = (), out: str | Path | None = None,
             save_predictions: str | Path | None = None, bootstrap: int | None = None,
             device: str | None = None) -> EvalReport:
    """``bm2cp eval`` of ``source`` (packaged name, run folder, checkpoint or weights file) on ``split``
    (default: the stored test split) of ``data_root`` (default: the stored ``data.root``). Returns the report:
    ``result`` (what the result file holds: AP, recall, communication, the setting), ``table`` (printed by the
    command), ``result_path``. ``bootstrap``: replicates of AP's intervals (default: the command's; 0: none)."""
    from bm2cp.engine.evaluate import EvalRequest, evaluate_checkpoint

    extra = [f"data.root={Path(data_root).resolve()}"] if data_root is not None else []
    request = EvalRequest(path=_weights_source(source), overrides=list(overrides) + extra, split=split,
                          device=device, out=None if out is None else Path(out),
                          save_predictions=None if save_predictions is None else Path(save_predictions),
                          imports=list(imports))
    if bootstrap is not None:
        request.bootstrap = int(bootstrap)
    report = evaluate_checkpoint(request)
    if report is None:  # only other ranks of a torchrun job get none
        raise RuntimeError("evaluate: this process is not rank 0 of a distributed job; rank 0 holds the report")
    return report


def simulate(out: str | Path, *, preset: str = "opv2v-lite", scenarios: Mapping[str, int] | None = None,
             frames: int | None = None, seed: int | None = None, workers: int | None = None,
             overrides: Sequence[str] = (), progress: bool = False) -> Path:
    """``bm2cp simulate``: a synthetic V2X dataset at ``out`` (resumed when present) from ``preset`` (or a sim
    YAML) with ``overrides``; ``scenarios`` per split, e.g. ``{"train": 2, "test": 1}``. Unset arguments take
    the command's defaults. Returns the dataset root."""
    from bm2cp.commands import simulate as command

    argv = ["--out", str(out), "--preset", preset]
    if scenarios is not None:
        argv += ["--scenarios", ",".join(f"{split}={int(n)}" for split, n in scenarios.items())]
    for flag, value in (("--frames", frames), ("--seed", seed), ("--workers", workers)):
        if value is not None:
            argv += [flag, str(int(value))]
    if not progress:
        argv.append("--no-progress")
    parser = argparse.ArgumentParser(prog="bm2cp.api.simulate")
    command.add_arguments(parser)
    command.run(parser.parse_args(argv + ["--", *overrides] if overrides else argv))
    return Path(out)


__all__ = ["LoadedModel", "available_models", "build_model", "evaluate", "experiment", "experiments",
           "import_modules", "load_model", "pretrained", "pretrained_weights", "simulate", "train"]
