"""The identity BEV backbone: a map passes unchanged (stride 1).

Used where a detector has no network at one side of the link: before it for F-Cooper's fusion of pillar
features (the backbone runs on the fused ego map instead), or after it for every method that fuses backbone
outputs (:class:`~bm2cp.models.detector.CollaborativeDetector`'s ``ego_backbone`` default).
"""

from __future__ import annotations

from bm2cp.models.parts import AgentFeatures, BEVBackbone


class IdentityBackbone(BEVBackbone):
    """``forward(features)`` returns ``features`` itself; ``out_channels`` = ``channels``, ``stride`` = 1."""

    def __init__(self, *, channels: int) -> None:
        super().__init__()
        self.out_channels = int(channels)
        self.stride = 1

    def forward(self, features: AgentFeatures) -> AgentFeatures:
        if features.channels != self.out_channels:
            raise ValueError(f"identity backbone of {self.out_channels} channels got {features.channels}")
        return features
