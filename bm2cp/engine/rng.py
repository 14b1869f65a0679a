"""Seeding and capture/restore of every random number generator a training step can draw from.

Python's ``random``, NumPy's legacy global generator and torch's CPU (and, when used, CUDA) generators are
captured as fixed-shape tensors, so that they can be written with safetensors and gathered over ranks with
plain collectives. Data order and augmentation do not depend on these states (see
:mod:`bm2cp.engine.sampling`); they matter for randomness inside the model (dropout, random top-K selection).
"""

from __future__ import annotations

import random

import numpy as np
import torch

from bm2cp.engine.distributed import all_gather_tensors


def seed_everything(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed % 2**32)
    torch.manual_seed(seed)


def capture_rng(device: torch.device) -> dict[str, torch.Tensor]:
    """This process's generator states as tensors (same keys and shapes on every rank)."""
    py_version, py_state, py_gauss = random.getstate()
    _, np_keys, np_pos, np_has_gauss, np_gauss = np.random.get_state(legacy=True)
    out = {
        "python_state": torch.tensor(py_state, dtype=torch.int64),
        "python_extra": torch.tensor([py_version, py_gauss is not None, py_gauss or 0.0], dtype=torch.float64),
        "numpy_keys": torch.from_numpy(np_keys.astype(np.int64)),
        "numpy_extra": torch.tensor([np_pos, np_has_gauss, np_gauss], dtype=torch.float64),
        "torch_cpu": torch.get_rng_state(),
    }
    if device.type == "cuda":
        out["torch_cuda"] = torch.cuda.get_rng_state(device)
    return out


def restore_rng(states: dict[str, torch.Tensor], device: torch.device) -> None:
    extra = states["python_extra"].tolist()
    gauss = extra[2] if extra[1] else None
    random.setstate((int(extra[0]), tuple(int(v) for v in states["python_state"].tolist()), gauss))
    np_extra = states["numpy_extra"].tolist()
    np.random.set_state(("MT19937", states["numpy_keys"].numpy().astype(np.uint32), int(np_extra[0]),
                         int(np_extra[1]), float(np_extra[2])))
    torch.set_rng_state(states["torch_cpu"].to(torch.uint8))
    if device.type == "cuda" and "torch_cuda" in states:
        torch.cuda.set_rng_state(states["torch_cuda"].to(torch.uint8), device)


def gather_rng(device: torch.device) -> dict[int, dict[str, torch.Tensor]]:
    """Every rank's generator states, keyed by rank (collective: call it on all ranks)."""
    mine = capture_rng(device)
    comm_device = device if device.type == "cuda" else torch.device("cpu")
    out: dict[int, dict[str, torch.Tensor]] = {}
    for name in sorted(mine):
        value = mine[name]
        # Bytes travel as int64 so that every backend can carry them; shapes are restored afterwards.
        parts = all_gather_tensors(value.reshape(-1).to(torch.float64 if value.is_floating_point()
                                                        else torch.int64).to(comm_device))
        for rank, part in enumerate(parts):
            out.setdefault(rank, {})[name] = part.cpu().to(value.dtype).reshape(value.shape)
    return out
