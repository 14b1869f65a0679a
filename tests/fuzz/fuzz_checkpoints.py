"""Fuzz targets of checkpoint loading (bm2cp.engine.checkpoint: weights into a model, the training state of a
resume) and of the KEY=VALUE override parser (bm2cp.config) applied to a packaged experiment config.

A safetensors file is an 8-byte little-endian header length, a JSON header (dtype, shape and data offsets of
every tensor, plus ``__metadata__``: string to string) and the tensor bytes; the mutators edit each part.
"""

from __future__ import annotations

import copy
import json
import math
import random
import struct
from dataclasses import fields, is_dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml

from bm2cp.config import config_from_dict, config_to_dict, read_config_file
from bm2cp.engine.checkpoint import CheckpointManager, TrainState, load_model_weights, read_training_state
from bm2cp.engine.checkpoint_checks import check_optimizer_state
from bm2cp.engine.experiment import ExperimentConfig, experiment_from_yaml
from bm2cp.engine.rng import capture_rng, restore_rng
from fuzz_core import NASTY_NUMBERS, NASTY_WORDS, Target, mutate_bytes, mutate_text

_DTYPES = ("F32", "F16", "BF16", "F64", "I8", "U8", "I64", "BOOL", "F8_E4M3", "C64", "XX", "", "f32")
_META_VALUES = ("twelve", "-1", "1e400", "9" * 30, "", "NaN", " 12", "12 ", "0x10", "\u0661\u0662", "1.5", "null")
_JSON_VALUES = (-1, 2**70, "twelve", 1.5, None, True, [], {}, math.nan, math.inf, "NaN", [0.9], {"a": 1})
_JSON_WORDS = ("NaN", "Infinity", "-Infinity", "1e400", "null", "true", "[]", "{}", '""', '"x"', "[", "]", "{",
               "}", ":", ",", '"\\ud800"')


def _tiny_model() -> torch.nn.Module:
    torch.manual_seed(0)
    return torch.nn.Sequential(torch.nn.Linear(4, 3), torch.nn.BatchNorm1d(3))


def _checkpoint_seeds(work: Path) -> tuple[bytes, bytes]:
    """(model.safetensors, state.safetensors) of a checkpoint after one Adam step, as training writes them."""
    model = _tiny_model()
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-3)
    model(torch.randn(5, 4)).sum().backward()
    optimizer.step()
    manager = CheckpointManager(directory=work / "seed-checkpoints")
    folder = manager.save(model=model, optimizer=optimizer, train=TrainState(epoch=1, step=3, epoch_step=1),
                          rng={0: capture_rng(torch.device("cpu"))}, model_name="tiny", config_yaml="name: tiny\n")
    return (folder / "model.safetensors").read_bytes(), (folder / "state.safetensors").read_bytes()


def _split(data: bytes) -> tuple[dict, bytes]:
    (n,) = struct.unpack("<Q", data[:8])
    return json.loads(data[8:8 + n]), data[8 + n:]


def _join(header: dict, body: bytes) -> bytes:
    text = json.dumps(header).encode("utf-8", "surrogatepass")
    text += b" " * (-len(text) % 8)
    return struct.pack("<Q", len(text)) + text + body


def _mutate_state_json(text: str, rng: random.Random) -> str:
    if rng.random() < 0.5:
        return mutate_text(text, rng, words=_JSON_WORDS)
    blob = json.loads(text)
    op = rng.randrange(4)
    if op == 0:
        blob["optimizer"]["param_groups"] = blob["optimizer"]["param_groups"] * 2  # doubled parameter groups
    elif op == 1:
        blob["train"][rng.choice(list(blob["train"]) + ["extra"])] = rng.choice(_JSON_VALUES)
    elif op == 2:
        group = blob["optimizer"]["param_groups"][0]
        group[rng.choice(list(group))] = rng.choice(_JSON_VALUES)
    else:
        blob["optimizer"]["scalars"] = rng.choice([{"0": {"step": "x"}}, {"99": {}}, [], {"0": 1}])
    return json.dumps(blob)  # NaN / Infinity spelled as Python's json writes them


