"""Running many scenarios: worker processes, shards, progress bar, resume, and the dataset writers.

Progress is recorded in ``<out>/.simulate/``: ``config.yaml`` (the resolved preset; a resumed run must use the
same one) and one ``<split>/<scenario>.done`` marker per finished scenario, written only after every file of
the scenario (and, for DAIR, the ``data_info.json`` that lists it) is on disk. A resumed run skips scenarios
with a marker and regenerates any other one from scratch (the data are deterministic, so rewritten files are
identical). OPV2V scenarios are written by the worker processes themselves; DAIR-V2X-C keeps one index for the
whole dataset, so workers stream their frames to the parent, which owns the single :class:`DAIRWriter`.
"""

from __future__ import annotations

import multiprocessing as mp
import queue as queue_mod
import signal
import traceback
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator

import yaml
from tqdm import tqdm

from bm2cp.data.io.files import atomic_write_bytes, read_regular
from bm2cp.config import config_to_dict
from bm2cp.errors import ConfigError
from bm2cp.sim.config import SimConfig
from bm2cp.sim.scenario import ScenarioSimulator, ScenarioSpec, make_spec

_DONE = ".simulate"


@dataclass
class RunPlan:
    """Which scenarios a run makes: per split a count, frames per scenario, base seed, shard ``i`` of ``n``."""

    counts: dict[str, int]
    frames: int
    seed: int
    shard: tuple[int, int] = (0, 1)

    def specs(self) -> list[ScenarioSpec]:
        out = []
        for split, count in self.counts.items():
            out += [make_spec(self.seed, split, i, self.frames) for i in range(count)]
        i, n = self.shard
        return [s for k, s in enumerate(out) if k % n == i]


def _marker(out: Path, spec: ScenarioSpec) -> Path:
    return out / _DONE / spec.split / f"{spec.name}.done"


def _mark_done(out: Path, spec: ScenarioSpec) -> None:
    path = _marker(out, spec)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(path, yaml.safe_dump({"seed": spec.seed, "index": spec.index, "frames": spec.frames}).encode())


def _check_config(out: Path, cfg: SimConfig) -> None:
    path = out / _DONE / "config.yaml"
    current = yaml.safe_dump(config_to_dict(cfg), sort_keys=True)
    if path.is_file():
        if read_regular(path, "config", error=lambda p, why: ConfigError(f"{p}: {why}")).decode(
                "utf-8", errors="replace") != current:
            raise ConfigError(f"{out}: was generated with another simulator config ({path}); "
                              "use a new --out folder or the same preset and overrides")
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(path, current.encode())  # a unique temporary name: simulate --shard runs side by side


def _protocol(cfg: SimConfig, spec: ScenarioSpec, sim: ScenarioSimulator) -> dict:
    """The scenario's settings, with the LiDAR channels each agent carries (the per-CAV draw)."""
    return {"simulator": "bm2cp.sim", "preset": cfg.name, "seed": spec.seed, "split": spec.split,
            "index": spec.index, "frames": spec.frames, "frame_rate_hz": 10, "config": config_to_dict(cfg),
            "agent_lidar_channels": {int(a.agent_id): int(a.lidar.channels) for a in sim.agents}}


def _opv2v_job(args: tuple[SimConfig, ScenarioSpec, str], on_frame=None) -> tuple[str, int]:
    """Simulate and write one OPV2V scenario; ``on_frame()`` is called after each frame (progress)."""
    from bm2cp.data.opv2v import OPV2VWriter

    cfg, spec, out = args
    writer = OPV2VWriter(out, pcd_encoding=cfg.pcd_encoding)
    sim = ScenarioSimulator(cfg=cfg, spec=spec)
    n = 0
    for sf in sim.frames():
        writer.write_frame(sf.frame)
        n += 1
        if on_frame is not None:
            on_frame()
    writer.write_protocol(spec.split, spec.name, _protocol(cfg, spec, sim))
    _mark_done(Path(out), spec)
    return spec.name, n


def _opv2v_worker(jobs: list[tuple[SimConfig, ScenarioSpec, str]], queue) -> None:
    """A worker process: writes its OPV2V scenarios itself and reports each one's frame count."""
    try:
        for job in jobs:
            name, n = _opv2v_job(job)
            queue.put(("done", name, n))
    except Exception:  # report to the parent, which owns the exit code
        queue.put(("error", None, traceback.format_exc()))
    queue.put(("exit", None, None))


