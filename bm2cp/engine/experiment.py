"""The experiment config: data, model, optimiser and run settings of one training / evaluation job.

``load_experiment(path, overrides)`` reads a YAML file with :func:`bm2cp.config.load_config` (strict: an unknown
key or a wrong type names the key and the file) and applies ``KEY=VALUE`` overrides (``optim.lr=1e-3``,
``data.cooperative.max_agents=3``). Path rules:

- ``data.root`` / ``run.out_dir`` written *in a config file* are relative to that file (config.py's rule for
  ``root`` / ``*_dir``); given as an override they are relative to the working directory.
- Left empty they default to ``data/<data.name>`` and ``runs/<config file stem>`` under the working directory,
  which is how the packaged experiment configs find the dataset (``bm2cp simulate`` writes ``data/opv2v-lite``)
  without any absolute path in them.

The resolved config (every default filled in, paths made absolute) is written to ``<run>/config.yaml`` and into
every checkpoint, so a run can be re-evaluated or reproduced from it alone. Its ``imports`` (modules of other
packages that register methods or parts, :mod:`bm2cp.plugins`) are imported whenever a config is loaded, from a
file or from a checkpoint.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from bm2cp.config import config_from_dict, config_to_dict, load_config, load_yaml_text, ranged, short_repr
from bm2cp.data.augment import AugmentConfig
from bm2cp.data.cooperative import CooperativeConfig
from bm2cp.data.sensors import SensorDropoutConfig
from bm2cp.errors import ConfigError


#: Largest side (pixels) of the model's camera input, ``data.image_size``: the camera tensors of a batch scale
#: with its square (agents x cameras x 3 x H x W). 2048 admits a 1080 x 1920 DAIR image at full size.
MAX_IMAGE_SIDE = 2048
#: Most data-loader worker processes (``data.num_workers``): each one holds a copy of the dataset's state.
MAX_WORKERS = 64


@dataclass(kw_only=True)
class DataConfig:
    """Where the data is and how samples are formed.

    Attributes:
        name: dataset name; the default location is ``data/<name>`` under the working directory.
        root: dataset folder (OPV2V or DAIR-V2X-C layout, detected on open); empty = ``data/<name>``.
        train_split, val_split, test_split: split names of the reader.
        cooperative: ego choice, comm range, max agents, evaluation range, noise, delay, sensors.
        augment: global augmentation of training samples; ``null`` = none.
        image_size: ``[H, W]`` model input size of camera images (intrinsics updated with them).
        resize_size: ``[H, W]`` the images are resized to before a bottom-aligned, horizontally centred crop of
            ``image_size``; ``null`` = resize straight to ``image_size``. Keeping the source aspect here keeps
            ``fx == fy``.
        sensor_dropout: random drop of an agent's LiDAR or cameras in training; ``null`` = off.
        num_workers: data-loader worker processes (0 = load in the training process).
        max_frames: use at most this many frames of each split (quick runs; ``null`` = all).
    """

    name: str = "opv2v-lite"
    root: str = ""
    train_split: str = "train"
    val_split: str = "validate"
    test_split: str = "test"
    cooperative: CooperativeConfig = field(default_factory=CooperativeConfig)
    augment: AugmentConfig | None = field(default_factory=AugmentConfig)
    image_size: tuple[int, int] = ranged((128, 256), ge=8, le=MAX_IMAGE_SIDE)
    resize_size: tuple[int, int] | None = ranged(None, ge=8, le=2 * MAX_IMAGE_SIDE)
    sensor_dropout: SensorDropoutConfig | None = None
    num_workers: int = ranged(0, ge=0, le=MAX_WORKERS)
    max_frames: int | None = ranged(None, ge=1, le=1_000_000_000)

    def __post_init__(self) -> None:
        if self.resize_size is not None and not all(r >= i for r, i in zip(self.resize_size, self.image_size)):
            raise ConfigError(f"data.resize_size: {list(self.resize_size)} must be at least data.image_size "
                              f"{list(self.image_size)} (the crop is taken from the resized image)")
        if self.max_frames is not None and self.max_frames < 1:
            raise ConfigError(f"data.max_frames: {self.max_frames} must be >= 1 or null")

    @property
    def dataset_root(self) -> Path:
        return Path(self.root) if self.root else Path("data") / self.name


@dataclass(kw_only=True)
class ModelSection:
    """Which zoo model and its settings (``bm2cp.models.zoo.build_model(name, params)``).

    ``init_from``: optional weights file (safetensors, e.g. a packaged ``bm2cp/pretrained/lite-<m>.safetensors``)
    that initialises a fresh run, to fine-tune it; a resumed run loads its own checkpoint instead.
    """

    name: str = "bm2cp"
    params: dict[str, Any] = field(default_factory=dict)
    init_from: str = ""


MAX_EPOCHS = 100_000


@dataclass(kw_only=True)
class OptimConfig:
    """Adam with a multi-step (Lang et al., CVPR 2019, with OpenCOOD's OPV2V settings) or warm-up + cosine schedule (``bm2cp.engine.schedule``).

    Attributes:
        lr: initial (multistep) or peak (cosine) learning rate; weight_decay: Adam's L2 term
            (``torch.optim.Adam(weight_decay=...)``).
        schedule: ``multistep`` or ``cosine``.
        milestones: epochs at which the rate is multiplied by ``gamma`` (multistep).
        warmup_epochs: cosine warm-up length in epochs (may be fractional); min_lr_factor: the cosine's final
            rate as a fraction of ``lr``.
        epochs: training epochs; batch_size: samples per step *per process*.
        grad_clip: max global gradient norm, ``null`` = no clipping.
    """

    # Bounds: Adam moves every weight by about ``lr`` per step, so a rate above 1 only diverges; an L2 term above 1
    # outweighs any loss; betas in [0, 1) is torch.optim.Adam's own rule (checked at load, before any data is
    # opened); ``gamma`` is a decay factor.
    lr: float = ranged(2e-3, gt=0.0, le=1.0)
    weight_decay: float = ranged(1e-4, ge=0.0, le=1.0)
    betas: tuple[float, float] = ranged((0.9, 0.999), ge=0.0, lt=1.0)
    schedule: str = "multistep"
    milestones: list[int] = ranged(default_factory=lambda: [10, 20], ge=0, le=MAX_EPOCHS)
    gamma: float = ranged(0.1, gt=0.0, le=1.0)
    warmup_epochs: float = ranged(0.5, ge=0.0, le=MAX_EPOCHS)
    min_lr_factor: float = ranged(0.01, gt=0.0, le=1.0)
    epochs: int = ranged(30, ge=1, le=MAX_EPOCHS)
    batch_size: int = ranged(2, ge=1, le=4096)
    grad_clip: float | None = ranged(10.0, gt=0.0, le=1e6)

    def __post_init__(self) -> None:
        if self.schedule not in ("multistep", "cosine"):
            raise ConfigError(f"optim.schedule: {short_repr(self.schedule)} is not one of multistep, cosine")
        if not 0 <= self.warmup_epochs < self.epochs or not 0 < self.min_lr_factor <= 1:
            raise ConfigError(f"optim.warmup_epochs ({self.warmup_epochs}) must be in [0, epochs) and "
                              f"optim.min_lr_factor ({self.min_lr_factor}) in (0, 1]")


@dataclass(kw_only=True)
class EvalConfig:
    """AP settings: IoU thresholds and global (default) or per-frame score sorting (OpenCOOD's eval_utils ranks globally)."""

    iou_thresholds: tuple[float, ...] = ranged((0.3, 0.5, 0.7), gt=0.0, le=1.0)
    global_sort: bool = True

    def __post_init__(self) -> None:
        if not self.iou_thresholds:
            raise ConfigError("eval.iou_thresholds: give at least one IoU threshold")


#: What ``run.device`` / ``--device`` accept (RunConfig's docstring); anything else is refused before torch sees it.
_DEVICE = re.compile(r"auto|cpu|cuda(:[0-9]{1,4})?")


@dataclass(kw_only=True)
class RunConfig:
    """Where and how the job runs.

    Attributes:
        out_dir: run folder; empty = ``runs/<config stem>`` under the working directory.
        seed: seed of model initialisation, data order, augmentation and model randomness.
        device: ``auto`` (CUDA when present), ``cpu``, ``cuda`` or ``cuda:<i>``.
        log_interval: optimiser steps between loss logs (TensorBoard, ``metrics.jsonl``, progress bar).
        val_interval: epochs between validations (the last epoch is always validated).
        ckpt_interval: optimiser steps between mid-epoch checkpoints (0 = only at the end of each epoch).
        keep_last: step checkpoints kept besides the best one.
        best_metric: ``ap@<iou>`` that selects the best checkpoint.
        progress: show a progress bar (rank 0).
        tensorboard: write TensorBoard events to ``<run>/tensorboard``.
        find_unused_parameters: DDP setting; True for models whose parts are skipped for some batches.
        sync_batchnorm: convert BatchNorm to SyncBatchNorm under DDP (batches of 1-2 per GPU).
    """

    out_dir: str = ""
    seed: int = ranged(0, ge=0, lt=2**31)  # the data-order and per-rank seeds multiply it into torch's 64-bit seeds
    device: str = "auto"
    log_interval: int = ranged(10, ge=1, le=2**62)
    val_interval: int = ranged(1, ge=1, le=MAX_EPOCHS)
    ckpt_interval: int = ranged(0, ge=0, le=2**62)
    keep_last: int = ranged(2, ge=1, le=10_000)
    best_metric: str = "ap@0.5"
    progress: bool = True
    tensorboard: bool = True
    find_unused_parameters: bool = True
    sync_batchnorm: bool = False

    def __post_init__(self) -> None:
        if not _DEVICE.fullmatch(self.device):
            raise ConfigError(f"run.device: {short_repr(self.device)} is not one of auto, cpu, cuda, cuda:<index>")
        if not self.best_metric.startswith("ap@"):
            raise ConfigError(f"run.best_metric: {short_repr(self.best_metric)} must be 'ap@<iou>', e.g. 'ap@0.5'")


@dataclass(kw_only=True)
class ExperimentConfig:
    """One experiment. ``name`` labels logs and the default run folder. ``imports``: modules of other packages
    that register the methods or parts the experiment names, imported when the config is loaded
    (:mod:`bm2cp.plugins`); the resolved config keeps them, so a checkpoint names the code it needs."""

    name: str = "experiment"
    imports: list[str] = field(default_factory=list)
    data: DataConfig = field(default_factory=DataConfig)
    model: ModelSection = field(default_factory=ModelSection)
    optim: OptimConfig = field(default_factory=OptimConfig)
    eval: EvalConfig = field(default_factory=EvalConfig)
    run: RunConfig = field(default_factory=RunConfig)

    def __post_init__(self) -> None:
        from bm2cp.plugins import check_module_names

        check_module_names(self.imports, where="imports")
        thresholds = {f"ap@{t:g}" for t in self.eval.iou_thresholds}
        if self.run.best_metric not in thresholds:
            raise ConfigError(f"run.best_metric: {short_repr(self.run.best_metric)} is not one of "
                              f"{sorted(thresholds)} (eval.iou_thresholds)")


def check_device_available(device: str, *, where: str, local_rank: int = 0) -> None:
    """ConfigError naming ``where`` (``run.device`` or a flag) when ``device`` is not on this machine.

    Checked before the model and data are built; ``cuda`` means ``cuda:<local_rank>``, as in
    :func:`bm2cp.engine.distributed.resolve_device`.
    """
    if not _DEVICE.fullmatch(device):
        raise ConfigError(f"{where}: {short_repr(device)} is not one of auto, cpu, cuda, cuda:<index>")
    if device in ("auto", "cpu"):
        return
    import torch

    index = int(device.split(":", 1)[1]) if ":" in device else local_rank
    count = torch.cuda.device_count() if torch.cuda.is_available() else 0
    if index >= count:
        raise ConfigError(f"{where}: {short_repr(device)} asks for CUDA device {index}, this machine has {count} "
                          "(use cpu or auto)")


def load_experiment(path: str | Path, overrides: list[str] | None = None) -> ExperimentConfig:
    """Read an experiment YAML with ``KEY=VALUE`` overrides; fills ``run.out_dir`` and ``data.root`` defaults."""
    cfg = load_config(ExperimentConfig, path, overrides)
    if not cfg.run.out_dir:
        cfg.run.out_dir = str(Path("runs") / Path(path).stem)
    import_experiment_modules(cfg, str(path))
    return cfg


def import_experiment_modules(cfg: ExperimentConfig, source: str) -> None:
    """Import the config's ``imports`` (a ConfigError naming ``source`` and the module when one fails)."""
    from bm2cp.plugins import import_modules

    import_modules(cfg.imports, where=f"{source}: imports")


def check_model_params(cfg: ExperimentConfig, source: str) -> None:
    """Resolve a zoo model's ``model.params`` against its typed settings (ranges included), so that a bad value
    is refused as a ConfigError naming the key and ``source`` before a model is built; a model the zoo does not
    know is left to the builder."""
    from bm2cp.models.zoo import is_registered, resolved_params

    if not is_registered(cfg.model.name):
        return
    try:
        resolved_params(cfg.model.name, cfg.model.params)
    except ConfigError as exc:
        raise ConfigError(f"{source}: model.params: {exc}") from None


def experiment_from_yaml(text: str, source: str, overrides: list[str] | None = None) -> ExperimentConfig:
    """Rebuild a config from its dumped YAML (a run's ``config.yaml`` or a checkpoint's metadata)."""
    data = load_yaml_text(text, source) or {}
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: expected a mapping at the top level")
    cfg = config_from_dict(ExperimentConfig, data, source, overrides)
    import_experiment_modules(cfg, source)
    return cfg


def resolved_yaml(cfg: ExperimentConfig) -> str:
    """The config as YAML with defaults filled in and the dataset / run paths made absolute; a zoo model's
    ``params`` are its complete settings (:func:`bm2cp.models.zoo.resolved_params`), so the stored run does not
    depend on the presets it was built from. ``imports`` lists the config's and the modules outside bm2cp that
    registered the model and the parts it names (:func:`bm2cp.plugins.providers`)."""
    from bm2cp.models.zoo import is_registered, resolved_params
    from bm2cp.plugins import merged, providers

    data = config_to_dict(cfg)
    if is_registered(cfg.model.name):
        data["model"]["params"] = resolved_params(cfg.model.name, cfg.model.params)
        data["imports"] = merged(cfg.imports, providers(cfg.model.name, data["model"]["params"]))
    data["data"]["root"] = str(cfg.data.dataset_root.resolve())
    data["run"]["out_dir"] = str(Path(cfg.run.out_dir).resolve()) if cfg.run.out_dir else ""
    return yaml.safe_dump(data, sort_keys=False)
