"""The ego's loop over a split with every collaborator in its own process, over ZeroMQ on loopback
(``bm2cp replay --agents-as-processes``).

Collaborator slot ``r`` (row ``r`` of every frame, whichever dataset agent sits there) is process ``r``
(:mod:`bm2cp.runtime.agent_process`); the ego is this process. For each frame, in time order per scenario:

1. the ego sends a tick (frame, dataset index, the live rows) to every live collaborator of the frame;
2. round 1: every participant sends the others its depth messages (BM2CP) and says done;
3. round 2: every collaborator sends the ego its message (BEV cells, points or boxes) and says done;
4. the ego fuses what arrived in time and passed its gate, from the collaborators that took part, and
   detects (:func:`bm2cp.models.agent_split.ego_output`).

A collaborator takes part when its round-2 messages all arrived in time and passed the gate. One that is
dead, or says nothing within ``wait_s``, is counted ``missing``; its row is left out, as a missing agent is in
the model, and the loop goes on. Unlike :class:`bm2cp.runtime.replay.Replayer`, a collaborator that lost some
of the depth sent to it still takes part: it lifts those pixels with its predicted depth, as it would on the
road. With fp32, no loss and no rate limit every message arrives, and the detections are ``bm2cp eval``'s up to
float rounding of per-agent convolutions. ``compute_ms`` in the log is the measured wall time from the tick to
the detections, all processes computing in parallel; the emulated wire time is added to it as in the replay.
"""

from __future__ import annotations

import multiprocessing
import time
from collections import Counter
from dataclasses import replace
from typing import Callable

import torch

from bm2cp.engine.builders import build_collate
from bm2cp.errors import ConfigError
from bm2cp.eval.frames import FrameResult, frame_result
from bm2cp.models.agent_split import check_splittable, depth_messages, ego_output, ego_transmit
from bm2cp.runtime.agent_process import ScenarioLinks, agent_main, model_grid_id
from bm2cp.runtime.fleet_spec import FleetSpec
from bm2cp.runtime.peer import Peer, envelope_problem
from bm2cp.runtime.replay import FrameLog
from bm2cp.runtime.rounds import accept_round, send_round

_HELLO_S = 300.0  # building the model and the dataset in each process, on a loaded 2-core machine
#: The counts of a done envelope that the ego adds up (what :func:`bm2cp.runtime.rounds.send_round` sends).
DONE_COUNTS = ("messages", "bytes", "elements", "evaluator_bytes")


def usable_dones(dones: list[dict]) -> tuple[list[dict], int]:
    """(the done envelopes whose counts the ego may add up, how many others there were): a done envelope
    that lacks one of :data:`DONE_COUNTS` or that :func:`~bm2cp.runtime.peer.envelope_problem` refuses is a
    counted ``bad_envelope``, never a ``KeyError``; its counts and depth outcomes are left out."""
    good = [d for d in dones if envelope_problem(d) is None and all(k in d for k in DONE_COUNTS)]
    return good, len(dones) - len(good)


def run_fleet(spec: FleetSpec, loaded, indices: list[int], *, agents: int | None = None,
              on_frame: Callable[[int, dict[int, multiprocessing.Process]], None] | None = None,
              ) -> tuple[list[FrameResult], list[FrameLog]]:
    """Replay ``indices`` of ``loaded`` (:class:`bm2cp.runtime.session.Loaded`) with ``agents`` collaborator
    processes (default: the data's ``max_agents - 1``). ``on_frame(k, processes)`` is called after frame k."""
    model = loaded.model.eval()
    try:
        check_splittable(model)
    except ValueError as exc:
        raise ConfigError(f"--agents-as-processes: {exc}") from None
    agents = loaded.cfg.data.cooperative.max_agents - 1 if agents is None else agents
    peer = Peer(row=0)
    ctx = multiprocessing.get_context("spawn")
    procs = {r: ctx.Process(target=agent_main, args=(spec.to_json(), r, peer.address), daemon=True)
             for r in range(1, agents + 1)}
    try:
        for p in procs.values():
            p.start()
        _introduce(peer, procs)
        return _frames(spec, loaded, model, peer, procs, indices, on_frame)
    finally:
        for r, p in procs.items():
            if p.is_alive() and r in peer.outboxes:
                peer.send(r, {"type": "stop"})
        for p in procs.values():
            p.join(timeout=10)
            if p.is_alive():
                p.terminate()
                p.join(timeout=5)
        peer.close()


def _introduce(peer: Peer, procs: dict[int, multiprocessing.Process]) -> None:
    """Wait for every agent's hello, then tell each where the others listen."""
    addresses: dict[int, str] = {}
    end = time.monotonic() + _HELLO_S
    while len(addresses) < len(procs):
        dead = [r for r, p in procs.items() if r not in addresses and not p.is_alive()]
        if dead:
            raise ConfigError(f"--agents-as-processes: agent process {dead[0]} exited while starting "
                              f"(exit code {procs[dead[0]].exitcode})")
        if time.monotonic() > end:
            raise ConfigError(f"--agents-as-processes: no hello from {sorted(set(procs) - set(addresses))} "
                              f"within {_HELLO_S:.0f} s")
        env = peer.receive(0.2)
        if env is not None and env.head["type"] == "hello" and env.head.get("from") in procs:
            addresses[int(env.head["from"])] = str(env.head["address"])
            peer.connect(int(env.head["from"]), str(env.head["address"]))
    for r in procs:
        peer.send(r, {"type": "peers", "addresses": {str(k): v for k, v in addresses.items()}})


