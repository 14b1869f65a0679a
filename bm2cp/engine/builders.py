"""Config -> the objects a training or evaluation job runs on: model, datasets, collate function.

The engine only needs the :class:`Components` interface, so tests (and other callers) can hand the trainer a
tiny model and an in-memory dataset through a factory instead of :func:`build_components`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import numpy as np
import torch
from torch.utils.data import Dataset

from bm2cp.engine.experiment import ExperimentConfig
from bm2cp.errors import ConfigError


@dataclass
class Components:
    """What the trainer / evaluator runs.

    Attributes:
        model: a collaborative detector: ``model(batch) -> ModelOutput``, ``.loss(output, batch) -> LossOutput``,
            ``.postprocess(output, batch) -> list[Detections]``.
        model_name: zoo name (stored in checkpoints, checked when loading).
        train_set, val_set: map-style datasets of :class:`~bm2cp.data.sample.CooperativeSample` (or whatever
            ``collate`` accepts); ``val_set`` may be ``None``. A ``set_epoch(epoch)`` method, when present, is
            called at the start of every epoch.
        collate: list of items -> batch with ``.to(device)``, ``.samples`` and ``.gt_boxes``.
    """

    model: torch.nn.Module
    model_name: str
    train_set: Dataset
    val_set: Dataset | None
    collate: Callable[[list], Any]


class FrameSubset(Dataset):
    """``count`` evenly spaced items of a dataset (quick runs), forwarding ``set_epoch``."""

    def __init__(self, dataset: Dataset, *, count: int) -> None:
        n = len(dataset)  # type: ignore[arg-type]
        self.dataset = dataset
        self.items = [int(i) for i in np.unique(np.linspace(0, n - 1, num=min(count, n)).round().astype(int))] \
            if n else []

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, index: int):
        return self.dataset[self.items[index]]

    def set_epoch(self, epoch: int) -> None:
        if hasattr(self.dataset, "set_epoch"):
            self.dataset.set_epoch(epoch)


def build_model(cfg: ExperimentConfig) -> torch.nn.Module:
    """The zoo model of ``cfg.model`` (unknown names and bad parameters raise ConfigError from the zoo),
    checked to detect over the range the data keeps labels in (:func:`check_ranges_agree`). The config's
    ``imports`` are imported first (a config built in code was not loaded by :mod:`bm2cp.engine.experiment`)."""
    from bm2cp.models.zoo import build_model as zoo_build
    from bm2cp.plugins import import_modules

    import_modules(cfg.imports, where="imports")
    model = zoo_build(cfg.model.name, cfg.model.params)
    check_ranges_agree(cfg, model)
    return model


def check_ranges_agree(cfg: ExperimentConfig, model: torch.nn.Module) -> None:
    """ConfigError unless ``data.cooperative.pc_range`` (where labels are kept and evaluated) is the model's
    detection grid range (``model.params.grid.pc_range``): objects outside the grid cannot be detected and
    objects inside but unlabelled are trained as background."""
    head = getattr(model, "head", None)
    grid = getattr(head, "grid", None)
    if grid is None:  # not a grid detector (test doubles)
        return
    data_range = tuple(float(v) for v in cfg.data.cooperative.pc_range)
    if data_range != tuple(grid.pc_range):
        raise ConfigError(f"data.cooperative.pc_range {list(data_range)} is not the model's grid range "
                          f"{list(grid.pc_range)} (model.params.grid.pc_range): set both to the same range")


def model_modalities(model: torch.nn.Module) -> str:
    """Which sensors the model reads: ``lidar``, ``camera`` or ``both`` (so the dataset skips the rest on disk)."""
    value = getattr(model, "modalities", "both")
    return value if value in ("lidar", "camera", "both") else "both"


def build_dataset(cfg: ExperimentConfig, split: str, *, training: bool, modalities: str = "both") -> Dataset:
    """The cooperative dataset of one split of ``cfg.data`` (reader format detected on open)."""
    from bm2cp.data.dataset import CooperativeDataset
    from bm2cp.data.datasets import open_dataset

    reader = open_dataset(cfg.data.dataset_root)
    dataset: Dataset = CooperativeDataset(
        reader=reader, split=split, config=cfg.data.cooperative, image_hw=tuple(cfg.data.image_size),
        resize_hw=None if cfg.data.resize_size is None else tuple(cfg.data.resize_size),
        augment=cfg.data.augment if training else None, sensor_dropout=cfg.data.sensor_dropout,
        modalities=modalities, training=training, seed=cfg.run.seed)
    if cfg.data.max_frames is not None:
        dataset = FrameSubset(dataset, count=cfg.data.max_frames)
    return dataset


def build_collate(cfg: ExperimentConfig) -> Callable[[list], Any]:
    from bm2cp.data.collate import Collator

    return Collator(image_hw=tuple(cfg.data.image_size))


def build_components(cfg: ExperimentConfig) -> Components:
    """Model, training and validation sets and collate function of an experiment."""
    model = build_model(cfg)
    modalities = model_modalities(model)
    train_set = build_dataset(cfg, cfg.data.train_split, training=True, modalities=modalities)
    if len(train_set) == 0:  # type: ignore[arg-type]
        from bm2cp.errors import ConfigError

        raise ConfigError(f"{cfg.data.dataset_root}: split {cfg.data.train_split!r} has no frames to train on")
    val_set = build_dataset(cfg, cfg.data.val_split, training=False, modalities=modalities) \
        if cfg.data.val_split else None
    return Components(model=model, model_name=cfg.model.name, train_set=train_set, val_set=val_set,
                      collate=build_collate(cfg))


def trained_model(run_dir, overrides: list[str]) -> tuple[ExperimentConfig, torch.nn.Module, Any]:
    """A run folder's config (``config.yaml`` with ``overrides``) and its model with the run's best checkpoint,
    else its last, loaded; returns ``(cfg, model, weights_file)``. Raises :class:`~bm2cp.errors.BM2CPError`
    subclasses with one-line messages (for the experiment probes)."""
    from pathlib import Path

    from bm2cp.engine.checkpoint import load_model_weights, resolve_checkpoint
    from bm2cp.engine.experiment import load_experiment

    cfg = load_experiment(Path(run_dir) / "config.yaml", list(overrides))
    model = build_model(cfg)
    weights_file, _ = resolve_checkpoint(Path(run_dir))
    load_model_weights(model, weights_file)
    return cfg, model, weights_file
