"""The training loop: one code path for one process and for ``torchrun`` (DistributedDataParallel).

``train(cfg, run_dir=..., resume=...)`` builds the model and datasets (:mod:`bm2cp.engine.builders`, or a
``factory`` given by the caller), then runs ``cfg.optim.epochs`` epochs of Adam with the configured schedule,
validates (AP at ``cfg.eval.iou_thresholds``), logs to TensorBoard and ``<run>/metrics.jsonl`` (rank 0) and
writes checkpoints (:mod:`bm2cp.engine.checkpoint`) at the end of every epoch and every
``run.ckpt_interval`` steps.

Exact resume: data order is a function of (seed, epoch, rank) and each sample's randomness a function of
(seed, epoch, index) (:mod:`bm2cp.engine.sampling`); weights, Adam moments, the train position and every rank's
RNG states are restored from the last checkpoint, and the batches of the interrupted epoch already done are
skipped. A run killed at any point and resumed therefore follows the same loss trajectory as an uninterrupted
one (on the same device and process count); ``metrics.jsonl`` is cut back to the checkpoint's step and
TensorBoard purges the events after it.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import torch
import yaml
from torch.nn.parallel import DistributedDataParallel
from torch.utils.data import DataLoader
from tqdm import tqdm

from bm2cp.data.io.files import atomic_write_bytes, read_regular
from bm2cp.config import short_text
from bm2cp.engine.builders import Components, build_components
from bm2cp.engine.checkpoint import (MODEL_FILE, CheckpointManager, LoadedState, TrainState, load_model_weights,
                                     read_model_metadata, read_training_state)
from bm2cp.engine.checkpoint_checks import check_optimizer_state
from bm2cp.engine.distributed import (DistInfo, barrier, init_distributed, mean_over_ranks, resolve_device,
                                      env_dist_info, shutdown_distributed)
from bm2cp.eval.scoring import score_frames
from bm2cp.engine.experiment import ExperimentConfig, check_device_available, resolved_yaml
from bm2cp.engine.inference import gather_frames, run_inference
from bm2cp.engine.rng import gather_rng, restore_rng, seed_everything
from bm2cp.engine.run_log import RunLog
from bm2cp.engine.sampling import ResumableSampler, SeededDataset, ShardSampler
from bm2cp.engine.schedule import cosine_lr, multistep_lr, set_lr
from bm2cp.errors import BM2CPError, CheckpointError
from bm2cp.engine.run_lock import LOCK_FILE, RunFolderLock
from bm2cp.output_paths import PathRole, check_no_clash, check_output_folder
from bm2cp.processes import raise_if_stopped

ComponentFactory = Callable[[ExperimentConfig], Components]
StepHook = Callable[[TrainState], None]


class RunFolderError(BM2CPError):
    """The run folder cannot be used as asked (e.g. it holds checkpoints and ``--resume`` was not given)."""


@dataclass
class TrainSummary:
    """What a finished run reports: final position, last validation metrics, best checkpoint."""

    run_dir: Path
    state: TrainState
    last_metrics: dict[str, float]
    best_checkpoint: Path | None


def _flatten(data, prefix: str = "") -> dict[str, object]:
    if isinstance(data, dict):
        out: dict[str, object] = {}
        for k, v in data.items():
            out.update(_flatten(v, f"{prefix}{k}."))
        return out
    return {prefix[:-1]: data}


def _changed_keys(old_yaml: str, new_yaml: str) -> list[str]:
    """Dotted keys whose values differ between two dumped configs."""
    old, new = _flatten(yaml.safe_load(old_yaml) or {}), _flatten(yaml.safe_load(new_yaml) or {})
    return sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))


def _loader(dataset, *, sampler, cfg: ExperimentConfig, collate, device: torch.device, seed: int) -> DataLoader:
    # An own generator: creating the iterator must not draw from the global RNG (that would shift the model's
    # random stream after a resume), and worker seeds become a function of (seed, epoch).
    return DataLoader(dataset, batch_size=cfg.optim.batch_size, sampler=sampler, collate_fn=collate,
                      num_workers=cfg.data.num_workers, pin_memory=device.type == "cuda",
                      persistent_workers=False, generator=torch.Generator().manual_seed(seed))


def run_paths(cfg: ExperimentConfig, run_dir: Path, *, config_file: str | Path | None,
              resume: bool) -> tuple[list[PathRole], list[PathRole]]:
    """(inputs, outputs) of a training run, for :func:`bm2cp.output_paths.check_no_clash`: the config file,
    ``model.init_from`` and the dataset root are read; the run folder's ``config.yaml``, ``metrics.jsonl``,
    ``train.log``, ``tensorboard/``, ``checkpoints/`` and lock file are written. A config file that is the run's
    own ``config.yaml`` under ``--resume`` is no clash: that is how a run is continued, and the file is read
    whole before it is rewritten with the resolved config."""
    outputs = [PathRole("the run's config.yaml", run_dir / "config.yaml"),
               PathRole("the run's metrics.jsonl", run_dir / "metrics.jsonl"),
               PathRole("the run's train.log", run_dir / "train.log"),
               PathRole("the run's tensorboard folder", run_dir / "tensorboard", folder=True),
               PathRole("the run's checkpoints folder", run_dir / "checkpoints", folder=True),
               PathRole("the run's lock file", run_dir / LOCK_FILE)]
    if config_file is not None and resume and \
            os.path.realpath(config_file) == os.path.realpath(run_dir / "config.yaml"):
        config_file = None
    inputs = [PathRole("CONFIG", config_file), PathRole("model.init_from", cfg.model.init_from or None),
              PathRole("the dataset root (data.root)", cfg.data.dataset_root, folder=True)]
    return inputs, outputs


def train(cfg: ExperimentConfig, *, run_dir: str | Path, resume: bool = False,
          factory: ComponentFactory | None = None, on_step: StepHook | None = None,
          config_file: str | Path | None = None) -> TrainSummary:
    """Train ``cfg`` into ``run_dir`` (see the module docstring); under ``torchrun`` call it on every rank.

    Before anything is built or written: the run folder, the paths (:func:`run_paths`; ``config_file`` is the
    file ``cfg`` was read from) and the device are checked, then rank 0 locks the run folder
    (:class:`bm2cp.engine.run_lock.RunFolderLock`) for the whole run: a second process on the same folder is
    refused (:class:`bm2cp.engine.run_lock.RunFolderLocked`)."""
    info = env_dist_info()
    check_output_folder(run_dir, "run folder (--out / run.out_dir)")
    inputs, outputs = run_paths(cfg, Path(run_dir), config_file=config_file, resume=resume)
    check_no_clash(inputs=inputs, outputs=outputs)
    check_device_available(cfg.run.device, where="run.device", local_rank=info.local_rank)
    device = resolve_device(cfg.run.device, info)
    lock = RunFolderLock(run_dir).acquire() if info.is_main else None
    try:
        info = init_distributed(device)
        try:
            return _Trainer(cfg=cfg, run_dir=Path(run_dir), resume=resume, factory=factory or build_components,
                            info=info, device=device, on_step=on_step).fit()
        finally:
            shutdown_distributed()
    finally:
        if lock is not None:
            lock.release()


def _changed_or_unreadable(path: Path, new_yaml: str) -> list[str]:
    """:func:`_changed_keys` against the run's old ``config.yaml``, which a resume must not fail on."""
    try:
        return _changed_keys(read_regular(path, "config").decode("utf-8", errors="replace"), new_yaml)
    except BM2CPError:  # a FIFO, a folder or an oversized file where the config should be
        return ["(the old config.yaml is unreadable)"]
    except (yaml.YAMLError, AttributeError, TypeError):  # not a mapping of mappings, or not YAML at all
        return ["(the old config.yaml is unreadable)"]


