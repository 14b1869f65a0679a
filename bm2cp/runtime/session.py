"""``bm2cp replay``: load a checkpoint as ``bm2cp eval`` does, replay a split through the runtime, score it and
write the result, the per-frame log and the predictions file."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch
from torch.utils.data import DataLoader

from bm2cp.data.io import write_json, write_yaml
from bm2cp.data.io.files import atomic_write_bytes, read_regular
from bm2cp.engine import builders
from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata, resolve_checkpoint
from bm2cp.engine.distributed import env_dist_info, resolve_device
from bm2cp.engine.evaluate import EvalRequest, checkpoint_inputs, default_result_path, evaluation_config
from bm2cp.eval.scoring import score_frames, write_predictions
from bm2cp.engine.fusion_switch import current_strategy
from bm2cp.eval.report import format_table
from bm2cp.errors import ConfigError
from bm2cp.output_paths import PathRole, check_no_clash, check_output_file
from bm2cp.runtime.codec import Codec
from bm2cp.runtime.replay import ChannelSettings, Replayer, summarise
from bm2cp.runtime.values import CODINGS_BY_NAME

_MIN_KEY_BYTES = 16  # an HMAC key shorter than 128 bits is refused (NIST SP 800-107: key >= security strength)


@dataclass(kw_only=True)
class ReplayRequest:
    """The flags of ``bm2cp replay``."""

    path: Path
    overrides: list[str] = field(default_factory=list)
    split: str | None = None
    codec: str = "fp32"
    rate_mbps: float = math.inf
    latency_ms: float = 0.0
    jitter_ms: float = 0.0
    loss: float = 0.0
    deadline_ms: float = 100.0
    compute_ms: float = 0.0
    key_file: Path | None = None
    frames: int | None = None
    seed: int = 0
    device: str | None = None
    save_predictions: Path | None = None
    out: Path | None = None
    log: Path | None = None
    agents_as_processes: bool = False
    wait_s: float = 30.0
    imports: list[str] = field(default_factory=list)  # --import: passed to every agent process too


@dataclass
class ReplayReport:
    result: dict[str, Any]
    wire: dict[str, Any]
    table: str
    result_path: Path
    log_path: Path


def _channel(req: ReplayRequest) -> ChannelSettings:
    for name in ("latency_ms", "jitter_ms", "deadline_ms", "compute_ms"):
        value = getattr(req, name)
        if not (math.isfinite(value) and value >= 0):
            raise ConfigError(f"--{name.replace('_', '-')} {value}: must be a finite number >= 0")
    if not req.rate_mbps > 0:
        raise ConfigError(f"--rate-mbps {req.rate_mbps}: must be > 0 (inf: unlimited)")
    if not 0 <= req.loss < 1:
        raise ConfigError(f"--loss {req.loss}: must be in [0, 1)")
    if not (math.isfinite(req.wait_s) and req.wait_s > 0):
        raise ConfigError(f"--wait-s {req.wait_s}: must be a finite number > 0")
    if req.frames is not None and req.frames < 1:
        raise ConfigError(f"--frames {req.frames}: must be >= 1")
    return ChannelSettings(rate_mbps=req.rate_mbps, latency_ms=req.latency_ms, jitter_ms=req.jitter_ms,
                           loss=req.loss, deadline_ms=req.deadline_ms, compute_ms=req.compute_ms, seed=req.seed)


def _key(path: Path | None) -> bytes | None:
    if path is None:
        return None
    # a regular file of a few bytes: a FIFO, /dev/zero or a multi-GB sparse file is refused before any read
    key = read_regular(path, "key", error=lambda p, why: ConfigError(f"--key-file {p}: {why}")).strip()
    if len(key) < _MIN_KEY_BYTES:
        raise ConfigError(f"--key-file {path}: a fleet key needs at least {_MIN_KEY_BYTES} bytes, got {len(key)}")
    return key


@dataclass
class Loaded:
    """A checkpoint's model and the split's dataset, built as ``bm2cp eval`` builds them."""

    cfg: Any
    weights: Path
    run_dir: Path | None
    split: str
    model: torch.nn.Module
    dataset: Any
    device: torch.device

    def loader(self, indices: list[int]) -> DataLoader:
        return DataLoader(torch.utils.data.Subset(self.dataset, indices), batch_size=1, shuffle=False,
                          collate_fn=builders.build_collate(self.cfg), num_workers=self.cfg.data.num_workers)


def resolve_replay(path: Path, overrides: list[str], *, split: str | None, device: str | None,
                   imports: list[str] = ()):
    """(weights, run dir, config, split) of a replay request, checked before anything is built; ``imports``
    (``--import``) and the stored config's are imported first, as for ``bm2cp eval``."""
    weights, run_dir = resolve_checkpoint(path)
    metadata = read_model_metadata(weights)
    cfg = evaluation_config(EvalRequest(path=path, overrides=overrides, device=device, batch_size=1,
                                        imports=list(imports)), metadata, str(weights))
    return weights, run_dir, cfg, split or cfg.data.test_split


