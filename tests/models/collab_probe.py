"""Probes of a collaborative detector as a whole (used by the baselines' tests): ``fused_change`` for the fusion's
warp, ``ap50``, ``overfit`` and ``assert_learns`` for the overfit tests (AP@0.5 on a batch; Adam steps on that same
batch), ``assert_dense_messages`` for what a dense method sends.

``fused_change`` perturbs one collaborator's backbone map (its own frame) at one cell and returns how the fused
ego map (the collaborative fusion's output) changes: a model that uses the collaborator, with the warp into
the ego frame right, changes around the ego cell the perturbed cell maps to. The collaborator sits at a 90
degree yaw and a whole-cell shift from the ego, so its cell centres land on ego cell centres (the warp is exact).
"""

from __future__ import annotations

import math

import torch

from bm2cp.data.sample import Batch
from bm2cp.eval.evaluator import DetectionEvaluator
from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.models.parts import BEVGridSpec

#: Collaborator pose in the ego frame: 90 degrees yaw, shifted by (5, 2) cells of 0.8 m.
YAW, SHIFT = math.pi / 2, (4.0, 1.6)


def collaborator_pose() -> torch.Tensor:
    """(4, 4) collaborator -> ego transform."""
    return torch.tensor(pose_from_xyz_yaw(SHIFT[0], SHIFT[1], 0.0, YAW), dtype=torch.float32)


def cell_of(grid: BEVGridSpec, x: float, y: float) -> tuple[int, int]:
    """(iy, ix) of the cell holding (x, y); None-safe callers check the range."""
    return int((y - grid.pc_range[1]) // grid.voxel_size[1]), int((x - grid.pc_range[0]) // grid.voxel_size[0])


def ego_cell_of_collaborator_cell(grid: BEVGridSpec, iy: int, ix: int) -> tuple[int, int]:
    """Ego cell of the collaborator's cell (iy, ix) under :func:`collaborator_pose`."""
    x = grid.pc_range[0] + (ix + 0.5) * grid.voxel_size[0]
    y = grid.pc_range[1] + (iy + 0.5) * grid.voxel_size[1]
    c, s = math.cos(YAW), math.sin(YAW)
    return cell_of(grid, c * x - s * y + SHIFT[0], s * x + c * y + SHIFT[1])


def ap50(model, batch: Batch) -> float:
    """AP@0.5 of ``model``'s detections (eval mode, no gradients) on ``batch``; leaves the model in train mode."""
    model.eval()
    with torch.no_grad():
        dets = model.postprocess(model(batch), batch)
    ev = DetectionEvaluator(iou_thresholds=(0.5,))
    for d, gt in zip(dets, batch.gt_boxes):
        ev.process(d.boxes.numpy(), d.scores.numpy(), gt.numpy())
    model.train()
    return ev.evaluate().ap[0.5]


def overfit(model, batch: Batch, *, steps: int, lr: float) -> tuple[dict[str, float], dict[str, float]]:
    """Train ``model`` on ``batch`` for ``steps`` Adam steps at ``lr``; returns the loss terms of the first and of
    the last step (each measured before its update)."""
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    first = None
    for _ in range(steps):
        loss = model.loss(model(batch), batch)
        first = first if first is not None else loss.terms
        opt.zero_grad()
        loss.total.backward()
        opt.step()
    return first, loss.terms


def assert_learns(model, batch: Batch, *, steps: int, lr: float = 5e-3) -> tuple[dict[str, float], dict[str, float]]:
    """The overfit tests' check: the untrained ``model`` detects nothing on ``batch`` (AP@0.5 0), ``steps`` Adam
    steps cut its loss tenfold and lift AP@0.5 above 0.75. Returns ``overfit``'s first and last loss terms."""
    assert ap50(model, batch) == 0.0
    first, last = overfit(model, batch, steps=steps, lr=lr)
    assert last["total"] < 0.1 * first["total"]
    assert ap50(model, batch) > 0.75
    return first, last


def assert_dense_messages(model, out, *, agents: int) -> None:
    """``agents_batch``'s messages: every collaborator of the first sample sends one whole backbone map to the
    ego, the ego-only second sample sends nothing."""
    assert [m.sender for m in out.messages[0]] == list(range(1, agents)) and out.messages[1] == []
    c, (ny, nx) = model.backbone.out_channels, model.head.grid.shape
    assert all(m.num_elements == c * ny * nx for m in out.messages[0])


def fused_change(model, batch: Batch, *, row: int, cell: tuple[int, int], value: float = 5.0) -> torch.Tensor:
    """(B, ny, nx) sum over channels of |fused map with agent ``row``'s backbone map raised by ``value`` at
    ``cell`` (its own frame) - fused map without|."""
    fused: list[torch.Tensor] = []
    hook_f = model.fusion.register_forward_hook(lambda mod, args, out: fused.append(out))

    def bump(mod, args, out):
        out.bev = out.bev.clone()
        out.bev[row, :, cell[0], cell[1]] += value
        return out

    model.eval()
    with torch.no_grad():
        model(batch)
        hook_b = model.backbone.register_forward_hook(bump)
        try:
            model(batch)
        finally:
            hook_b.remove()
    hook_f.remove()
    return (fused[1] - fused[0]).abs().sum(dim=1)
