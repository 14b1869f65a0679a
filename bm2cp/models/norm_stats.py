"""Side passes through normalisation layers: normalised by the running statistics, in training as at evaluation.

A BatchNorm layer in training mode normalises with the batch's statistics and folds them into its running
statistics, which evaluation then normalises with. A module that is run twice in one training step on inputs
of different distributions (the multi-scale sender decodes its own raw levels to score them, the receiver
decodes the fused levels the head reads, :mod:`bm2cp.models.multiscale`) meets two problems:

- tracked on both, the running statistics average the two distributions, and at evaluation the detection path
  is normalised with a mix it never had in training;
- left to batch statistics in training but running ones at evaluation, the side pass's output at evaluation is
  not what its consumer was trained on (BM2CP's importance head lost its calibration that way).

:func:`evaluation_statistics` marks the side pass: inside it every BatchNorm layer of the module normalises with
its running statistics (those of the main pass) and does not update them, in training as at evaluation, so the
side pass computes in training exactly what it computes at evaluation. Gradients still flow through it to the
layers' weights. ``experiments/bn_recalibration_probe.py`` and ``experiments/comm_cells.py`` measure both effects
on a trained model.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

from torch import nn


@contextmanager
def evaluation_statistics(module: nn.Module) -> Iterator[None]:
    """Within the block, the BatchNorm layers of ``module`` run in evaluation mode: normalised by their running
    statistics, which stay as they are. Their modes are restored on exit, also on error; other layers keep
    theirs."""
    layers = [m for m in module.modules() if isinstance(m, nn.modules.batchnorm._BatchNorm) and m.training]
    for m in layers:
        m.eval()
    try:
        yield
    finally:
        for m in layers:
            m.train()