def _dair_worker(cfg: SimConfig, specs: list[ScenarioSpec], queue) -> None:
    try:
        for spec in specs:
            for sf in ScenarioSimulator(cfg=cfg, spec=spec).frames():
                queue.put(("frame", spec.name, sf.frame))
            queue.put(("done", spec.name, None))
    except Exception:  # report to the parent, which owns the writer and the exit code
        queue.put(("error", None, traceback.format_exc()))
    queue.put(("exit", None, None))


def run_plan(*, cfg: SimConfig, plan: RunPlan, out: str | Path, workers: int = 1, progress: bool = True) -> dict:
    """Generate every unfinished scenario of ``plan``; returns {"done": n, "skipped": n, "frames": n}."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    _check_config(out, cfg)
    specs = plan.specs()
    todo = [s for s in specs if not _marker(out, s).is_file()]
    skipped = len(specs) - len(todo)
    bar = tqdm(total=len(todo) * plan.frames, unit="frame", desc=f"simulate {cfg.name}", disable=not progress)
    frames = 0
    workers = max(1, min(workers, len(todo))) if todo else 1
    if cfg.format == "opv2v":
        jobs = [(cfg, s, str(out)) for s in todo]
        if workers == 1:  # in-process: the bar moves frame by frame
            for job in jobs:
                frames += _opv2v_job(job, on_frame=lambda: bar.update(1))[1]
        else:
            frames = _run_workers(_opv2v_worker, [(jobs[w::workers],) for w in range(workers)],
                                  lambda kind, name, n: bar.update(n) if kind == "done" else None)
    else:
        frames = _run_dair(cfg, todo, out, workers, bar)
    bar.close()
    return {"done": len(todo), "skipped": skipped, "frames": frames}


def _run_dair(cfg: SimConfig, todo: list[ScenarioSpec], out: Path, workers: int, bar) -> int:
    from bm2cp.data.dair_writer import DAIRWriter

    by_name = {s.name: s for s in todo}
    writer = DAIRWriter(out)

    def on_message(kind: str, name, frame) -> None:
        if kind == "frame":
            writer.write_frame(frame)
            bar.update(1)
        elif kind == "done":
            writer.close()  # the index now lists every frame of this scenario
            _mark_done(out, by_name[name])

    return _run_workers(_dair_worker, [(cfg, todo[w::workers]) for w in range(workers)], on_message)


@contextmanager
def _sigint_blocked() -> Iterator[None]:
    """SIGINT blocked in this thread within the block (a no-op where the platform has no signal masks); a child
    started here inherits the blocked mask across its exec, so it cannot be interrupted before
    :func:`_worker_main` ignores the signal."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _worker_main(target, *args) -> None:
    """A worker process: SIGINT ignored (the parent owns Ctrl-C and stops its workers itself, bm2cp.processes),
    then ``target(*args)``."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    target(*args)


def _run_workers(target, args: list[tuple], on_message) -> int:
    """Run ``target(*a, queue)`` in one spawned process per ``a`` of ``args``; pass each ``(kind, name, value)``
    message but ``exit`` / ``error`` to ``on_message`` in this process; returns the frames reported (``frame``
    messages count one, a ``done`` message its value where that is a frame count).

    Plain processes and one queue, not ``multiprocessing.Pool``: a signal stops every worker at once
    (:mod:`bm2cp.processes`), and a Pool whose workers died holding its task queue's lock waits for that lock
    forever in its clean-up; here the parent only joins with a timeout and terminates what is left.
    """
    ctx = mp.get_context("spawn")
    queue = ctx.Queue(maxsize=8)
    procs = [ctx.Process(target=_worker_main, args=(target, *a, queue), daemon=True) for a in args]
    with _sigint_blocked():  # a Ctrl-C to the whole group is the parent's to handle, even during a worker's start
        for p in procs:
            p.start()
    alive, frames = len(procs), 0
    try:
        while alive:
            try:
                kind, name, value = queue.get(timeout=10.0)
            except queue_mod.Empty:
                if not any(p.is_alive() for p in procs):
                    raise RuntimeError("simulator workers exited without finishing") from None
                continue
            if kind == "error":
                raise RuntimeError(f"a simulator worker failed:\n{value}")
            if kind == "exit":
                alive -= 1
                continue
            if kind == "frame":
                frames += 1
            elif kind == "done" and isinstance(value, int):
                frames += value
            on_message(kind, name, value)
    finally:
        for p in procs:
            p.join(timeout=1.0)
            if p.is_alive():
                p.terminate()
    for p in procs:
        if p.exitcode not in (0, None):
            raise RuntimeError(f"a simulator worker failed (exit code {p.exitcode})")
    return frames
