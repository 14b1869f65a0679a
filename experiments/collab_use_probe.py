"""Does a collaborative fusion use a collaborator, and only where the collaborator sees? Lite models, seeded.

On one seeded synthetic frame (tests/models/models_synth.py, lite range, 3 agents) and a fresh seeded model of
each method, collaborator 1's backbone map (its own frame) is changed in two ways and the fused ego map (the
collaborative fusion's output) compared with the unchanged one:
- ``zeroed``: the whole map set to zero. Printed: mean |change| per channel on the ego cells inside the
  collaborator's received view and on those outside it (beside the mean |fused map|), and the share of outside
  cells that do not change.
- ``outside``: +5 on the map's cells that fall outside the ego's range after the warp. Printed: max |change|
  (0 means nothing the ego does not receive can reach the fused map).
Run::

    OMP_NUM_THREADS=1 .venv/bin/python experiments/collab_use_probe.py [methods ...]   # default v2vnet cobevt attention
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "models"))

from models_synth import make_batch, make_sample  # noqa: E402

from bm2cp.models.fusion.warp import warp_bev  # noqa: E402
from bm2cp.models.zoo import build_model  # noqa: E402


def fused(model, batch, edit=None) -> tuple[torch.Tensor, torch.Tensor]:
    """Fused (B, C, H, W) map and the fusion's input mask, with ``edit(bev)`` applied to the backbone maps."""
    seen: dict[str, torch.Tensor] = {}
    hooks = [model.fusion.register_forward_hook(lambda m, args, out: seen.update(out=out, mask=args[1]))]
    if edit is not None:
        def change(mod, args, out):
            out.bev = edit(out.bev.clone())
            return out
        hooks.append(model.backbone.register_forward_hook(change))
    try:
        with torch.no_grad():
            model(batch)
    finally:
        for h in hooks:
            h.remove()
    return seen["out"], seen["mask"]


def main(methods: list[str]) -> None:
    torch.set_num_threads(1)
    rng = np.random.default_rng(0)
    batch = make_batch([make_sample(rng, num_agents=3, num_boxes=8, extent=(45.0, 22.0))])
    for name in methods:
        torch.manual_seed(0)
        model = build_model(name, {"scale": "lite"}).eval()
        grid = model.head.grid
        base, mask = fused(model, batch)
        view = mask[1, 0] > 0  # collaborator 1's received cells in the ego frame

        def zero(bev):
            bev[1] = 0
            return bev

        change = (fused(model, batch, zero)[0] - base)[0].abs().mean(dim=0)
        ones = torch.ones(1, 1, grid.ny, grid.nx)
        inv = torch.linalg.inv(batch.to_ego[1:2].double()).float()
        lands = warp_bev(ones, inv, grid, mode="nearest")  # 1 on its cells that land inside the ego map
        # Grown by one cell: the bilinear warp also reads the neighbours of a landing cell.
        lands = torch.nn.functional.max_pool2d(lands, 3, stride=1, padding=1)[0, 0] > 0

        def bump(bev):
            bev[1][:, ~lands] += 5.0
            return bev

        outside = (fused(model, batch, bump)[0] - base).abs().max().item()
        scale = base[0].abs().mean().item()
        print(f"{name:10s} mean |fused| {scale:.4f}, view {int(view.sum())}/{view.numel()} cells | zeroed: mean |change| in view "
              f"{change[view].mean():.4f}, out of view {change[~view].mean():.4f} "
              f"({(change[~view] == 0).float().mean():.1%} unchanged) | outside-range bump: max |change| {outside:.2e}")


if __name__ == "__main__":
    main(sys.argv[1:] or ["v2vnet", "cobevt", "attention"])
