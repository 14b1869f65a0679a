"""experiments/comm_cells.py's ranking AUC against a brute-force pair count."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import torch

_SPEC = importlib.util.spec_from_file_location(
    "comm_cells", Path(__file__).resolve().parents[1] / "experiments" / "comm_cells.py")
comm_cells = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(comm_cells)


def test_histogram_auc_is_the_pairwise_win_rate_with_ties_half():
    g = torch.Generator().manual_seed(0)
    pos = torch.randint(0, 12, (40,), generator=g)
    neg = torch.randint(0, 9, (55,), generator=g)
    ref = sum(1.0 if p > n else 0.5 if p == n else 0.0 for p in pos.tolist() for n in neg.tolist())
    ref /= len(pos) * len(neg)
    got = comm_cells.histogram_auc(torch.bincount(pos, minlength=12), torch.bincount(neg, minlength=12))
    assert abs(got - ref) < 1e-12
    assert comm_cells.histogram_auc(torch.tensor([0.0, 0.0, 3.0]), torch.tensor([2.0, 0.0, 0.0])) == 1.0
    assert math.isnan(comm_cells.histogram_auc(torch.zeros(3), torch.ones(3)))
