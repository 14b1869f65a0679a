"""What every process of a fleet needs to build the same model, dataset, codec and channel, as JSON (the
processes exchange no pickles)."""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field

from bm2cp.runtime.codec import Codec
from bm2cp.runtime.replay import ChannelSettings
from bm2cp.runtime.values import CODINGS_BY_NAME


@dataclass(frozen=True, kw_only=True)
class FleetSpec:
    """Args:
        path, overrides, split, device: the checkpoint and data, as ``bm2cp replay`` was given them.
        codec: ``fp32`` / ``fp16`` / ``int8`` feature values.
        channel: the emulated links and the ego's timing.
        key: the fleet key (None: unsigned).
        wait_s: real seconds a participant waits for a peer's round before counting it missing (the emulated
            clock decides what is late; this bound only keeps a dead or stalled process from blocking).
        idle_s: an agent process exits when no tick comes for this long.
        imports: the modules of other packages the ego imported (``--import`` and the stored config's,
            :mod:`bm2cp.plugins`); every agent process imports them before it loads the checkpoint.
    """

    path: str
    overrides: list[str] = field(default_factory=list)
    split: str | None = None
    device: str | None = None
    codec: str = "fp32"
    channel: ChannelSettings = field(default_factory=ChannelSettings)
    key: bytes | None = None
    wait_s: float = 30.0
    idle_s: float = 600.0
    imports: list[str] = field(default_factory=list)

    def codec_object(self) -> Codec:
        return Codec(features=CODINGS_BY_NAME[self.codec])

    def to_json(self) -> str:
        d = asdict(self)
        d["key"] = None if self.key is None else self.key.hex()
        d["channel"] = {k: (repr(v) if isinstance(v, float) and not math.isfinite(v) else v)
                        for k, v in d["channel"].items()}
        return json.dumps(d)

    @classmethod
    def from_json(cls, text: str) -> "FleetSpec":
        d = json.loads(text)
        channel = {k: (float(v) if isinstance(v, str) else v) for k, v in d.pop("channel").items()}
        key = d.pop("key")
        return cls(**d, channel=ChannelSettings(**channel), key=None if key is None else bytes.fromhex(key))
