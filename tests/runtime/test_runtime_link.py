"""The emulated link: rate, latency, jitter and loss statistics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bm2cp.errors import ConfigError
from bm2cp.runtime.link import Link


def test_rate_serialises_frames_fifo() -> None:
    link = Link(rate_bps=8e6, burst_bytes=0, latency_s=0.01)  # 1 MB/s
    a = link.send(100_000, at_s=0.0)
    b = link.send(100_000, at_s=0.0)  # queued behind a
    assert a.arrival_s == pytest.approx(0.1 + 0.01)
    assert b.departed_s == pytest.approx(0.2) and b.arrival_s == pytest.approx(0.21)
    c = link.send(1_000, at_s=1.0)  # idle link
    assert c.departed_s == pytest.approx(1.001)


def test_burst_lets_a_small_frame_leave_at_once() -> None:
    link = Link(rate_bps=8e6, burst_bytes=1500)
    assert link.send(1000, at_s=0.0).departed_s == 0.0
    assert link.send(1000, at_s=10.0).departed_s == 10.0


def test_unlimited_lossless_link_delivers_after_latency_and_jitter() -> None:
    link = Link(latency_s=0.02, jitter_s=0.01, seed=3)
    delays = np.array([link.send(10_000, at_s=float(t)).arrival_s - t for t in range(2000)])
    assert delays.min() >= 0.02 and delays.max() <= 0.03
    assert delays.mean() == pytest.approx(0.025, abs=0.0005)


@pytest.mark.parametrize("loss,mtu,size", [(0.1, None, 50_000), (0.01, 1500, 15_000)])
def test_loss_rate_matches_its_model(loss: float, mtu, size: int) -> None:
    link = Link(loss=loss, mtu=mtu, seed=1)
    n = 20_000
    lost = sum(link.send(size, at_s=float(i)).arrival_s is None for i in range(n))
    expected = 1 - (1 - loss) ** (1 if mtu is None else math.ceil(size / mtu))
    assert lost / n == pytest.approx(expected, abs=4 * math.sqrt(expected * (1 - expected) / n))


@pytest.mark.parametrize("kw", [{"rate_bps": 0}, {"loss": 1.0}, {"latency_s": -1}, {"jitter_s": math.nan}])
def test_invalid_link_settings_are_config_errors(kw) -> None:
    with pytest.raises(ConfigError):
        Link(**kw)
