"""experiments/fusion_probe.py and warped_late_probe.py: box cells, who sees a box, the warped-late strategy."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import numpy as np

_spec = importlib.util.spec_from_file_location(
    "fusion_probe", Path(__file__).resolve().parents[1] / "experiments" / "fusion_probe.py")
probe = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(probe)


def test_box_cells_are_the_cells_whose_centre_is_in_the_box() -> None:
    # 8 x 8 cells of 1 m over [-4, 4]^2: centres at -3.5 ... 3.5; a 2 x 2 m box centred at (0.5, 0.5) holds
    # the centres -0.5, 0.5, 1.5 on both axes (its edges included): rows and columns 3-5.
    box = np.array([[0.5, 0.5, 0.0, 2.0, 2.0, 2.0, 0.0]])
    (cells,) = probe.box_cells(box, (-4, -4, -3, 4, 4, 1), 8, 8)
    assert sorted(cells.tolist()) == [iy * 8 + ix for iy in (3, 4, 5) for ix in (3, 4, 5)]
    # Rotated by 90 degrees, a 4 x 1 m box lies along y: one column, four rows.
    (cells,) = probe.box_cells(np.array([[0.5, 0.0, 0.0, 3.9, 0.9, 2.0, np.pi / 2]]), (-4, -4, -3, 4, 4, 1), 8, 8)
    assert sorted(cells.tolist()) == [iy * 8 + 4 for iy in (2, 3, 4, 5)]


def test_seen_by_moves_collaborator_points_with_the_clean_pose() -> None:
    gt = np.array([[10.0, 0.0, 0.0, 4.0, 2.0, 2.0, 0.0]])
    in_box = np.tile([[10.0, 0.0, 0.0, 1.0]], (6, 1))
    shift = np.eye(4)
    shift[0, 3] = 10.0  # the collaborator stands 10 m ahead: its points at its origin are the box's
    sample = SimpleNamespace(gt_boxes=gt, to_ego_clean=[np.eye(4), shift, np.eye(4)], agents=[
        SimpleNamespace(points=in_box[:4]),                # the ego: 4 points, fewer than 5
        SimpleNamespace(points=in_box - [10.0, 0, 0, 0]),  # 6 points once moved to the ego frame
        SimpleNamespace(points=None)])
    assert probe.seen_by(sample, min_points=5).tolist() == [[False], [True], [False]]


def test_warped_late_equals_late_when_every_collaborator_stands_at_the_ego() -> None:
    """experiments/warped_late_probe.py: with identity poses the warp moves nothing, so decoding each warped map
    alone gives late fusion's boxes."""
    import sys

    import torch

    sys.path.insert(0, str(Path(__file__).resolve().parent / "models"))
    from models_synth import TINY, make_batch, make_sample

    from bm2cp.models.collaboration import LateFusion
    from bm2cp.models.zoo import build_model

    spec = importlib.util.spec_from_file_location(
        "warped_late_probe", Path(__file__).resolve().parents[1] / "experiments" / "warped_late_probe.py")
    warped = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(warped)
    torch.manual_seed(0)
    model = build_model("attention", dict(TINY)).eval()
    model.head.score_threshold = 0.0  # an untrained head: keep its boxes, so that there are some to compare
    batch = make_batch([make_sample(np.random.default_rng(0), num_agents=3, num_boxes=3)])
    batch.to_ego[:] = torch.eye(4)
    base = model.collaboration
    got = {}
    for name, strategy in (("warped", warped.WarpedLate(base)), ("late", LateFusion(alone=base.fusion))):
        model.set_collaboration(strategy)
        with torch.no_grad():
            (got[name],) = model.postprocess(model(batch), batch)
    assert len(got["late"].scores) > 0
    torch.testing.assert_close(got["warped"].boxes, got["late"].boxes, rtol=1e-4, atol=1e-4)
    torch.testing.assert_close(got["warped"].scores, got["late"].scores, rtol=1e-4, atol=1e-4)