def mutate_safetensors(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    header, body = _split(seed)
    names = [k for k in header if k != "__metadata__"]
    name = rng.choice(names) if names else None
    op = rng.randrange(12)
    if op == 0 and name:
        header[name]["dtype"] = rng.choice(_DTYPES)
    elif op == 1 and name:
        shape = header[name]["shape"]
        header[name]["shape"] = rng.choice([shape + [1], shape[:-1], shape[::-1], [0], [2**40], [-1], [1.5], ["3"],
                                            None, [rng.choice([0, 2**31, 2**63])] + shape[1:]])
    elif op == 2 and name:
        start, end = header[name]["data_offsets"]
        header[name]["data_offsets"] = rng.choice([[end, start], [start + 1, end + 1], [0, 2**63], [0, end],
                                                   [start, len(body) + 8], [start, start], [-1, end], [start, None]])
    elif op == 3 and name:
        del header[name]
    elif op == 4 and name:
        header[rng.choice(["extra.weight", "0.weight.x", "", name + "_"])] = dict(header[name])
    elif op in (5, 6):
        meta = header.setdefault("__metadata__", {})
        key = rng.choice(list(meta) + ["format", "epoch", "step", "model", "config"])
        if key == "state" and key in meta:
            meta[key] = _mutate_state_json(meta[key], rng)
        elif op == 5:
            meta[key] = rng.choice(_META_VALUES)
        else:
            meta[key] = rng.choice(_JSON_VALUES)  # not a string: safetensors allows only strings
    elif op == 7 and name:
        dtype = {"F32": "<f4", "F64": "<f8"}.get(header[name]["dtype"])
        start, end = header[name]["data_offsets"]
        if dtype:
            values = np.frombuffer(body[start:end], dtype=dtype).copy()
            if values.size:
                values[rng.randrange(values.size)] = rng.choice([math.nan, math.inf, -math.inf, 3e38])
            body = body[:start] + values.tobytes() + body[end:]
    elif op == 8:
        text = mutate_text(json.dumps(header), rng, words=_JSON_WORDS, numbers=NASTY_NUMBERS)
        raw = text.encode("utf-8", "surrogatepass")
        return struct.pack("<Q", len(raw)) + raw + body
    elif op == 9:
        out = _join(header, body)
        (n,) = struct.unpack("<Q", out[:8])
        length = rng.choice([0, 1, 7, n - 1, n + 1, n + 8, len(out), 2**32, 2**63, 2**64 - 1])
        return struct.pack("<Q", length) + out[8:]
    elif op == 10:
        return _join(header, body)[:rng.randrange(len(seed))]
    else:
        return mutate_bytes(seed, rng, pool)
    return _join(header, body)


def _check_finite_model(model: torch.nn.Module) -> None:
    for key, value in model.state_dict().items():
        assert not value.is_floating_point() or bool(torch.isfinite(value).all()), f"{key} holds NaN / inf"


def weights_target(work: Path) -> Target:
    folder = work / "weights"
    folder.mkdir(exist_ok=True)
    path = folder / "model.safetensors"
    model = _tiny_model()

    def parse(data: bytes) -> dict:
        path.write_bytes(data)
        return load_model_weights(model, path, model_name="tiny")

    def check(meta: Any) -> None:
        assert isinstance(meta, dict) and all(isinstance(k, str) and isinstance(v, str) for k, v in meta.items())
        _check_finite_model(model)

    seed, _ = _checkpoint_seeds(work)
    return Target(name="checkpoint-weights", seeds=[seed], mutate=mutate_safetensors, parse=parse, check=check,
                  names_file=path.name)


def state_target(work: Path) -> Target:
    folder = work / "checkpoints" / "step-00000003"
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "state.safetensors"
    model = _tiny_model()
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-3)

    def parse(data: bytes) -> Any:
        path.write_bytes(data)
        loaded = read_training_state(folder)
        check_optimizer_state(path, loaded.optimizer, optimizer)
        return loaded

    def check(loaded: Any) -> None:
        for f in fields(TrainState):
            v = getattr(loaded.train, f.name)
            assert v is None or (isinstance(v, (int, float)) and math.isfinite(v)), f"train.{f.name} = {v!r}"
        try:  # what `train --resume` does with it next
            copy.deepcopy(optimizer).load_state_dict(loaded.optimizer)
            saved = (random.getstate(), np.random.get_state(), torch.get_rng_state())
            try:
                restore_rng(loaded.rng[0], torch.device("cpu"))
            finally:
                random.setstate(saved[0])
                np.random.set_state(saved[1])
                torch.set_rng_state(saved[2])
        except Exception as exc:  # noqa: BLE001 - the checked state must be usable
            raise AssertionError(f"the checked state cannot be restored: {type(exc).__name__}: {exc}") from None

    _, seed = _checkpoint_seeds(work)
    return Target(name="checkpoint-state", seeds=[seed], mutate=mutate_safetensors, parse=parse, check=check,
                  names_file=path.name)


