"""Replay a split through the runtime: each frame's messages go through the codec, an emulated link per
directed pair of agents and the receiver's gate; the ego detects with what arrived by its deadline.

Clock: frame ``k`` of a scenario (in time order) is sensed at ``k / rate_hz`` seconds; its messages leave
``compute_ms`` after that (the agents' compute time, a setting: on this CPU the models take longer than a
10 Hz frame, so measured times would say nothing about the channel) and count when they arrive within
``deadline_ms`` of the sensor time. Links keep their queues across the frames of a scenario, so a channel
too slow for the messages falls further behind every frame, as a real one would.

A collaborator takes part in a frame when every message it sent to the ego arrived in time and passed the
gate, and every message sent to it did too (BM2CP's collaborators share depth with each other; a
collaborator missing one would not have computed the BEV cells it sent). When one drops out, the frame is
computed again without it, the same way the model handles a missing agent, and the messages of that
computation go through the codec (no link). With fp32, no loss and no rate limit nothing drops out and the
ego uses the decoded messages, which equal the sent ones bit for bit, so the result is ``bm2cp eval``'s.
"""

from __future__ import annotations

import math
import time
import zlib
from dataclasses import dataclass, field
from typing import Iterable

import numpy as np
import torch

from bm2cp.data.sample import Batch
from bm2cp.eval.frames import FrameResult, frame_result
from bm2cp.models.comm.message import Message
from bm2cp.models.select import select_agents
from bm2cp.runtime.codec import Codec, WireHeader, grid_id
from bm2cp.runtime.gate import Gate, timestamp_window
from bm2cp.runtime.link import Link
from bm2cp.runtime.wire import Wire


@dataclass(frozen=True, kw_only=True)
class ChannelSettings:
    """The emulated channel and the ego's timing.

    Attributes:
        rate_mbps: link rate (``inf``: unlimited); latency_ms, jitter_ms: per message; loss: packet loss;
        mtu: packet size (None: loss per message); rate_hz: sensor rate; deadline_ms: how long the ego waits
        after the sensor time; compute_ms: when messages leave after the sensor time; seed: of every link.
    """

    rate_mbps: float = math.inf
    latency_ms: float = 0.0
    jitter_ms: float = 0.0
    loss: float = 0.0
    mtu: int | None = 1500
    rate_hz: float = 10.0
    deadline_ms: float = 100.0
    compute_ms: float = 0.0
    seed: int = 0

    def link(self, scenario: str, sender: int, receiver: int) -> Link:
        seed = zlib.crc32(f"{self.seed}/{scenario}/{sender}/{receiver}".encode())
        return Link(rate_bps=self.rate_mbps * 1e6, latency_s=self.latency_ms / 1e3, jitter_s=self.jitter_ms / 1e3,
                    loss=self.loss, mtu=self.mtu, seed=seed)


@dataclass
class FrameLog:
    """One replayed frame: bytes on the wire (and the evaluator's count of the same messages), arrival times
    from the sensor time, outcomes, who took part (``missing``: dataset ids of the collaborators left out), the
    model's measured compute and the emulated wire time."""

    index: int
    scenario: str
    timestamp: int
    sensor_s: float
    messages: int
    bytes_on_wire: int
    evaluator_bytes: int
    arrivals_ms: list[float]
    outcomes: dict[str, int]
    collaborators: int
    collaborators_used: int
    missing: list[int]
    compute_ms: float
    wire_ms: float

    @property
    def latency_ms(self) -> float:
        """Sensor time to detections: the model's measured compute plus the last used message's arrival."""
        return self.compute_ms + self.wire_ms

    def to_dict(self) -> dict:
        return {**self.__dict__, "latency_ms": round(self.latency_ms, 3)}


@dataclass
class _Scenario:
    """Links and gates that persist over a scenario's frames (keyed by dataset agent ids)."""

    links: dict[tuple[int, int], Link] = field(default_factory=dict)
    gates: dict[int, Gate] = field(default_factory=dict)
    frames: int = 0


