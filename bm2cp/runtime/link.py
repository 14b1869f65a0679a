"""An emulated V2X link: a token-bucket rate limit, propagation latency, jitter and packet loss, on the
sender's clock, deterministic for a seed.

27 Mbps is the field's usual DSRC / C-V2X channel figure (e.g. V2X-ViT, Where2comm). A frame of ``n`` bytes is
sent as ``ceil(n / mtu)`` packets and is lost when any one of them is (UDP without retransmission or coding, as
a broadcast V2X message is); with ``mtu=None`` the loss probability applies to the whole frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from bm2cp.errors import ConfigError


@dataclass
class Delivery:
    """The fate of one frame: ``arrival_s`` None when it was lost."""

    sent_s: float
    departed_s: float
    arrival_s: float | None
    num_bytes: int


@dataclass
class Link:
    """One directed link.

    Args:
        rate_bps: bits per second (``math.inf``: no rate limit).
        burst_bytes: token-bucket depth: bytes that may leave at once after an idle period (one MTU by default,
            so the link behaves as a serialising FIFO).
        latency_s: propagation and processing delay added to every frame.
        jitter_s: extra delay, uniform in ``[0, jitter_s]``, per frame.
        loss: packet loss probability in ``[0, 1)``.
        mtu: packet size in bytes (None: ``loss`` is per frame).
        seed: seed of the loss and jitter draws.
    """

    rate_bps: float = math.inf
    burst_bytes: int = 1500
    latency_s: float = 0.0
    jitter_s: float = 0.0
    loss: float = 0.0
    mtu: int | None = 1500
    seed: int = 0
    _rng: np.random.Generator = field(init=False, repr=False)
    _tokens: float = field(init=False, repr=False)
    _last_s: float = field(init=False, repr=False, default=-math.inf)
    _free_s: float = field(init=False, repr=False, default=-math.inf)

    def __post_init__(self) -> None:
        checks = {
            "rate_bps": self.rate_bps > 0, "burst_bytes": self.burst_bytes >= 0,
            "latency_s": math.isfinite(self.latency_s) and self.latency_s >= 0,
            "jitter_s": math.isfinite(self.jitter_s) and self.jitter_s >= 0, "loss": 0 <= self.loss < 1,
            "mtu": self.mtu is None or self.mtu > 0,
        }
        for name, ok in checks.items():
            if not ok:
                raise ConfigError(f"link: invalid {name} = {getattr(self, name)!r}")
        self._rng = np.random.default_rng(self.seed)
        self._tokens = float(self.burst_bytes)

    def send(self, num_bytes: int, *, at_s: float) -> Delivery:
        """Send a frame of ``num_bytes`` at sender time ``at_s`` (calls in non-decreasing time)."""
        start = max(at_s, self._free_s)
        if math.isinf(self.rate_bps):
            done = start
        else:
            rate = self.rate_bps / 8.0
            tokens = self._tokens if self._last_s == -math.inf else \
                min(self.burst_bytes, self._tokens + rate * (start - self._last_s))
            done = start + max(0.0, num_bytes - tokens) / rate
            self._tokens = max(0.0, tokens - num_bytes)
            self._last_s = done
        self._free_s = done
        packets = 1 if self.mtu is None else max(1, math.ceil(num_bytes / self.mtu))
        survive = (1.0 - self.loss) ** packets
        lost = bool(self._rng.random() >= survive)
        jitter = float(self._rng.uniform(0.0, self.jitter_s)) if self.jitter_s > 0 else 0.0
        arrival = None if lost else done + self.latency_s + jitter
        return Delivery(sent_s=at_s, departed_s=done, arrival_s=arrival, num_bytes=num_bytes)
