"""Probe of :class:`~bm2cp.models.fusion.attention.CellAttention` inside the lite ``attention`` model.

On a seeded synthetic batch (tests/models/models_synth.py scenes on the lite grid, 3 agents per sample) it
prints, for a fresh seeded model and for the packaged weights (bm2cp/pretrained/lite-attention.safetensors):
gradient norms of the q / k / v / out projections after one backward of the detection loss, the spread of the
attention logits, how many agents hold data per cell, and the mean attention weight on collaborators against
the uniform weight. Run::

    OMP_NUM_THREADS=1 .venv/bin/python experiments/attention_probe.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "models"))

from models_synth import make_batch, make_sample  # noqa: E402

from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata  # noqa: E402
from bm2cp.engine.experiment import experiment_from_yaml  # noqa: E402
from bm2cp.models.zoo import build_model  # noqa: E402

WEIGHTS = ROOT / "bm2cp" / "pretrained" / "lite-attention.safetensors"


def probe(model: torch.nn.Module, batch, label: str) -> None:
    att = model.fusion.attention
    seen: dict[str, torch.Tensor] = {}

    def hook(module, args, out):
        x, mask = args
        seen["x"], seen["mask"] = x.detach(), mask.detach()

    h = att.register_forward_hook(hook)
    model.train()
    model.zero_grad()
    out = model(batch)
    model.loss(out, batch).total.backward()
    h.remove()
    norms = {n: float(getattr(att, n).weight.grad.norm()) for n in ("q", "k", "v", "out")}
    with torch.no_grad():
        model.eval()
        logits, weights = att.scores(seen["x"], seen["mask"])
    m = seen["mask"][:, :, 0] > 0  # (B, A, H, W)
    holders = m.sum(1).float()
    multi = holders > 1
    w_collab = weights[:, 1:].sum(1)  # (B, heads, H, W): weight on all collaborators
    uniform = 1.0 - 1.0 / holders
    finite = torch.isfinite(logits)
    print(f"[{label}] grad norm q {norms['q']:.2e} k {norms['k']:.2e} v {norms['v']:.2e} out {norms['out']:.2e}")
    spread = (logits.masked_fill(~finite, 0).amax(1) - logits.masked_fill(~finite, 0).amin(1)).mean()
    print(f"[{label}] cells with >1 holder: {float(multi.float().mean()):.3f}; "
          f"logits std {float(logits[finite].std()):.3f}; max - min over agents {float(spread):.3f}")
    wc = w_collab.permute(0, 2, 3, 1)[multi]
    un = uniform[multi][:, None].expand_as(wc)
    print(f"[{label}] weight on collaborators at multi-holder cells: mean {float(wc.mean()):.3f} vs uniform "
          f"{float(un.mean()):.3f}; mean |w - uniform| {float((wc - un).abs().mean()):.3f}")
    x = seen["x"]
    print(f"[{label}] input feature scale: mean {float(x.mean()):.3f} std {float(x.std()):.3f} "
          f"cell norm p50 {float(x.norm(dim=2).median()):.3f}")


def main() -> int:
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=3, num_boxes=6), make_sample(rng, num_agents=3, num_boxes=6)])
    torch.manual_seed(0)
    probe(build_model("attention", {"scale": "lite"}), batch, "fresh seed 0")
    meta = read_model_metadata(WEIGHTS)
    cfg = experiment_from_yaml(meta["config"], str(WEIGHTS))
    model = build_model(cfg.model.name, cfg.model.params)
    load_model_weights(model, WEIGHTS, model_name=cfg.model.name)
    probe(model, batch, "packaged")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