class _Trainer:
    def __init__(self, *, cfg: ExperimentConfig, run_dir: Path, resume: bool, factory: ComponentFactory,
                 info: DistInfo, device: torch.device, on_step: StepHook | None) -> None:
        self.cfg, self.run_dir, self.info, self.device, self.on_step = cfg, run_dir, info, device, on_step
        self.ckpts = CheckpointManager(directory=run_dir / "checkpoints", keep_last=cfg.run.keep_last)
        last = self.ckpts.last()
        if last is not None and not resume:
            raise RunFolderError(f"{run_dir}: already holds checkpoints ({last.name}); pass --resume to continue "
                                 "it or choose another run folder (--out)")
        if info.is_main:
            run_dir.mkdir(parents=True, exist_ok=True)
            self.ckpts.remove_stale()
        barrier()
        self.config_yaml = resolved_yaml(cfg)
        resumed_from = last if resume else None
        loaded = None
        # Checkpoint files are checked before the model and the data are built, and before anything is written.
        if resumed_from is not None:
            read_model_metadata(resumed_from / MODEL_FILE)
            loaded = read_training_state(resumed_from)
        elif cfg.model.init_from:
            read_model_metadata(Path(cfg.model.init_from))

        seed_everything(cfg.run.seed)  # identical initial weights on every rank
        parts = factory(cfg)
        self.parts = parts
        self.model = parts.model.to(device)
        if info.is_distributed and cfg.run.sync_batchnorm:
            self.model = torch.nn.SyncBatchNorm.convert_sync_batchnorm(self.model)
        self.optimizer = torch.optim.Adam(self.model.parameters(), lr=cfg.optim.lr, betas=cfg.optim.betas,
                                          weight_decay=cfg.optim.weight_decay)
        self.state = TrainState()
        seed_everything(cfg.run.seed + 1000003 * info.rank)  # independent model randomness per rank

        if resumed_from is not None and loaded is not None:  # (both set together above)
            load_model_weights(self.model, resumed_from / MODEL_FILE, model_name=parts.model_name)
            self._restore(resumed_from, loaded)
        elif cfg.model.init_from:
            load_model_weights(self.model, Path(cfg.model.init_from), model_name=parts.model_name)
        self.ddp = self.model
        if info.is_distributed:
            self.ddp = DistributedDataParallel(
                self.model, device_ids=[device.index] if device.type == "cuda" else None,
                find_unused_parameters=cfg.run.find_unused_parameters)

        self.log = RunLog(run_dir=run_dir, enabled=info.is_main, tensorboard=cfg.run.tensorboard,
                          purge_step=self.state.step + 1 if resumed_from is not None else None)
        if info.is_main:
            if resumed_from is not None and (run_dir / "config.yaml").is_file():
                changed = _changed_or_unreadable(run_dir / "config.yaml", self.config_yaml)
                if changed:
                    self.log.info(f"note: resuming with settings that differ from {run_dir / 'config.yaml'}: "
                                  + ", ".join(changed[:12]) + (" ..." if len(changed) > 12 else ""))
            atomic_write_bytes(run_dir / "config.yaml", self.config_yaml.encode("utf-8"))
            if resumed_from is not None:
                self.log.truncate_after(self.state.step)
                self.log.info(f"resumed from {resumed_from} (epoch {self.state.epoch}, step {self.state.step})")
            elif resume:
                self.log.info(f"{run_dir}: no checkpoint to resume from; starting from scratch")
            n_params = sum(p.numel() for p in self.model.parameters())
            self.log.info(f"model {parts.model_name}: {n_params:,} parameters; {len(parts.train_set)} training "
                          f"samples; {info.world_size} process(es) on {device}")

        self.train_set = SeededDataset(parts.train_set, seed=cfg.run.seed)
        self.sampler = ResumableSampler(self.train_set, num_replicas=info.world_size, rank=info.rank,
                                        shuffle=True, seed=cfg.run.seed)
        self.last_metrics: dict[str, float] = {}
        self.pending_best = False

    def _restore(self, folder: Path, loaded: LoadedState) -> None:
        """Optimiser, train position and this rank's RNG states from a checked training state."""
        where = folder / "state.safetensors"
        check_optimizer_state(where, loaded.optimizer, self.optimizer)
        try:
            self.optimizer.load_state_dict(loaded.optimizer)
            if loaded.rng:
                restore_rng(loaded.rng[self.info.rank % len(loaded.rng)], self.device)
        except (ValueError, TypeError, KeyError, RuntimeError, OverflowError) as exc:  # what torch / random raise
            raise CheckpointError(f"{where}: cannot restore the training state ({type(exc).__name__}: "
                                  f"{short_text(str(exc))})") from None
        self.state = loaded.train

    # -------------------------------------------------------------------------------------------- loop
    def fit(self) -> TrainSummary:
        cfg, state = self.cfg, self.state
        try:
            while state.epoch < cfg.optim.epochs:
                self._train_epoch()
                state.epoch += 1
                state.epoch_step = 0
                if state.epoch % cfg.run.val_interval == 0 or state.epoch == cfg.optim.epochs:
                    self._validate()
                self._checkpoint(epoch_end=True)
        finally:
            self.log.close()
        return TrainSummary(run_dir=self.run_dir, state=state, last_metrics=self.last_metrics,
                            best_checkpoint=self.ckpts.best() if self.info.is_main else None)

    def _train_epoch(self) -> None:
        cfg, state = self.cfg, self.state
        lr = self._lr(state.epoch, state.epoch_step, 1)
        set_lr(self.optimizer, lr)
        self.train_set.set_epoch(state.epoch)
        if hasattr(self.parts.train_set, "set_epoch"):  # epoch-dependent noise streams of the dataset
            self.parts.train_set.set_epoch(state.epoch)
        self.sampler.set_position(state.epoch, skip=state.epoch_step * cfg.optim.batch_size)
        loader = _loader(self.train_set, sampler=self.sampler, cfg=cfg, collate=self.parts.collate,
                         device=self.device, seed=cfg.run.seed * 100003 + state.epoch)
        steps_in_epoch = state.epoch_step + len(loader)
        bar = tqdm(total=steps_in_epoch, initial=state.epoch_step, desc=f"epoch {state.epoch + 1}/{cfg.optim.epochs}",
                   disable=not (self.info.is_main and cfg.run.progress), dynamic_ncols=True, leave=False)
        self.model.train()
        try:
            for batch in loader:
                raise_if_stopped()  # a stop whose exception was swallowed (an at-fork callback) ends the epoch
                if cfg.optim.schedule == "cosine":
                    lr = self._lr(state.epoch, state.epoch_step, steps_in_epoch)
                    set_lr(self.optimizer, lr)
                terms = self._step(batch.to(self.device))
                state.step += 1
                state.epoch_step += 1
                bar.update(1)
                if state.step % cfg.run.log_interval == 0:
                    terms = mean_over_ranks({**terms, "lr": lr}, self.device)
                    bar.set_postfix(loss=f"{terms['loss']:.4f}")
                    self.log.record("train", state.step, state.epoch, terms)
                if cfg.run.ckpt_interval and state.step % cfg.run.ckpt_interval == 0 \
                        and state.epoch_step < steps_in_epoch:
                    self._checkpoint(epoch_end=False)
                if self.on_step is not None:
                    self.on_step(state)
        finally:
            bar.close()

    def _lr(self, epoch: int, epoch_step: int, steps_in_epoch: int) -> float:
        """Rate of the step ``epoch_step`` (of ``steps_in_epoch``) in ``epoch``, from the position alone."""
        o = self.cfg.optim
        if o.schedule == "multistep":
            return multistep_lr(o.lr, o.milestones, o.gamma, epoch)
        progress = (epoch + epoch_step / max(steps_in_epoch, 1)) / o.epochs
        return cosine_lr(o.lr, progress=progress, warmup=o.warmup_epochs / o.epochs, min_factor=o.min_lr_factor)

    def _step(self, batch) -> dict[str, float]:
        output = self.ddp(batch)
        loss = self.model.loss(output, batch)
        if not torch.isfinite(loss.total):
            raise FloatingPointError(f"non-finite loss {loss.total.item()} at step {self.state.step + 1} "
                                     f"(terms {loss.terms})")
        self.optimizer.zero_grad(set_to_none=True)
        loss.total.backward()
        terms = {"loss": float(loss.total.detach()), **{k: float(v) for k, v in loss.terms.items()}}
        if self.cfg.optim.grad_clip is not None:
            norm = torch.nn.utils.clip_grad_norm_(self.model.parameters(), self.cfg.optim.grad_clip)
            terms["grad_norm"] = float(norm) if math.isfinite(float(norm)) else float("nan")
        self.optimizer.step()
        return terms

    # ----------------------------------------------------------------------------------- validation
    def _validate(self) -> None:
        val = self.parts.val_set
        if val is None or len(val) == 0:
            return
        shard = ShardSampler(len(val), rank=self.info.rank, world_size=self.info.world_size)
        loader = _loader(val, sampler=shard, cfg=self.cfg, collate=self.parts.collate, device=self.device,
                         seed=self.cfg.run.seed)
        frames = run_inference(self.model, loader, shard.indices, device=self.device,
                               progress=self.info.is_main and self.cfg.run.progress, desc="validate")
        frames = gather_frames(frames, self.device)
        if not self.info.is_main:
            return
        result = score_frames(frames, self.cfg.eval)
        self.last_metrics = result.metrics()
        self.log.record("val", self.state.step, self.state.epoch, self.last_metrics)
        value = self.last_metrics.get(self.cfg.run.best_metric)
        if value is not None and math.isfinite(value) and (self.state.best_value is None
                                                           or value > self.state.best_value):
            # Recorded before the epoch-end checkpoint is written, so that checkpoint knows it is the best.
            self.state.best_value, self.state.best_step = value, self.state.step
            self.pending_best = True
        self.log.info(f"epoch {self.state.epoch}: " + ", ".join(f"{k} {v:.4f}" for k, v in self.last_metrics.items()
                                                                 if k.startswith("ap@")))

    def _checkpoint(self, *, epoch_end: bool) -> None:
        rng = gather_rng(self.device)  # collective: every rank takes part
        if not self.info.is_main:
            return
        path = self.ckpts.save(model=self.model, optimizer=self.optimizer, train=self.state, rng=rng,
                               model_name=self.parts.model_name, config_yaml=self.config_yaml)
        if epoch_end and self.pending_best:
            self.ckpts.mark_best(path, metric=self.cfg.run.best_metric, value=float(self.state.best_value))
            self.log.info(f"new best {self.cfg.run.best_metric} {self.state.best_value:.4f} -> {path.name}")
        self.pending_best = False
