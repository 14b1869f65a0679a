"""The optimised V2X-ViT HMSA against the implementation it replaces (kept in
``benchmarks/reference_impl.py``): same outputs and the same gradients of the inputs and of every parameter."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest
import torch

from bm2cp.models.fusion.v2xvit import HeteroAgentAttention, V2XViTFusion
from bm2cp.models.parts import AgentContext

_SPEC = importlib.util.spec_from_file_location(
    "reference_impl", Path(__file__).resolve().parents[2] / "benchmarks" / "reference_impl.py")
reference = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(reference)

TOL = dict(atol=1e-5, rtol=1e-5)


def _run(module: torch.nn.Module, inputs: list[torch.Tensor], call) -> tuple[torch.Tensor, list[torch.Tensor]]:
    """Output of ``call()`` and the gradients of ``inputs`` and of the module's parameters for a fixed probe."""
    for t in inputs + list(module.parameters()):
        t.grad = None
    out = call()
    probe = torch.linspace(-1.0, 1.0, out.numel(), dtype=out.dtype).view(out.shape)
    (out * probe).sum().backward()
    # A parameter of a type absent from the inputs gets no gradient: the same None in both versions.
    return out.detach(), [None if t.grad is None else t.grad.clone() for t in inputs + list(module.parameters())]


def _assert_same(new, old) -> None:
    torch.testing.assert_close(new[0], old[0], **TOL)
    assert len(new[1]) == len(old[1])
    for g_new, g_old in zip(new[1], old[1]):
        assert (g_new is None) == (g_old is None)
        if g_new is not None:
            torch.testing.assert_close(g_new, g_old, **TOL)


#: (B, L) node types: one type; mixed with one type per slot (DAIR's vehicle + RSU); mixed within a slot.
TYPES = {"one": [[0, 0, 0], [0, 0, 0]], "per_slot": [[0, 1, 0], [0, 1, 0]], "mixed": [[0, 1, 1], [1, 0, 0]],
         "all_rsu": [[1, 1, 1], [1, 1, 1]]}


@pytest.mark.parametrize("kind", sorted(TYPES))
def test_hmsa_equals_reference(kind):
    torch.manual_seed(0)
    att = HeteroAgentAttention(channels=12, heads=2, dim_head=4, dropout=0.0)
    g = torch.Generator().manual_seed(2)
    x = torch.randn(2, 3, 5, 6, 12, generator=g).requires_grad_()
    keep = torch.rand(2, 3, 5, 6, generator=g) > 0.3
    keep[:, 0] = True
    types = torch.tensor(TYPES[kind])
    new = _run(att, [x], lambda: att(x, keep, types))
    with reference.reference_code():
        old = _run(att, [x], lambda: att(x, keep, types))
    _assert_same(new, old)


def test_v2xvit_fusion_equals_reference_with_padded_slots():
    torch.manual_seed(0)
    fusion = V2XViTFusion(channels=12, depth=2, heads=2, dim_head=4, windows=(2, 4), window_heads=(2, 1),
                          window_dim_heads=(4, 8), dropout=0.0)
    g = torch.Generator().manual_seed(3)
    rl = torch.tensor([3, 1, 2])  # padded slots in the second and third samples
    features = torch.randn(6, 12, 6, 10, generator=g).requires_grad_()
    mask = (torch.rand(6, 1, 6, 10, generator=g) > 0.3).float()
    ctx = AgentContext(is_infrastructure=torch.tensor([False, True, False, False, False, True]),
                       time_delay=torch.tensor([0.0, 2.0, 1.0, 0.0, 0.0, 3.0]))
    new = _run(fusion, [features], lambda: fusion(features, mask, rl, context=ctx))
    with reference.reference_code():
        old = _run(fusion, [features], lambda: fusion(features, mask, rl, context=ctx))
    _assert_same(new, old)
