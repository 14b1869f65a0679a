"""Checks of what a checkpoint holds, before any of it is used: metadata, weights, training state.

A checkpoint is input like any other file: it may be truncated, edited by hand or written by another program.
Every check raises :class:`~bm2cp.errors.CheckpointError` naming the file, the key and the problem, so that
``bm2cp eval`` and ``bm2cp train --resume`` stop in one line before inference or training start, and no bad
value reaches the model, the optimiser or a random generator. The expected layout is the one
:mod:`bm2cp.engine.checkpoint` writes and :func:`bm2cp.engine.rng.capture_rng` captures.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import torch

from bm2cp.config import short_repr, short_text
from bm2cp.errors import CheckpointError

#: Counters (epoch, step) are written as decimal integers; they must fit int64 like every count of the project.
_COUNTER = re.compile(r"[0-9]{1,19}")
_INT64 = 2**63
#: Per-parameter slots of torch.optim.Adam's state (the trainer's only optimiser).
ADAM_SLOTS = ("step", "exp_avg", "exp_avg_sq", "max_exp_avg_sq")
#: Training-state tensor keys: ``optim.<param id>.<slot>`` and ``rng.<rank>.<generator>``.
STATE_KEY = re.compile(r"(optim|rng)\.([0-9]{1,6})\.([a-z_]+)")


def _listing(keys: list[str], limit: int = 5) -> str:
    return ", ".join(keys[:limit]) + (f", ... ({len(keys) - limit} more)" if len(keys) > limit else "")


def describe_mismatch(expected: dict[str, torch.Tensor], found: dict[str, torch.Tensor], limit: int = 8) -> str:
    """Words for how two state dicts differ (missing / unexpected keys, shape changes), '' when they fit."""
    missing = sorted(set(expected) - set(found))
    unexpected = sorted(set(found) - set(expected))
    shapes = sorted(k for k in set(expected) & set(found) if tuple(expected[k].shape) != tuple(found[k].shape))

    def listing(keys: list[str]) -> str:
        more = f", ... ({len(keys) - limit} more)" if len(keys) > limit else ""
        return ", ".join(short_text(k, 80) for k in keys[:limit]) + more

    def grouped(keys: list[str]) -> str:
        # Which parts differ says more than the first few keys (e.g. "camera_encoder.* (72)").
        counts: dict[str, int] = {}
        for k in keys:
            counts[k.split(".", 1)[0]] = counts.get(k.split(".", 1)[0], 0) + 1
        ordered = sorted(counts.items())
        parts_ = ", ".join(f"{short_text(name, 40)}.* ({n})" for name, n in ordered[:limit])
        parts_ += f", ... ({len(ordered) - limit} more parts)" if len(ordered) > limit else ""
        return f"in {parts_}: {listing(keys)}"

    parts = []
    if missing:
        parts.append(f"{len(missing)} key(s) the model needs are missing {grouped(missing)}")
    if unexpected:
        parts.append(f"{len(unexpected)} key(s) the model does not have {grouped(unexpected)}")
    if shapes:
        shown = [f"{k} {tuple(found[k].shape)} vs model {tuple(expected[k].shape)}" for k in shapes]
        parts.append(f"{len(shapes)} shape mismatch(es): {listing(shown)}")
    return short_text("; ".join(parts), 600)  # one readable line whatever the keys are


def metadata_counter(path: Path, meta: dict[str, str], key: str) -> int | None:
    """The integer metadata entry ``key`` (``epoch`` / ``step``), ``None`` when absent."""
    if key not in meta:
        return None
    text = meta[key]
    if not (isinstance(text, str) and _COUNTER.fullmatch(text)) or int(text) >= _INT64:
        raise CheckpointError(f"{path}: metadata {key!r} is {short_repr(text)}, expected a non-negative integer")
    return int(text)


def check_model_metadata(path: Path, meta: dict[str, str]) -> None:
    """The counters of a ``model.safetensors``'s metadata (safetensors keeps every entry as text)."""
    for key in ("epoch", "step"):
        metadata_counter(path, meta, key)


def _kind(tensor: torch.Tensor) -> str:
    if tensor.is_floating_point():
        return "float"
    if tensor.is_complex():
        return "complex"
    return "bool" if tensor.dtype == torch.bool else "integer"


def _non_finite(tensor: torch.Tensor) -> bool:
    return tensor.is_floating_point() and not bool(torch.isfinite(tensor).all())