def _frames(spec, loaded, model, peer, procs, indices, on_frame):
    collate = build_collate(loaded.cfg)
    codec, grid = spec.codec_object(), model_grid_id(model)
    deadline_s = spec.channel.deadline_ms / 1e3
    clocks: dict[str, int] = {}
    state: ScenarioLinks | None = None
    results, logs = [], []
    alive = lambda r: procs[r].is_alive()  # noqa: E731
    for k, index in enumerate(indices):
        batch = collate([loaded.dataset[index]]).to(loaded.device)
        sample = batch.samples[0]
        n, scenario = int(batch.record_len[0]), str(sample.scenario)
        if n - 1 > len(procs):
            raise ConfigError(f"frame {index} has {n} agents, more than the {len(procs)} collaborator processes + ego")
        sensor_s = clocks.get(scenario, 0) / spec.channel.rate_hz
        clocks[scenario] = clocks.get(scenario, 0) + 1
        if state is None or state.scenario != scenario:
            state = ScenarioLinks(spec=spec, scenario=scenario, row=0, codec=codec, grid=grid)
        live = {0} | {r for r in range(1, n) if alive(r)}
        start = time.perf_counter()
        for r in live - {0}:
            peer.send(r, {"type": "tick", "frame": k, "index": int(index), "live": sorted(live),
                          "sensor_s": sensor_s, "scenario": scenario})
        common = dict(codec=codec, key=spec.key, link=state.link, frame=k, sensor_s=sensor_s, grid_id=grid)
        with torch.no_grad():
            depth = depth_messages(model, batch, 0)
        own_sent = send_round(peer, depth, round=1, leave_s=sensor_s + spec.channel.compute_ms / 1e3, live=live,
                              **common)
        gate = state.gate_for(live)
        got1 = peer.collect(frame=k, round=1, expected=live - {0}, wait_s=spec.wait_s, alive=alive)
        acc1 = accept_round(got1, gate=gate, sensor_s=sensor_s, deadline_s=deadline_s)
        with torch.no_grad():
            own = ego_transmit(model, batch, acc1.messages)
        got2 = peer.collect(frame=k, round=2, expected=live - {0}, wait_s=spec.wait_s, alive=alive)
        acc2 = accept_round(got2, gate=gate, sensor_s=sensor_s, deadline_s=deadline_s)
        absent = (set(range(1, n)) - live) | acc2.failed
        present = [r for r in range(1, n) if r not in absent]
        with torch.no_grad():
            out, view = ego_output(model, batch, own, present, acc2.messages)
            det = model.postprocess(out, view)[0]
        compute_ms = (time.perf_counter() - start) * 1e3
        dones, bad_dones = usable_dones([d for got in (got1, got2) for d in got.done.values()])
        results.append(_result(index, sample, det, batch, out.messages[0], own_sent, dones))
        logs.append(_log(index, sample, sensor_s, n, live, absent, acc1, acc2, got2, dones, own_sent, compute_ms,
                         bad_dones))
        if on_frame is not None:
            on_frame(k, procs)
    return results, logs


def _result(index, sample, det, batch, received, own_sent, dones) -> FrameResult:
    """The frame's result; its totals count every message any participant sent (as the evaluator does)."""
    r = frame_result(index, sample, det, batch.gt_boxes[0], received)
    return replace(r, num_elements=own_sent.elements + sum(d["elements"] for d in dones),
                   num_bytes=own_sent.evaluator_bytes + sum(d["evaluator_bytes"] for d in dones),
                   num_messages=own_sent.messages + sum(d["messages"] for d in dones))


def _log(index, sample, sensor_s, n, live, absent, acc1, acc2, got2, dones, own_sent, compute_ms,
         bad_dones: int = 0) -> FrameLog:
    outcomes = Counter(acc1.outcomes) + Counter(acc2.outcomes)
    down = len(set(range(1, n)) - live)  # processes found dead before the tick: their messages are missing
    if down:
        outcomes["missing"] += down
    if bad_dones:
        outcomes["bad_envelope"] += bad_dones
    usable = [id(d) for d in dones]
    for done in got2.done.values():  # what the collaborators made of the depth sent to them
        if id(done) in usable:
            outcomes.update({str(key): int(v) for key, v in done.get("depth_outcomes", {}).items()})
    ids = [int(a.agent_id) for a in sample.agents]
    return FrameLog(
        index=int(index), scenario=str(sample.scenario), timestamp=int(sample.timestamp), sensor_s=sensor_s,
        messages=own_sent.messages + sum(d["messages"] for d in dones),
        bytes_on_wire=own_sent.bytes_on_wire + sum(d["bytes"] for d in dones),
        evaluator_bytes=own_sent.evaluator_bytes + sum(d["evaluator_bytes"] for d in dones),
        arrivals_ms=[round(a * 1e3, 3) for a in acc1.arrivals_s + acc2.arrivals_s], outcomes=dict(outcomes),
        collaborators=n - 1, collaborators_used=n - 1 - len(absent), missing=[ids[r] for r in sorted(absent)],
        compute_ms=round(compute_ms, 3), wire_ms=round(acc2.last_used_s * 1e3, 3))
