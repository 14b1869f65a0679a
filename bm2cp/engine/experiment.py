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
every checkpoint, so a run can be re-evaluated or reproduced from it alone.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from bm2cp.config import config_from_dict, config_to_dict, load_config, load_yaml_text, short_repr
from bm2cp.data.augment import AugmentConfig
from bm2cp.data.cooperative import CooperativeConfig
from bm2cp.data.sensors import SensorDropoutConfig
from bm2cp.errors import ConfigError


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
    image_size: tuple[int, int] = (128, 256)
    resize_size: tuple[int, int] | None = None
    sensor_dropout: SensorDropoutConfig | None = None
    num_workers: int = 0
    max_frames: int | None = None

    def __post_init__(self) -> None:
        if self.num_workers < 0:
            raise ConfigError(f"data.num_workers: {self.num_workers} must be >= 0")
        if min(self.image_size) <= 0:
            raise ConfigError(f"data.image_size: {list(self.image_size)} must be positive [H, W]")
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

    lr: float = 2e-3
    weight_decay: float = 1e-4
    betas: tuple[float, float] = (0.9, 0.999)
    schedule: str = "multistep"
    milestones: list[int] = field(default_factory=lambda: [10, 20])
    gamma: float = 0.1
    warmup_epochs: float = 0.5
    min_lr_factor: float = 0.01
    epochs: int = 30
    batch_size: int = 2
    grad_clip: float | None = 10.0

    def __post_init__(self) -> None:
        # Bounds: Adam moves every weight by about ``lr`` per step, so a rate above 1 only diverges; an L2 term
        # above 1 outweighs any loss; betas in [0, 1) is torch.optim.Adam's own rule (checked here, before any
        # data is opened); ``gamma`` is a decay factor. NaN fails every comparison, hence the isfinite checks.
        _check_range("optim.lr", self.lr, low=0.0, high=1.0, low_open=True)
        _check_range("optim.weight_decay", self.weight_decay, low=0.0, high=1.0)
        for i, beta in enumerate(self.betas):
            _check_range(f"optim.betas[{i}]", beta, low=0.0, high=1.0, high_open=True)
        _check_range("optim.gamma", self.gamma, low=0.0, high=1.0, low_open=True)
        if any(m < 0 for m in self.milestones):
            raise ConfigError(f"optim.milestones: {short_repr(self.milestones)} must be epochs >= 0")
        if self.epochs < 1 or self.batch_size < 1:
            raise ConfigError(f"optim.epochs ({self.epochs}) and batch_size ({self.batch_size}) must be >= 1")
        if self.grad_clip is not None and not (math.isfinite(self.grad_clip) and self.grad_clip > 0):
            raise ConfigError(f"optim.grad_clip: {self.grad_clip} must be a finite positive number or null")
        if self.schedule not in ("multistep", "cosine"):
            raise ConfigError(f"optim.schedule: {short_repr(self.schedule)} is not one of multistep, cosine")
        if not 0 <= self.warmup_epochs < self.epochs or not 0 < self.min_lr_factor <= 1:
            raise ConfigError(f"optim.warmup_epochs ({self.warmup_epochs}) must be in [0, epochs) and "
                              f"optim.min_lr_factor ({self.min_lr_factor}) in (0, 1]")


def _check_range(key: str, value: float, *, low: float, high: float, low_open: bool = False,
                 high_open: bool = False) -> None:
    """ConfigError naming ``key`` unless ``value`` is finite and within [low, high] (open ends as asked)."""
    ok = math.isfinite(value) and (value > low if low_open else value >= low) \
        and (value < high if high_open else value <= high)
    if not ok:
        interval = f"{'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
        raise ConfigError(f"{key}: {value} must be a finite number in {interval}")


@dataclass(kw_only=True)
class EvalConfig:
    """AP settings: IoU thresholds and global (default) or per-frame score sorting (OpenCOOD's eval_utils ranks globally)."""

    iou_thresholds: tuple[float, ...] = (0.3, 0.5, 0.7)
    global_sort: bool = True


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
    seed: int = 0
    device: str = "auto"
    log_interval: int = 10
    val_interval: int = 1
    ckpt_interval: int = 0
    keep_last: int = 2
    best_metric: str = "ap@0.5"
    progress: bool = True
    tensorboard: bool = True
    find_unused_parameters: bool = True
    sync_batchnorm: bool = False

    def __post_init__(self) -> None:
        if not _DEVICE.fullmatch(self.device):
            raise ConfigError(f"run.device: {short_repr(self.device)} is not one of auto, cpu, cuda, cuda:<index>")
        if not 0 <= self.seed < 2**31:  # the data-order and per-rank seeds multiply it into torch's 64-bit seeds
            raise ConfigError(f"run.seed: {self.seed} must be in [0, 2**31)")
        if self.log_interval < 1 or self.val_interval < 1 or self.ckpt_interval < 0 or self.keep_last < 1:
            raise ConfigError("run.log_interval, run.val_interval, run.keep_last must be >= 1 and run.ckpt_interval >= 0")
        if not self.best_metric.startswith("ap@"):
            raise ConfigError(f"run.best_metric: {short_repr(self.best_metric)} must be 'ap@<iou>', e.g. 'ap@0.5'")


@dataclass(kw_only=True)
class ExperimentConfig:
    """One experiment. ``name`` labels logs and the default run folder."""

    name: str = "experiment"
    data: DataConfig = field(default_factory=DataConfig)
    model: ModelSection = field(default_factory=ModelSection)
    optim: OptimConfig = field(default_factory=OptimConfig)
    eval: EvalConfig = field(default_factory=EvalConfig)
    run: RunConfig = field(default_factory=RunConfig)

    def __post_init__(self) -> None:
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
    return cfg


def experiment_from_yaml(text: str, source: str, overrides: list[str] | None = None) -> ExperimentConfig:
    """Rebuild a config from its dumped YAML (a run's ``config.yaml`` or a checkpoint's metadata)."""
    data = load_yaml_text(text, source) or {}
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: expected a mapping at the top level")
    return config_from_dict(ExperimentConfig, data, source, overrides)


def resolved_yaml(cfg: ExperimentConfig) -> str:
    """The config as YAML with defaults filled in and the dataset / run paths made absolute; a zoo model's
    ``params`` are its complete settings (:func:`bm2cp.models.zoo.resolved_params`), so the stored run does not
    depend on the presets it was built from."""
    from bm2cp.models.zoo import is_registered, resolved_params

    data = config_to_dict(cfg)
    if is_registered(cfg.model.name):
        data["model"]["params"] = resolved_params(cfg.model.name, cfg.model.params)
    data["data"]["root"] = str(cfg.data.dataset_root.resolve())
    data["run"]["out_dir"] = str(Path(cfg.run.out_dir).resolve()) if cfg.run.out_dir else ""
    return yaml.safe_dump(data, sort_keys=False)