def check_weights(path: Path, weights: dict[str, torch.Tensor], own: dict[str, torch.Tensor]) -> None:
    """Each tensor must have the model's kind of dtype (float, integer, bool, complex: int8 weights would be cast
    to float silently and score 0) and be finite (NaN / inf weights give NaN scores and no detection)."""
    kind = [k for k in sorted(weights) if k in own and _kind(own[k]) != _kind(weights[k])]
    if kind:
        shown = [f"{k} ({weights[k].dtype}, model {own[k].dtype})" for k in kind]
        raise CheckpointError(f"{path}: {len(kind)} tensor(s) of the wrong kind of dtype: {_listing(shown)}")
    bad = [k for k in sorted(weights) if _non_finite(weights[k])]
    if bad:
        raise CheckpointError(f"{path}: {len(bad)} tensor(s) hold NaN or infinite values: {_listing(bad)}")


def check_train_state(path: Path, train: Any, fields: tuple[str, ...], *, step_dir: int | None) -> dict[str, Any]:
    """The ``train`` entry of the state metadata: exactly ``fields``, counters non-negative int64, the best value
    finite or null, the step equal to the checkpoint folder's (``step_dir``)."""
    if not isinstance(train, dict):
        raise CheckpointError(f"{path}: 'train' must be a mapping, got {type(train).__name__}")
    unknown, missing = sorted(set(train) - set(fields)), sorted(set(fields) - set(train))
    if unknown or missing:
        raise CheckpointError(f"{path}: 'train' has unknown key(s) {short_repr(unknown)} / lacks {missing}; expected "
                              f"{list(fields)}")
    for key in ("epoch", "step", "epoch_step", "best_step"):
        value = train[key]
        if value is None and key == "best_step":
            continue
        if not (isinstance(value, int) and not isinstance(value, bool) and 0 <= value < _INT64):
            raise CheckpointError(f"{path}: train.{key} is {short_repr(value)}, expected a non-negative integer")
    best = train["best_value"]
    if best is not None and not (isinstance(best, (int, float)) and not isinstance(best, bool)
                                 and math.isfinite(best)):
        raise CheckpointError(f"{path}: train.best_value is {short_repr(best)}, expected a finite number or null")
    if train["epoch_step"] > train["step"] or (train["best_step"] or 0) > train["step"]:
        raise CheckpointError(f"{path}: train.epoch_step ({train['epoch_step']}) and train.best_step "
                              f"({train['best_step']}) cannot exceed train.step ({train['step']})")
    if step_dir is not None and train["step"] != step_dir:
        raise CheckpointError(f"{path}: train.step is {train['step']} but the folder is step {step_dir}")
    return train


def _rng_layout() -> dict[str, tuple[torch.dtype, tuple[int, ...]]]:
    return {"python_state": (torch.int64, (625,)), "python_extra": (torch.float64, (3,)),
            "numpy_keys": (torch.int64, (624,)), "numpy_extra": (torch.float64, (3,)),
            "torch_cpu": (torch.uint8, tuple(torch.get_rng_state().shape))}


def check_rng(path: Path, rng: dict[int, dict[str, torch.Tensor]]) -> None:
    """Every rank's generator states have the layout of :func:`bm2cp.engine.rng.capture_rng` and values the
    generators accept (Mersenne Twister words are 32-bit, its position is in [0, 624])."""
    if sorted(rng) != list(range(len(rng))):
        raise CheckpointError(f"{path}: RNG states of ranks {sorted(rng)}, expected ranks 0..{len(rng) - 1}")
    layout = _rng_layout()
    for rank, states in sorted(rng.items()):
        where = f"{path}: rng.{rank}"
        unknown = sorted(set(states) - set(layout) - {"torch_cuda"})
        missing = sorted(set(layout) - set(states))
        if unknown or missing:
            raise CheckpointError(f"{where}: unknown generator(s) {short_repr(unknown)} / missing {missing}")
        for name, (dtype, shape) in layout.items():
            t = states[name]
            if t.dtype != dtype or tuple(t.shape) != shape:
                raise CheckpointError(f"{where}.{name}: {t.dtype} {tuple(t.shape)}, expected {dtype} {shape}")
        cuda = states.get("torch_cuda")
        if cuda is not None and (cuda.dtype != torch.uint8 or cuda.dim() != 1):
            raise CheckpointError(f"{where}.torch_cuda: {cuda.dtype} {tuple(cuda.shape)}, expected 1-D uint8")
        words = (states["python_state"][:624], states["numpy_keys"])
        if any(bool(((w < 0) | (w >= 2**32)).any()) for w in words):
            raise CheckpointError(f"{where}: Mersenne Twister words outside [0, 2**32)")
        py_pos, (py_version, py_has, py_gauss) = int(states["python_state"][624]), states["python_extra"].tolist()
        np_pos, np_has, np_gauss = states["numpy_extra"].tolist()
        if not (0 <= py_pos <= 624 and 0 <= np_pos <= 624 and np_pos == int(np_pos)):
            raise CheckpointError(f"{where}: generator position outside [0, 624]")
        if py_version != 3 or py_has not in (0, 1) or np_has not in (0, 1) \
                or not (math.isfinite(py_gauss) and math.isfinite(np_gauss)):
            raise CheckpointError(f"{where}: python_extra / numpy_extra hold invalid values")
        _check_torch_state(f"{where}.torch_cpu", states["torch_cpu"])