def load_replay(weights: Path, run_dir: Path | None, cfg: Any, split: str) -> Loaded:
    """Build the model (weights loaded, on the config's device) and the split's dataset."""
    device = resolve_device(cfg.run.device, env_dist_info())
    model = builders.build_model(cfg)
    load_model_weights(model, weights, model_name=cfg.model.name)
    model.to(device)
    dataset = builders.build_dataset(cfg, split, training=False, modalities=builders.model_modalities(model))
    return Loaded(cfg=cfg, weights=weights, run_dir=run_dir, split=split, model=model, dataset=dataset,
                  device=device)


def replay_checkpoint(req: ReplayRequest) -> ReplayReport:
    """Run the replay of ``req`` (every input checked before any inference)."""
    channel, key = _channel(req), _key(req.key_file)
    weights, run_dir, cfg, split = resolve_replay(req.path, req.overrides, split=req.split, device=req.device,
                                                  imports=req.imports)
    mode = "processes" if req.agents_as_processes else "replay"
    out = req.out or default_result_path(weights, run_dir, f"{split}_{mode}-{req.codec}")
    log_path = req.log or out.with_suffix(".frames.jsonl")
    outputs = [PathRole("--out", out), PathRole("--log", log_path),
               PathRole("--save-predictions", req.save_predictions)]
    for role in outputs:
        if role.path is not None:
            check_output_file(role.path, role.what)
    check_no_clash(inputs=checkpoint_inputs(weights, run_dir, cfg) + [PathRole("--key-file", req.key_file)],
                   outputs=outputs)
    loaded = load_replay(weights, run_dir, cfg, split)
    model, device, dataset = loaded.model, loaded.device, loaded.dataset
    n = len(dataset) if req.frames is None else min(req.frames, len(dataset))
    if n == 0:
        raise ConfigError(f"{cfg.data.dataset_root}: split {split!r} has no frames to replay")
    indices = list(range(n))
    codec = Codec(features=CODINGS_BY_NAME[req.codec])
    if req.agents_as_processes:
        from bm2cp.runtime.fleet import run_fleet
        from bm2cp.runtime.fleet_spec import FleetSpec

        spec = FleetSpec(path=str(req.path), overrides=list(req.overrides), split=split, device=req.device,
                         codec=req.codec, channel=channel, key=key, wait_s=req.wait_s, imports=list(cfg.imports))
        frames, logs = run_fleet(spec, loaded, indices)
    else:
        replayer = Replayer(model=model, codec=codec, channel=channel, key=key)
        frames, logs = replayer.run((b.to(device) for b in loaded.loader(indices)), indices)

    scores = score_frames(frames, cfg.eval)
    wire = summarise(logs)
    setting = {"checkpoint": str(weights), "model": cfg.model.name, "split": split,
               "agents_as_processes": req.agents_as_processes,
               "collaboration": current_strategy(model), "codec": req.codec, "signed": key is not None,
               "channel": {k: (str(v) if isinstance(v, float) and not math.isfinite(v) else v)
                           for k, v in channel.__dict__.items()}}
    result = {**setting, **scores.to_dict(), "wire": wire}
    out.parent.mkdir(parents=True, exist_ok=True)
    (write_json if out.suffix.lower() == ".json" else write_yaml)(out, result)
    log_path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(log_path, "".join(json.dumps(log.to_dict()) + "\n" for log in logs).encode("utf-8"))
    if req.save_predictions is not None:
        req.save_predictions.parent.mkdir(parents=True, exist_ok=True)
        write_predictions(req.save_predictions, frames, split=split, metadata={"model": cfg.model.name,
                                                                                 "split": split, "codec": req.codec})
    table = format_table(scores.result, title=f"{cfg.model.name} replayed on {split} ({req.codec}) -- {weights}")
    table += (f"\nwire: {wire['mean_bytes_on_wire']:.0f} B/frame (evaluator {wire['mean_evaluator_bytes']:.0f}), "
              f"delivered {wire['delivered_fraction']:.3f}, collaborators used {wire['collaborators_used_fraction']:.3f}")
    return ReplayReport(result=result, wire=wire, table=table, result_path=out, log_path=log_path)
