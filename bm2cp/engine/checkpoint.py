"""Checkpoints: safetensors weights plus a safetensors/JSON training state, written atomically.

Layout of ``<run>/checkpoints/``::

    step-00000420/model.safetensors   weights of the (unwrapped) model; metadata: format, model name,
                                      resolved config (YAML text), epoch, step
    step-00000420/state.safetensors   optimiser tensors and every rank's RNG states; metadata "state":
                                      JSON with the optimiser's param groups, the train state (epoch, step, ...)
    best.json                         {"checkpoint": "step-...", "metric": ..., "value": ...}

A checkpoint folder is written under a temporary name (``.tmp-*``) and renamed into place, and an old one is
renamed away (``.deleting-*``) before it is deleted, so a ``kill -9`` at any moment leaves either the previous
checkpoints or the new complete one, never a half-written or half-deleted ``step-*`` folder; the leftovers of
a killed process are removed when a run starts or resumes. "Last" is the complete folder with the highest
step. Nothing is pickled: tensors go to safetensors, everything else to JSON, and both are checked
(:mod:`bm2cp.engine.checkpoint_checks`) before they are used.
"""

from __future__ import annotations

import json
import os
import re
import shutil
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

import torch
from safetensors import safe_open
from safetensors.torch import load_file, save_file

from bm2cp.config import short_repr, short_text
from bm2cp.data.io.files import check_regular, named_os_error, read_regular
from bm2cp.engine.checkpoint_checks import (STATE_KEY, check_model_metadata, check_rng, check_train_state,
                                            check_weights, describe_mismatch)
from bm2cp.errors import CheckpointError

FORMAT = "bm2cp-checkpoint-v1"
MODEL_FILE = "model.safetensors"
STATE_FILE = "state.safetensors"
STEP_DIR = re.compile(r"step-([0-9]{1,19})")
#: Prefixes of the temporary folders: being written, replaced by a re-run of the same step, being deleted.
_TEMP_PREFIXES = (".tmp-", ".old-", ".deleting-")


@dataclass
class TrainState:
    """Where training stands. ``epoch`` is the epoch being run (0-based); ``epoch_step`` counts its batches
    already done (0 at an epoch boundary); ``step`` counts optimiser steps since the start of training."""

    epoch: int = 0
    step: int = 0
    epoch_step: int = 0
    best_value: float | None = None
    best_step: int | None = None


@dataclass
class LoadedState:
    """What :func:`read_training_state` returns: the train state, the optimiser state dict and RNG tensors
    keyed by rank (``{rank: {name: tensor}}``)."""

    train: TrainState
    optimizer: dict
    rng: dict[int, dict[str, torch.Tensor]]