def _check_torch_state(where: str, state: torch.Tensor) -> None:
    """torch validates a CPU generator state only when it is set: set it, and put the current one back."""
    current = torch.get_rng_state()
    try:
        torch.set_rng_state(state)
    except RuntimeError as exc:
        raise CheckpointError(f"{where}: not a valid generator state ({short_text(str(exc), 80)})") from None
    finally:
        torch.set_rng_state(current)


def _valid_setting(key: str, saved: Any, current: Any) -> bool:
    """Whether a saved param-group setting may replace the live optimiser's: numbers (lr, eps, weight_decay,
    betas) finite and >= 0, betas < 1 (torch.optim.Adam's own rules); flags (amsgrad, maximize, foreach,
    capturable, ...) as the trainer set them, since a flipped flag changes the update or fails at the next step."""
    if isinstance(current, (list, tuple)):
        return isinstance(saved, (list, tuple)) and len(saved) == len(current) \
            and all(_valid_setting(key, s, c) for s, c in zip(saved, current)) \
            and (key != "betas" or all(s < 1 for s in saved))
    if isinstance(current, (int, float)) and not isinstance(current, bool):
        return isinstance(saved, (int, float)) and not isinstance(saved, bool) and math.isfinite(saved) \
            and saved >= 0
    return type(saved) is type(current) and saved == current


def check_optimizer_state(path: Path, loaded: dict, optimizer: torch.optim.Optimizer) -> None:
    """The saved optimiser state fits ``optimizer``: the same parameter groups (count, parameters, settings of
    the same kinds, finite), state only for its parameters, Adam slots of the parameters' shapes, finite."""
    current = optimizer.state_dict()
    groups, own_groups = loaded["param_groups"], current["param_groups"]
    if not isinstance(groups, list) or len(groups) != len(own_groups):
        n = len(groups) if isinstance(groups, list) else type(groups).__name__
        raise CheckpointError(f"{path}: optimizer has {n} parameter group(s), the model's optimiser "
                              f"{len(own_groups)}")
    for i, (saved, own) in enumerate(zip(groups, own_groups)):
        where = f"{path}: optimizer.param_groups[{i}]"
        if not isinstance(saved, dict):
            raise CheckpointError(f"{where}: expected a mapping")
        if saved.get("params") != own["params"]:
            raise CheckpointError(f"{where}.params: not the model's parameters {own['params'][:3]}...")
        unknown = sorted(set(saved) - set(own))
        if unknown:
            raise CheckpointError(f"{where}: unknown key(s) {short_repr(unknown)}")
        bad = [k for k in sorted(saved) if k != "params" and not _valid_setting(k, saved[k], own[k])]
        if bad:
            raise CheckpointError(f"{where}.{bad[0]}: {short_repr(saved[bad[0]])} is not a valid value "
                                  f"(the optimiser has {own[bad[0]]!r})")
    shapes = {pid: tuple(p.shape) for group, own in zip(optimizer.param_groups, own_groups)
              for pid, p in zip(own["params"], group["params"])}
    for pid, slots in loaded["state"].items():
        if pid not in shapes:
            raise CheckpointError(f"{path}: optim.{pid}: no such parameter (the optimiser has {len(shapes)})")
        for name, value in slots.items():
            where = f"{path}: optim.{pid}.{name}"
            if name not in ADAM_SLOTS:
                raise CheckpointError(f"{where}: unknown optimiser slot (Adam has {list(ADAM_SLOTS)})")
            if isinstance(value, torch.Tensor):
                want = () if name == "step" else shapes[pid]
                if not value.is_floating_point() or tuple(value.shape) != want or _non_finite(value):
                    raise CheckpointError(f"{where}: {value.dtype} {tuple(value.shape)}, expected finite floats "
                                          f"of shape {want}")
            elif not (name == "step" and isinstance(value, (int, float)) and not isinstance(value, bool)
                      and math.isfinite(value) and value >= 0):
                raise CheckpointError(f"{where}: {short_repr(value)} is not a valid value")