@dataclass
class Replayer:
    """Runs a model's two halves around the wire (module docstring)."""

    model: torch.nn.Module
    codec: Codec
    channel: ChannelSettings
    key: bytes | None = None
    _scenarios: dict[str, _Scenario] = field(default_factory=dict)

    def __post_init__(self) -> None:
        grid = getattr(self.model.lidar_encoder, "grid", None) or self.model.camera_encoder.grid
        self.grid_id = grid_id(grid.pc_range, grid.voxel_size)

    @torch.no_grad()
    def run(self, loader: Iterable[Batch], indices: Iterable[int]) -> tuple[list[FrameResult], list[FrameLog]]:
        """Every batch of one sample of ``loader`` (samples ``indices``, in time order per scenario)."""
        self.model.eval()
        results, logs = [], []
        for batch, index in zip(loader, indices):
            if batch.batch_size != 1:
                raise ValueError("replay runs one sample per batch")
            r, log = self.frame(batch, int(index))
            results.append(r)
            logs.append(log)
        return results, logs

    def frame(self, batch: Batch, index: int) -> tuple[FrameResult, FrameLog]:
        sample = batch.samples[0]
        ids = [int(a.agent_id) for a in sample.agents]
        state = self._scenarios.setdefault(str(sample.scenario), _Scenario())
        sensor_s = state.frames / self.channel.rate_hz
        state.frames += 1
        start = time.perf_counter()
        sent = self.model.transmit(batch)
        wire = Wire(codec=self.codec, key=self.key, deadline_s=self.channel.deadline_ms / 1e3,
                    link=lambda s, r: self._link(state, sample.scenario, ids[s], ids[r]),
                    gate=lambda r: self._gate(state, ids, r))
        carried = wire.carry(sent.messages[0], frame_s=sensor_s, compute_s=self.channel.compute_ms / 1e3,
                             grid_id=self.grid_id)
        absent = set(carried.failed_senders.get(0, set())) | {r for r in carried.failed_senders if r != 0}
        n = len(ids)
        if not absent:
            used_batch, out = batch, self.model.receive(batch, sent, [carried.delivered])
        else:
            rows = [0] + [j for j in range(1, n) if j not in absent]
            used_batch = select_agents(batch, rows, record_len=[len(rows)])
            again = self.model.transmit(used_batch)
            out = self.model.receive(used_batch, again, [[self._through_codec(m, sensor_s) for m in again.messages[0]]])
        det = self.model.postprocess(out, used_batch)[0]
        compute_ms = (time.perf_counter() - start) * 1e3
        result = frame_result(index, sample, det, batch.gt_boxes[0], out.messages[0])
        arrived = [a for a, ok in zip(carried.arrivals_s, carried.in_time) if ok]
        log = FrameLog(
            index=index, scenario=str(sample.scenario), timestamp=int(sample.timestamp), sensor_s=sensor_s,
            messages=len(sent.messages[0]), bytes_on_wire=carried.bytes_on_wire,
            evaluator_bytes=sum(m.num_bytes for m in sent.messages[0]),
            arrivals_ms=[round(a * 1e3, 3) for a in carried.arrivals_s], outcomes=dict(carried.outcomes),
            collaborators=n - 1, collaborators_used=n - 1 - len(absent), missing=[ids[j] for j in sorted(absent)],
            compute_ms=round(compute_ms, 3),
            wire_ms=round(max(arrived, default=0.0) * 1e3, 3))
        return result, log

    def _link(self, state: _Scenario, scenario: str, sender: int, receiver: int) -> Link:
        key = (sender, receiver)
        if key not in state.links:
            state.links[key] = self.channel.link(scenario, sender, receiver)
        return state.links[key]

    def _gate(self, state: _Scenario, ids: list[int], receiver: int) -> Gate:
        # Messages carry sample-local agent indices; one gate per receiving dataset agent keeps its replay
        # memory across frames, over the senders of this frame.
        gate = state.gates.get(ids[receiver])
        if gate is None:
            gate = Gate(codec=self.codec, receiver=receiver, known_senders=frozenset(range(len(ids))),
                        key=self.key, grid_id=self.grid_id, **timestamp_window(self.channel.deadline_ms / 1e3))
            state.gates[ids[receiver]] = gate
        gate.receiver = receiver
        gate.known_senders = frozenset(range(len(ids)))
        return gate

    def _through_codec(self, m: Message, sensor_s: float) -> Message:
        frame = self.codec.encode(m, WireHeader(timestamp_ns=int(round(sensor_s * 1e9)), grid_id=self.grid_id))
        return self.codec.decode(frame).message


def summarise(logs: list[FrameLog]) -> dict:
    """Totals over the frames: bytes, message outcomes, collaborators used and latency percentiles."""
    outcomes: dict[str, int] = {}
    for log in logs:
        for k, v in log.outcomes.items():
            outcomes[k] = outcomes.get(k, 0) + v
    sent = sum(log.messages for log in logs)
    collab = sum(log.collaborators for log in logs)
    lat = np.array([log.latency_ms for log in logs]) if logs else np.zeros(1)
    return {
        "frames": len(logs), "messages": sent, "outcomes": outcomes,
        "delivered_fraction": outcomes.get("delivered", 0) / sent if sent else 1.0,
        "collaborators_used_fraction": (sum(log.collaborators_used for log in logs) / collab) if collab else 1.0,
        "mean_bytes_on_wire": float(np.mean([log.bytes_on_wire for log in logs])) if logs else 0.0,
        "mean_evaluator_bytes": float(np.mean([log.evaluator_bytes for log in logs])) if logs else 0.0,
        "latency_ms_median": float(np.median(lat)), "latency_ms_p99": float(np.percentile(lat, 99)),
        "compute_ms_median": float(np.median([log.compute_ms for log in logs])) if logs else 0.0,
        "wire_ms_median": float(np.median([log.wire_ms for log in logs])) if logs else 0.0,
    }