# ------------------------------------------------------------------------------------------ KEY=VALUE
_BASE_CONFIG = Path(__file__).resolve().parents[2] / "bm2cp" / "configs" / "experiments" / "full-bm2cp-opv2v.yaml"
_SEED_OVERRIDES = ("optim.lr=0.001", "run.seed=7", "data.cooperative.max_agents=3", "eval.iou_thresholds=[0.5, 0.7]",
                   "run.device=cpu", "model.params.scale=lite", "optim.betas=[0.9, 0.99]", "name=fuzz",
                   "optim.grad_clip=null", "run.best_metric=ap@0.5", "data.augment.flip_prob=0.0")


def config_keys(cls: type = ExperimentConfig, prefix: str = "") -> list[str]:
    """Every dotted key of a (nested) config dataclass."""
    keys = []
    for f in fields(cls):
        key = f"{prefix}{f.name}"
        keys.append(key)
        default = f.default_factory() if callable(f.default_factory) else f.default  # type: ignore[misc]
        if is_dataclass(default):
            keys.extend(config_keys(type(default), key + "."))
    return keys


def _mutate_overrides(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    texts = seed.decode("utf-8", "surrogateescape").split("\x00")
    for _ in range(rng.randint(1, 3)):
        i = rng.randrange(len(texts))
        key, _, value = texts[i].partition("=")
        op = rng.randrange(8)
        if op == 0:
            key = rng.choice(config_keys() + ["", ".", "optim..lr", ".optim", "optim.", "optim.lr.x", "nope",
                                              "run.seed.x", " optim.lr ", "optim.lr=", "\u00e9"])
        elif op <= 3:
            value = rng.choice(NASTY_NUMBERS + NASTY_WORDS)
        elif op <= 5:
            value = mutate_text(value or "1", rng)
        elif op == 6:
            texts.append(rng.choice(_SEED_OVERRIDES))
        else:
            return mutate_bytes(seed, rng, pool)
        texts[i] = f"{key}={value}" if rng.random() < 0.95 else key + value
    return "\x00".join(texts).encode("utf-8", "surrogateescape")


def _walk_numbers(value: Any, where: str) -> None:
    if is_dataclass(value):
        for f in fields(value):
            if f"{where}.{f.name}" != ".model.params":  # free-form settings, checked by the model builder
                _walk_numbers(getattr(value, f.name), f"{where}.{f.name}")
    elif isinstance(value, (list, tuple)):
        for v in value:
            _walk_numbers(v, where)
    elif isinstance(value, float):
        assert math.isfinite(value), f"{where} = {value}"
    elif isinstance(value, int) and not isinstance(value, bool):
        assert -2**63 <= value < 2**63, f"{where} = {value} beyond int64"


def _check_config(cfg: Any) -> None:
    assert isinstance(cfg, ExperimentConfig)
    _walk_numbers(cfg, "")
    text = yaml.safe_dump(config_to_dict(cfg), sort_keys=False)  # what a run folder and its checkpoints hold
    experiment_from_yaml(text, "<resolved config>")


def overrides_target(work: Path) -> Target:
    base = read_config_file(_BASE_CONFIG)  # the experiment with its base file merged in

    def parse(data: bytes) -> ExperimentConfig:
        overrides = data.decode("utf-8", "surrogateescape").split("\x00")  # as sys.argv decodes bytes
        return config_from_dict(ExperimentConfig, base, "<fuzz>", overrides)

    seeds = [o.encode() for o in _SEED_OVERRIDES] + ["\x00".join(_SEED_OVERRIDES[:4]).encode()]
    return Target(name="key=value", seeds=seeds, mutate=_mutate_overrides, parse=parse, check=_check_config)
