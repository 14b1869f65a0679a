"""Side passes through normalisation layers that must not move their running statistics.

A BatchNorm layer in training mode normalises with the batch's statistics and folds them into its running
statistics, which evaluation then normalises with. When a module is run twice in one training step on inputs
of different distributions (the multi-scale sender decodes its own raw levels to score them, the receiver
decodes the fused levels the head reads, :mod:`bm2cp.models.multiscale`), the running statistics average the
two, and at evaluation the detection path is normalised with a mix it never had: measured on BM2CP's
multi-scale model, re-estimating the deblocks' statistics from the detection path alone moved AP@0.7 on
validation by several points (``experiments/bn_recalibration_probe.py``). :func:`frozen_running_stats` marks the
side pass: inside it, every BatchNorm layer of the module still normalises as its mode says (batch statistics
in training, running ones at evaluation) and gradients flow as before, but no running statistic changes.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

from torch import nn


@contextmanager
def frozen_running_stats(module: nn.Module) -> Iterator[None]:
    """Within the block, the BatchNorm layers of ``module`` leave their running statistics (mean, variance and
    the batch count) as they are; their outputs and gradients are unchanged. Restored on exit, also on error.

    Mechanism: momentum 0 (``running = (1 - 0) * running + 0 * batch``), and the batch counter put back, so that a
    layer with ``momentum=None`` (cumulative average) is frozen too.
    """
    layers = [m for m in module.modules() if isinstance(m, nn.modules.batchnorm._BatchNorm) and m.training]
    saved = [(m.momentum, None if m.num_batches_tracked is None else m.num_batches_tracked.clone()) for m in layers]
    for m in layers:
        m.momentum = 0.0
    try:
        yield
    finally:
        for m, (momentum, count) in zip(layers, saved):
            m.momentum = momentum
            if count is not None:
                m.num_batches_tracked.copy_(count)
