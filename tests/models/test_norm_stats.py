"""evaluation_statistics (bm2cp.models.norm_stats): a side pass normalised by the running statistics, in
training as at evaluation, that leaves them alone.

Against a float64 reference of BatchNorm with running statistics: the same outputs inside the block in training
mode, gradients to the weights, the running mean / variance / batch count unchanged, the modes restored (also
on an error inside the block), other layers' modes untouched, a layer already in evaluation mode left so.
"""

from __future__ import annotations

import copy

import pytest
import torch
from torch import nn

from bm2cp.models.norm_stats import evaluation_statistics


def _net():
    torch.manual_seed(0)
    net = nn.Sequential(nn.Conv2d(3, 4, 3, padding=1), nn.BatchNorm2d(4, eps=1e-3), nn.ReLU(), nn.Dropout(0.5))
    with torch.no_grad():  # running statistics away from their initial 0 / 1
        net[1].running_mean.copy_(torch.tensor([0.3, -0.2, 0.1, 0.0]))
        net[1].running_var.copy_(torch.tensor([2.0, 0.5, 1.5, 0.8]))
        net[1].weight.copy_(torch.tensor([1.2, 0.7, -0.5, 1.0]))
        net[1].bias.copy_(torch.tensor([0.1, 0.0, -0.3, 0.2]))
    return net.train()


def _reference(net, x):
    """float64: conv, then BatchNorm with the running statistics, ReLU (dropout left out: eval-mode values)."""
    conv, bn = net[0], net[1]
    y = nn.functional.conv2d(x.double(), conv.weight.double(), conv.bias.double(), padding=1)
    shape = (1, -1, 1, 1)
    y = (y - bn.running_mean.double().view(shape)) / torch.sqrt(bn.running_var.double().view(shape) + bn.eps)
    return torch.relu(y * bn.weight.double().view(shape) + bn.bias.double().view(shape))


def test_running_statistics_in_training_unchanged_with_gradients():
    net = _net()
    x = torch.randn(2, 3, 5, 6)
    before = copy.deepcopy(net[1].state_dict())
    with evaluation_statistics(net):
        assert not net[1].training and net[3].training  # BatchNorm only
        y = net[:3](x)
    torch.testing.assert_close(y.double(), _reference(net, x), rtol=1e-5, atol=1e-5)
    for key, value in net[1].state_dict().items():
        torch.testing.assert_close(value, before[key], rtol=0, atol=0)
    y.square().sum().backward()
    assert float(net[0].weight.grad.abs().sum()) > 0 and float(net[1].weight.grad.abs().sum()) > 0
    assert net[1].training and net[3].training
    net[:3](x)  # outside the block: batch statistics again, and they move the running ones
    assert not torch.equal(net[1].running_mean, before["running_mean"])


def test_restored_on_error_and_eval_layers_left_in_eval():
    net = _net()
    with pytest.raises(RuntimeError, match="boom"):
        with evaluation_statistics(net):
            raise RuntimeError("boom")
    assert net[1].training
    net.eval()
    with evaluation_statistics(net):
        assert not net[1].training
    assert not net[1].training
