"""The fusions' dropout: torch's distribution (keep rate, scale, gradient), identity in eval mode, seeded."""

from __future__ import annotations

import pytest
import torch

from bm2cp.models.fusion.dropout import Dropout


def test_training_keeps_one_minus_p_and_scales_the_rest():
    torch.manual_seed(0)
    x = torch.rand(400_000) + 0.5  # no zeros of its own
    y = Dropout(p=0.3).train()(x)
    kept = y != 0
    assert abs(kept.double().mean().item() - 0.7) < 0.003  # binomial sd 0.0007
    assert torch.allclose(y[kept], x[kept] / 0.7)
    assert abs(y.double().mean().item() - x.double().mean().item()) < 0.01  # unbiased


def test_gradient_is_the_scaled_mask():
    torch.manual_seed(1)
    x = torch.randn(1000, 8, requires_grad=True)
    y = Dropout(p=0.5).train()(x)
    y.sum().backward()
    expected = (y != 0).float() * 2.0
    assert torch.equal(x.grad, expected)


def test_eval_mode_and_zero_probability_are_the_identity():
    x = torch.randn(5, 7)
    assert Dropout(p=0.3).eval()(x) is x
    assert Dropout(p=0.0).train()(x) is x


def test_seeded_masks_repeat():
    x = torch.ones(2000)
    torch.manual_seed(3)
    a = Dropout(p=0.2).train()(x)
    torch.manual_seed(3)
    b = Dropout(p=0.2).train()(x)
    assert torch.equal(a, b)


@pytest.mark.parametrize("p", [-0.1, 1.0])
def test_probability_outside_range_is_refused(p):
    with pytest.raises(ValueError, match="dropout probability"):
        Dropout(p=p)
