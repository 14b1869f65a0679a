"""Which step of an intermediate fusion loses the collaborators' evidence: the warp, or the fusion over agents?

Three ways to use the same trained weights of an intermediate-fusion model, AP on a split:
- ``fused``: as trained (each collaborator's map warped into the ego frame, fused over agents, the ego's head);
- ``warped-late``: each agent's map warped into the ego frame and decoded by the head *alone* (through the
  trained fusion with that agent only, :func:`~bm2cp.models.collaboration.fuse_alone`), the boxes of all
  agents merged by rotated NMS as late fusion merges them (a collaborator's boxes only where it holds the
  centre cell: elsewhere its warped map is zeros, which the fusion masks out);
- ``late``: each agent's own map decoded in its own frame, boxes moved to the ego frame and merged
  (``bm2cp eval RUN --fusion late``).
``late`` against ``warped-late`` is the cost of the warp (features resampled on the ego grid and decoded there
by a head that learnt in the sender's frame); ``warped-late`` against ``fused`` is the cost of fusing the agents'
maps instead of their boxes. Batch size 1, every frame of the split (or ``--frames`` spread over it); the collaborators send what the model's
communication selects (their cells outside it are zeros in the warped map). Run::

    python experiments/warped_late_probe.py runs/attention data.root=data/opv2v-lite --split validate
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

import torch

from bm2cp.engine import builders
from bm2cp.errors import BM2CPError
from bm2cp.eval.evaluator import DetectionEvaluator
from bm2cp.models.collaboration import Collaboration, FeatureFusion, LateFusion, fuse_alone
from bm2cp.models.comm.exchange import boxes_messages
from bm2cp.models.comm.receive import receive_bev
from bm2cp.models.parts import Detections, ModelOutput, sample_offsets
from bm2cp.models.select import select_head


def held_only(d: Detections, held: torch.Tensor, grid) -> Detections:
    """The boxes whose centre cell (on ``grid``, ego frame) the agent holds (``held`` (ny, nx) > 0): outside
    its view and its sent cells a warped map is zeros, which the fusion masks out and a head never sees."""
    x0, y0 = grid.pc_range[0], grid.pc_range[1]
    ix = ((d.boxes[:, 0] - x0) / grid.voxel_size[0]).floor().long().clamp(0, held.shape[1] - 1)
    iy = ((d.boxes[:, 1] - y0) / grid.voxel_size[1]).floor().long().clamp(0, held.shape[0] - 1)
    keep = held[iy, ix] > 0
    return Detections(boxes=d.boxes[keep], scores=d.scores[keep])


class WarpedLate(Collaboration):
    """``base``'s communication; the ego decodes each received map alone and merges the boxes (docstring)."""

    name = "warped_late"

    def __init__(self, base: FeatureFusion) -> None:
        self.base = base

    def parts(self):
        return self.base.parts()

    def transmit(self, detector, batch, *, received_depth=None):
        return self.base.transmit(detector, batch, received_depth=received_depth)

    def receive(self, detector, batch, sent, messages) -> ModelOutput:
        bev = [[m for m in msgs if m.kind == "bev"] for msgs in messages]
        maps, mask = receive_bev(sent.features, replace(sent.comm, messages=bev), batch.record_len)
        alone = fuse_alone(self.base.fusion, maps, is_infrastructure=batch.is_infrastructure)
        grid = sent.features.grid
        agent_head = detector.head(alone, grid)
        egos = set(sample_offsets(batch.record_len))
        valid = sent.features.valid.tolist()
        others = [i for i in range(len(valid)) if i not in egos and valid[i]]
        dets = [None] * len(valid)
        for i, d in zip(others, detector.head.decode(select_head(agent_head, others)) if others else []):
            dets[i] = held_only(d, mask[i, 0], grid)
        identity = torch.eye(4, dtype=batch.to_ego.dtype).expand(len(valid), 4, 4)  # boxes already in the ego frame
        return ModelOutput(head=None, agent_head=agent_head, messages=boxes_messages(dets, batch.record_len, identity))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="a run folder (config.yaml + checkpoints/) of an intermediate-fusion model")
    ap.add_argument("overrides", nargs="*", help="KEY=VALUE config overrides, e.g. data.root=...")
    ap.add_argument("--split", default="validate")
    ap.add_argument("--frames", type=int, default=0, help="frames spread evenly over the split (0: all)")
    args = ap.parse_args()
    torch.set_num_threads(1)
    try:
        cfg, model, weights_file = builders.trained_model(args.run, [*args.overrides, "data.num_workers=0"])
        dataset = builders.build_dataset(cfg, args.split, training=False, modalities=builders.model_modalities(model))
    except BM2CPError as err:
        sys.exit(str(err))
    base = model.collaboration
    if not isinstance(base, FeatureFusion) or model.has_ego_backbone:
        sys.exit(f"{args.run}: the model ({cfg.model.name}) does not fuse backbone features")
    model.eval()
    strategies = {"fused": base, "warped-late": WarpedLate(base), "late": LateFusion(alone=base.fusion)}
    evaluators = {k: DetectionEvaluator(iou_thresholds=tuple(cfg.eval.iou_thresholds), global_sort=cfg.eval.global_sort)
                  for k in strategies}
    collate = builders.build_collate(cfg)
    n = len(dataset) if args.frames <= 0 else min(args.frames, len(dataset))
    frames = sorted({round(k * (len(dataset) - 1) / max(n - 1, 1)) for k in range(n)})
    for i in frames:
        batch = collate([dataset[i]])
        for name, strategy in strategies.items():
            model.set_collaboration(strategy)
            with torch.no_grad():
                (d,) = model.postprocess(model(batch), batch)
            evaluators[name].process(d.boxes, d.scores, batch.gt_boxes[0])
    model.set_collaboration(base)
    print(f"{weights_file} on {args.split}, {len(frames)} frames")
    ious = [f"{t:g}" for t in cfg.eval.iou_thresholds]
    print("| strategy | " + " | ".join(f"AP@{t}" for t in ious) + " |\n" + "|---" * (len(ious) + 1) + "|")
    for name, ev in evaluators.items():
        r = ev.evaluate()
        print(f"| {name} | " + " | ".join(f"{100 * r.ap[float(t)]:.2f}" for t in ious) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
