"""frozen_running_stats (bm2cp.models.norm_stats): a side pass that leaves BatchNorm's running statistics alone.

Against plain BatchNorm: the same outputs and gradients inside the block, the running mean / variance / batch
count unchanged (also for a cumulative-average layer, momentum None, and on an error inside the block), the
momentum restored, and a layer in evaluation mode untouched.
"""

from __future__ import annotations

import copy

import pytest
import torch
from torch import nn

from bm2cp.models.norm_stats import frozen_running_stats


def _net(momentum):
    torch.manual_seed(0)
    return nn.Sequential(nn.Conv2d(3, 4, 3, padding=1), nn.BatchNorm2d(4, momentum=momentum), nn.ReLU())


@pytest.mark.parametrize("momentum", [0.1, None])
def test_same_outputs_and_gradients_no_statistic_moves(momentum):
    plain, frozen = _net(momentum).train(), _net(momentum).train()
    x = torch.randn(2, 3, 5, 6, dtype=torch.float32)
    plain(x)  # some history, so that a cumulative average has a count
    frozen(x)
    before = copy.deepcopy(frozen[1].state_dict())
    y_plain = plain(2 * x + 1)
    with frozen_running_stats(frozen):
        y_frozen = frozen(2 * x + 1)
    torch.testing.assert_close(y_frozen, y_plain, rtol=0, atol=0)
    y_plain.square().sum().backward()
    y_frozen.square().sum().backward()
    for p, q in zip(plain.parameters(), frozen.parameters()):
        torch.testing.assert_close(q.grad, p.grad, rtol=0, atol=0)
    for key, value in frozen[1].state_dict().items():
        torch.testing.assert_close(value, before[key], rtol=0, atol=0)
    assert not torch.equal(plain[1].running_mean, before["running_mean"])  # the plain pass did move them
    assert frozen[1].momentum == momentum


def test_restored_on_error_and_eval_layers_untouched():
    net = _net(0.1).train()
    before = copy.deepcopy(net[1].state_dict())
    with pytest.raises(RuntimeError, match="boom"):
        with frozen_running_stats(net):
            net(torch.randn(2, 3, 4, 4))
            raise RuntimeError("boom")
    assert net[1].momentum == 0.1
    for key, value in net[1].state_dict().items():
        torch.testing.assert_close(value, before[key], rtol=0, atol=0)
    net.eval()
    with frozen_running_stats(net):
        assert net[1].momentum == 0.1  # evaluation mode uses the running statistics and never moves them
