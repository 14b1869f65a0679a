"""What a trained When2com does with its agents: the handshake's per-agent weights on real frames.

When2com's fused ego map is ``sum_j a_j F_j`` with one scalar ``a_j`` per agent (softmax over the sample's
agents, ego included). A collaborator's warped map is zero outside its view, so wherever only the ego sees, the
fused cell is ``a_0 F_0``: the ego's own features scaled by its weight. This prints ``a_0`` (and the largest
collaborator weight) by the number of agents in the sample, over the first ``--frames`` frames of a split, in
eval mode (link pruning at the model's threshold). Compare with ``bm2cp eval RUN --max-agents 1`` (the ego
alone, ``a_0 = 1``). Run::

    python experiments/when2com_probe.py runs/when2com data.root=data/opv2v-lite --split validate --frames 120
"""

from __future__ import annotations

import argparse
import statistics
import sys
from collections import defaultdict
from pathlib import Path

import torch

from bm2cp.engine import builders
from bm2cp.errors import BM2CPError
from bm2cp.models.comm.when2com import When2comCommunication


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="a When2com run folder (config.yaml + checkpoints/)")
    ap.add_argument("overrides", nargs="*", help="KEY=VALUE config overrides, e.g. data.root=...")
    ap.add_argument("--split", default="validate")
    ap.add_argument("--frames", type=int, default=120)
    args = ap.parse_args()
    torch.set_num_threads(1)
    try:
        cfg, model, weights_file = builders.trained_model(args.run, [*args.overrides, "data.num_workers=0"])
    except BM2CPError as err:
        sys.exit(str(err))
    model.eval()
    comm = next((m for m in model.modules() if isinstance(m, When2comCommunication)), None)
    if comm is None:
        sys.exit(f"{args.run}: the model ({cfg.model.name}) has no When2com handshake")
    weights: list[torch.Tensor] = []
    comm.register_forward_hook(lambda mod, inp, out: weights.append(out.agent_weights.detach()))
    dataset = builders.build_dataset(cfg, args.split, training=False)
    collate = builders.build_collate(cfg)
    by_agents: dict[int, list[tuple[float, float]]] = defaultdict(list)
    for i in range(min(args.frames, len(dataset))):
        batch = collate([dataset[i]])
        with torch.no_grad():
            model(batch)
        w = weights.pop()
        n = int(batch.record_len[0])
        by_agents[n].append((float(w[0]), float(w[1:n].max()) if n > 1 else 0.0))
    print(f"{weights_file} on {args.split}, first {args.frames} frames (eval mode, pruning at {comm.prune_threshold})")
    print("| agents | frames | ego weight a_0: mean | min | max | largest collaborator weight: mean |")
    print("|---|---|---|---|---|---|")
    for n in sorted(by_agents):
        ego, top = [e for e, _ in by_agents[n]], [t for _, t in by_agents[n]]
        print(f"| {n} | {len(ego)} | {statistics.mean(ego):.3f} | {min(ego):.3f} | {max(ego):.3f} | "
              f"{statistics.mean(top):.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