def _atomic_write_text(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        tmp.write_text(text)
        os.replace(tmp, path)
    except OSError as exc:  # a full disk: the old file stays as it was
        tmp.unlink(missing_ok=True)
        raise named_os_error(exc, path) from None


def _write_safetensors(tmp: Path, name: str, tensors: dict[str, torch.Tensor], meta: dict[str, str]) -> None:
    """Write and fsync ``tmp/name``; a failure (a full disk, a file size limit) removes the whole temporary
    folder, so the checkpoints already on disk are all there is, and raises one CheckpointError naming the file
    (safetensors reports the OS error inside its own error type)."""
    path = tmp / name
    try:
        save_file(tensors, str(path), metadata=meta)
        with open(path, "rb") as fh:
            os.fsync(fh.fileno())
    except Exception as exc:  # noqa: BLE001 - SafetensorError, OSError
        shutil.rmtree(tmp, ignore_errors=True)
        why = exc.strerror if isinstance(exc, OSError) and exc.strerror else short_text(str(exc))
        raise CheckpointError(f"{path}: cannot write the checkpoint ({why}); the checkpoints written before "
                              "are intact and --resume continues from the last of them") from None


def _fsync_dir(path: Path) -> None:
    """Make a rename inside ``path`` durable (POSIX: the directory entry lives in the directory)."""
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _remove_dir(path: Path) -> None:
    """Delete a folder so that a kill leaves no half-deleted ``step-*``: rename it to ``.deleting-*`` first."""
    doomed = path.with_name(f".deleting-{path.name}-{os.getpid()}")
    try:
        os.replace(path, doomed)
    except OSError:
        return
    shutil.rmtree(doomed, ignore_errors=True)


def _plain_state_dict(model: torch.nn.Module) -> dict[str, torch.Tensor]:
    # Clones: safetensors refuses tensors that share storage, and the copy must not change under training.
    return {k: v.detach().to("cpu", copy=True).contiguous() for k, v in model.state_dict().items()}


def _flatten_optimizer(sd: dict) -> tuple[dict[str, torch.Tensor], dict]:
    tensors: dict[str, torch.Tensor] = {}
    scalars: dict[str, dict[str, Any]] = {}
    for pid, slots in sd["state"].items():
        for name, value in slots.items():
            if isinstance(value, torch.Tensor):
                tensors[f"optim.{pid}.{name}"] = value.detach().to("cpu", copy=True).contiguous()
            else:
                scalars.setdefault(str(pid), {})[name] = value
    return tensors, {"param_groups": sd["param_groups"], "scalars": scalars}


def _unflatten_optimizer(path: Path, tensors: dict[str, torch.Tensor], meta: Any) -> dict:
    if not (isinstance(meta, dict) and isinstance(meta.get("param_groups"), list)
            and isinstance(meta.get("scalars"), dict)):
        raise CheckpointError(f"{path}: 'optimizer' must be a mapping with 'param_groups' (a list) and 'scalars'")
    state: dict[int, dict[str, Any]] = {}
    for key, value in tensors.items():
        kind, pid, name = STATE_KEY.fullmatch(key).groups()  # type: ignore[union-attr]  # keys checked before
        if kind == "optim":
            state.setdefault(int(pid), {})[name] = value
    for pid, slots in meta["scalars"].items():
        if not (isinstance(pid, str) and pid.isdigit() and len(pid) <= 6 and isinstance(slots, dict)):
            raise CheckpointError(f"{path}: optimizer.scalars[{short_repr(pid)}]: expected a parameter id "
                                  "mapping slot names to numbers")
        state.setdefault(int(pid), {}).update(slots)
    return {"state": state, "param_groups": meta["param_groups"]}


def _weights_error(path: Path, problem: str) -> CheckpointError:
    return CheckpointError(f"{path}: {problem}")


def read_model_metadata(path: str | Path) -> dict[str, str]:
    """The metadata of a ``model.safetensors`` (format, model name, config YAML, epoch, step)."""
    p = Path(path)
    if not p.exists() and not p.is_symlink():
        raise CheckpointError(f"{p}: checkpoint weights not found")
    check_regular(p, "safetensors", error=_weights_error)  # safetensors opens by name: no FIFO, device, ...
    try:
        with safe_open(str(p), framework="pt") as f:
            meta = f.metadata() or {}
    except Exception as exc:  # safetensors raises its own error types for corrupt headers
        raise CheckpointError(f"{p}: not a readable safetensors file ({short_text(str(exc))})") from None
    if meta.get("format") != FORMAT:
        raise CheckpointError(f"{p}: not a bm2cp checkpoint (format {short_repr(meta.get('format'))}, "
                              f"expected {FORMAT!r})")
    check_model_metadata(p, meta)
    return meta


def load_model_weights(model: torch.nn.Module, path: str | Path, *, model_name: str | None = None) -> dict[str, str]:
    """Load weights into ``model`` strictly; any difference raises :class:`CheckpointError` naming the keys.

    Returns the checkpoint metadata.
    """
    p = Path(path)
    meta = read_model_metadata(p)
    try:
        weights = load_file(str(p))
    except Exception as exc:
        raise CheckpointError(f"{p}: cannot read weights ({short_text(str(exc))})") from None
    own = model.state_dict()
    problem = describe_mismatch(own, weights)
    if problem:
        trained = meta.get("model", "?")
        which = f" (checkpoint model {short_repr(trained)}, asked for {model_name!r})" if model_name else ""
        if any(".deblocks." in k and k in own and tuple(own[k].shape) != tuple(v.shape) for k, v in weights.items()):
            problem += ("; the backbone's transposed-conv kernels differ: weights trained before the centred "
                        "upsampling of 2026-12-16 load with model.params.backbone.upsample=corner")
        raise CheckpointError(f"{p}: checkpoint does not fit the model{which}: {problem}")
    check_weights(p, weights, own)
    device = next((t.device for t in own.values()), torch.device("cpu"))
    model.load_state_dict({k: v.to(device) for k, v in weights.items()}, strict=True)
    return meta


class CheckpointManager:
    """Writes, finds and prunes the checkpoints of one run (``<run>/checkpoints``); rank 0 only."""

    def __init__(self, *, directory: str | Path, keep_last: int = 2) -> None:
        self.directory = Path(directory)
        self.keep_last = max(1, keep_last)

    # -- finding ---------------------------------------------------------------------------------------
    def step_dirs(self) -> list[Path]:
        if not self.directory.is_dir():
            return []
        dirs = [d for d in self.directory.iterdir() if STEP_DIR.fullmatch(d.name) and self._complete(d)]
        return sorted(dirs, key=lambda d: int(d.name.split("-", 1)[1]))

    @staticmethod
    def _complete(folder: Path) -> bool:
        return (folder / MODEL_FILE).is_file() and (folder / STATE_FILE).is_file()

    def last(self) -> Path | None:
        dirs = self.step_dirs()
        return dirs[-1] if dirs else None

    def best(self) -> Path | None:
        pointer = self.directory / "best.json"
        if not pointer.is_file():
            return None
        try:
            name = json.loads(read_regular(pointer, "json", max_bytes=1 << 16, error=_weights_error)
                              .decode("utf-8", errors="replace"))["checkpoint"]
        except (ValueError, KeyError, TypeError) as exc:
            raise CheckpointError(f"{pointer}: unreadable best-checkpoint pointer ({short_text(str(exc))})") \
                from None
        if not (isinstance(name, str) and STEP_DIR.fullmatch(name)):  # a name, never a path out of the folder
            raise CheckpointError(f"{pointer}: 'checkpoint' is {short_repr(name)}, expected a step-<N> folder name")
        d = self.directory / name
        return d if (d / MODEL_FILE).is_file() else None

    # -- writing ---------------------------------------------------------------------------------------
    def save(self, *, model: torch.nn.Module, optimizer: torch.optim.Optimizer, train: TrainState,
             rng: dict[int, dict[str, torch.Tensor]], model_name: str, config_yaml: str) -> Path:
        """Write checkpoint ``step-<train.step>`` atomically and prune old ones; returns its folder."""
        self.directory.mkdir(parents=True, exist_ok=True)
        final = self.directory / f"step-{train.step:08d}"
        tmp = self.directory / f".tmp-{final.name}-{os.getpid()}"
        if tmp.exists():
            shutil.rmtree(tmp)
        tmp.mkdir()
        meta = {"format": FORMAT, "model": model_name, "config": config_yaml,
                "epoch": str(train.epoch), "step": str(train.step)}
        tensors, optim_meta = _flatten_optimizer(optimizer.state_dict())
        for rank, states in rng.items():
            for name, value in states.items():
                tensors[f"rng.{rank}.{name}"] = value.detach().to("cpu", copy=True).contiguous()
        state_meta = {"format": FORMAT, "state": json.dumps({"train": asdict(train), "optimizer": optim_meta})}
        _write_safetensors(tmp, MODEL_FILE, _plain_state_dict(model), meta)
        _write_safetensors(tmp, STATE_FILE, tensors, state_meta)
        if final.exists():  # a re-run of the same step after a resume: replace it
            old = self.directory / f".old-{final.name}-{os.getpid()}"
            os.replace(final, old)
            os.replace(tmp, final)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(tmp, final)
        _fsync_dir(self.directory)
        self._prune()
        return final

    def mark_best(self, checkpoint: Path, *, metric: str, value: float) -> None:
        _atomic_write_text(self.directory / "best.json",
                           json.dumps({"checkpoint": checkpoint.name, "metric": metric, "value": value}) + "\n")
        self._prune()

    def remove_stale(self) -> None:
        """Delete what a process killed while writing or pruning left: temporary folders, and ``step-*``
        folders that lack a file (only an interrupted deletion makes those, as checkpoints are renamed into
        place whole)."""
        if not self.directory.is_dir():
            return
        for d in self.directory.iterdir():
            if not d.is_dir():
                continue
            if d.name.startswith(_TEMP_PREFIXES):
                shutil.rmtree(d, ignore_errors=True)
            elif STEP_DIR.fullmatch(d.name) and not self._complete(d):
                _remove_dir(d)

    def _prune(self) -> None:
        dirs = self.step_dirs()
        keep = set(dirs[-self.keep_last:])
        best = self.best()
        if best is not None:
            keep.add(best)
        for d in dirs:
            if d not in keep:
                _remove_dir(d)


def read_training_state(checkpoint: str | Path) -> LoadedState:
    """Read and check ``state.safetensors`` of a checkpoint folder (keys, train state, RNG layout); what
    depends on the model (the optimiser's groups and shapes) is checked by
    :func:`~bm2cp.engine.checkpoint_checks.check_optimizer_state`."""
    p = Path(checkpoint) / STATE_FILE
    if not p.exists() and not p.is_symlink():
        raise CheckpointError(f"{p}: training state not found")
    check_regular(p, "safetensors", error=_weights_error)
    try:
        with safe_open(str(p), framework="pt") as f:
            meta = f.metadata() or {}
        tensors = load_file(str(p))
        blob = json.loads(meta["state"])
    except Exception as exc:  # safetensors / JSON raise their own error types for corrupt content
        raise CheckpointError(f"{p}: unreadable training state ({type(exc).__name__}: {short_text(str(exc))})") \
            from None
    if meta.get("format") != FORMAT:
        raise CheckpointError(f"{p}: not a bm2cp training state (format {short_repr(meta.get('format'))})")
    unknown = sorted(k for k in tensors if not STATE_KEY.fullmatch(k))
    if unknown:
        raise CheckpointError(f"{p}: unknown tensor key(s) {short_repr(unknown)} (expected optim.<id>.<slot>, "
                              "rng.<rank>.<generator>)")
    if not isinstance(blob, dict) or set(blob) != {"train", "optimizer"}:
        raise CheckpointError(f"{p}: metadata 'state' must be a mapping with exactly 'train' and 'optimizer'")
    step = STEP_DIR.fullmatch(Path(checkpoint).name)
    train = check_train_state(p, blob["train"], tuple(f.name for f in fields(TrainState)),
                              step_dir=int(step.group(1)) if step else None)
    rng: dict[int, dict[str, torch.Tensor]] = {}
    for key, value in tensors.items():
        kind, rank, name = STATE_KEY.fullmatch(key).groups()  # type: ignore[union-attr]
        if kind == "rng":
            rng.setdefault(int(rank), {})[name] = value
    check_rng(p, rng)
    return LoadedState(train=TrainState(**train), optimizer=_unflatten_optimizer(p, tensors, blob["optimizer"]),
                       rng=rng)


def resolve_checkpoint(path: str | Path) -> tuple[Path, Path | None]:
    """A run folder, a checkpoint folder or a ``model.safetensors`` -> (weights file, run folder or None).

    A run folder gives its best checkpoint, or its last when no validation has marked a best one.
    """
    p = Path(path)
    if not p.exists():
        raise CheckpointError(f"{p}: no such run folder or checkpoint")
    if p.is_file():
        run = p.parent.parent.parent if p.parent.parent.name == "checkpoints" else None
        return p, run
    if (p / MODEL_FILE).is_file():
        run = p.parent.parent if p.parent.name == "checkpoints" else None
        return p / MODEL_FILE, run
    manager = CheckpointManager(directory=p / "checkpoints")
    chosen = manager.best() or manager.last()
    if chosen is None:
        raise CheckpointError(f"{p}: neither a checkpoint nor a run folder with checkpoints "
                              f"(expected {MODEL_FILE} or checkpoints/step-*/)")
    return chosen / MODEL_FILE, p
