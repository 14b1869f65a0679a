"""One collaborator as its own process (``bm2cp replay --agents-as-processes``).

The process builds the checkpoint's model and the split's dataset itself (as ``bm2cp eval`` does), then serves
the ego's ticks: for tick ``(frame, dataset index, live rows)`` it loads that cooperative frame, takes its own
row ``row`` and, with the model parts split per agent (:mod:`bm2cp.models.agent_split`):

1. sends every other live participant its depth messages (BM2CP's cooperative depth; none for other models);
2. gates and decodes the depth that reached it by the deadline, encodes its own sensors with it;
3. sends the ego what its collaboration strategy sends (BEV cells, points or boxes).

It reads only its own row's LiDAR and images: the others' rows enter as poses and camera calibration, what
they broadcast. Every message goes through the codec and the sender's emulated link to each receiver
(:mod:`bm2cp.runtime.rounds`). The loop ends on ``stop``, or when no tick comes for ``idle_s``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import torch

from bm2cp.engine.builders import build_collate
from bm2cp.models.agent_split import collaborator_messages, depth_messages
from bm2cp.runtime.codec import Codec, grid_id
from bm2cp.runtime.fleet_spec import FleetSpec
from bm2cp.runtime.gate import Gate, timestamp_window
from bm2cp.runtime.link import Link
from bm2cp.runtime.peer import Peer
from bm2cp.runtime.rounds import accept_round, send_round


@dataclass
class ScenarioLinks:
    """One participant's outgoing links and its gate, kept over a scenario's frames (queues and replay
    memory persist; a new scenario starts its clock again at 0)."""

    spec: FleetSpec
    scenario: str
    row: int
    codec: Codec
    grid: int
    links: dict[int, Link] = field(default_factory=dict)
    gate: Gate | None = None

    def link(self, receiver: int) -> Link:
        if receiver not in self.links:
            self.links[receiver] = self.spec.channel.link(self.scenario, self.row, receiver)
        return self.links[receiver]

    def gate_for(self, live: set[int]) -> Gate:
        if self.gate is None:
            self.gate = Gate(codec=self.codec, receiver=self.row, known_senders=frozenset(live), key=self.spec.key,
                             grid_id=self.grid, **timestamp_window(self.spec.channel.deadline_ms / 1e3))
        self.gate.known_senders = frozenset(live)
        return self.gate


def model_grid_id(model: torch.nn.Module) -> int:
    grid = getattr(model.lidar_encoder, "grid", None) or model.camera_encoder.grid
    return grid_id(grid.pc_range, grid.voxel_size)


def agent_main(spec_json: str, row: int, ego_address: str) -> None:
    """Entry point of collaborator process ``row`` (started by :func:`bm2cp.runtime.fleet.run_fleet`)."""
    from bm2cp.runtime.session import load_replay, resolve_replay

    torch.set_num_threads(1)
    spec = FleetSpec.from_json(spec_json)
    weights, run_dir, cfg, split = resolve_replay(Path(spec.path), spec.overrides, split=spec.split,
                                                  device=spec.device, imports=spec.imports)
    loaded = load_replay(weights, run_dir, cfg, split)
    model = loaded.model.eval()
    collate = build_collate(cfg)
    codec, grid = spec.codec_object(), model_grid_id(model)
    peer = Peer(row=row)
    try:
        peer.connect(0, ego_address)
        peer.send(0, {"type": "hello", "from": row, "address": peer.address})
        scenarios: dict[str, ScenarioLinks] = {}
        while True:
            env = peer.receive(spec.idle_s)
            if env is None or env.head["type"] == "stop":
                return
            head = env.head
            if head["type"] == "peers":
                for other, address in head.get("addresses", {}).items():
                    if int(other) not in (row, 0):
                        peer.connect(int(other), str(address))
                continue
            if head["type"] in ("data", "done"):
                peer.pending.append(env)  # a peer's round arrived before the ego's tick
                continue
            if head["type"] != "tick":
                continue
            live = {int(r) for r in head["live"]}
            scenario = str(head["scenario"])
            state = scenarios.get(scenario)
            if state is None:
                scenarios.clear()  # frames of one scenario come in time order
                state = scenarios[scenario] = ScenarioLinks(spec=spec, scenario=scenario, row=row, codec=codec,
                                                            grid=grid)
            _serve_tick(spec, model, collate, loaded, peer, state, head, live, grid)
    finally:
        peer.close()


def _serve_tick(spec, model, collate, loaded, peer: Peer, state: ScenarioLinks, head: dict, live: set[int],
                grid: int) -> None:
    frame, sensor_s = int(head["frame"]), float(head["sensor_s"])
    start = time.perf_counter()
    batch = collate([loaded.dataset[int(head["index"])]]).to(loaded.device)
    row = peer.row
    leave_s = sensor_s + spec.channel.compute_ms / 1e3
    deadline_s = spec.channel.deadline_ms / 1e3
    with torch.no_grad():
        depth = depth_messages(model, batch, row)
    common = dict(codec=state.codec, key=spec.key, link=state.link, frame=frame, sensor_s=sensor_s, grid_id=grid)
    send_round(peer, depth, round=1, leave_s=leave_s, live=live, **common)
    got = peer.collect(frame=frame, round=1, expected=live - {row}, wait_s=spec.wait_s)
    received = accept_round(got, gate=state.gate_for(live), sensor_s=sensor_s, deadline_s=deadline_s)
    with torch.no_grad():
        messages = collaborator_messages(model, batch, row, received.messages)
    # The second round cannot leave before the depth it used arrived.
    leave2 = max(leave_s, sensor_s + received.last_used_s)
    send_round(peer, messages, round=2, leave_s=leave2, live={0, row},
               extra={"depth_outcomes": dict(received.outcomes),
                      "compute_ms": round((time.perf_counter() - start) * 1e3, 3)}, **common)
