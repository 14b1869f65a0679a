"""Fixtures of the model tests (scene helpers live in models_synth.py)."""

from __future__ import annotations

import numpy as np
import pytest

from bm2cp.data.sample import Batch
from models_synth import make_batch, make_sample


@pytest.fixture
def tiny_batch() -> Batch:
    """2 samples: 3 agents (the third has an empty cloud) with 3 cars, and 1 agent with no GT."""
    rng = np.random.default_rng(0)
    s0 = make_sample(rng, num_agents=3, num_boxes=3, empty_agents=(2,))
    s1 = make_sample(rng, num_agents=1, num_boxes=0)
    return make_batch([s0, s1])


@pytest.fixture(autouse=True)
def one_thread():
    """Run every model test with one intra-op thread (restored after): on the shared 2-core machine, two OpenMP threads
    stall at every barrier while other processes hold a core, which makes small-tensor training 3-10x slower."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)
