"""Cooperative depth generation (paper Sec. 3.2): which depth bin each camera feature pixel is lifted with.

For every agent ``i`` with cameras (each agent, not only the ego, forms its own camera features; this is our
reading of the paper, whose Eq. 1 voxelises the image of every agent ``i``):

1. *Own projection*: agent ``i``'s LiDAR is projected into its cameras; a feature pixel's depth is the minimum
   ``z_cam`` over the points falling into it (:func:`project_min_depth`), then discretised to a bin.
2. *Nearby projection*: every other agent ``j`` of the sample projects its LiDAR into ``i``'s cameras through
   the shared pairwise transform ``T_j->i = inv(to_ego[i]) @ to_ego[j]`` and ``inv(cam_to_lidar)``; ``j`` sends
   ``i`` the bins of its non-empty pixels as a ``"depth"`` :class:`Message` (values: (K,) uint8/int16 bins,
   indices: (K,) int64 flat ``(cam * h + row) * w + col`` of ``i``'s feature pixels). ``i`` keeps the minimum
   bin over senders (bins are monotone in depth, so this is the nearest surface).
3. *Merge*: own depth where it exists; nearby depth only where the own is missing ("the depths from nearby agents
   are only used to replace predicted depths"); prediction where neither exists.

A pixel "has a projected depth" when its nearest point lies inside the bins' range ``[d_min, d_max)``; a
nearest point outside it gives no depth (the pixel falls back), so an out-of-range occluder is never replaced
by a farther point behind it. Cameras with ``valid = False`` get no depth and send / receive nothing.

Which depth lifts the features is a :class:`DepthSources` strategy (paper Table 3b): :class:`PredictedDepth`
no projection (pure prediction), :class:`OwnDepth` own LiDAR only, :class:`NearbyDepth` own + nearby (BM2CP).
The supervision target of the depth loss is the depth of the strategy; with :class:`PredictedDepth` it is the
own projection, used for the loss only (the distribution is still purely predicted), so the three differ in
what lifts the features, not in whether the depth head is trained.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass
from typing import Sequence

import torch

from bm2cp.models.camera.depth_bins import DepthBins
from bm2cp.models.comm.message import Message
from bm2cp.models.depth.projection import project_min_depth
from bm2cp.models.parts import sample_offsets

#: Source codes of :attr:`CooperativeDepthResult.source`.
SOURCE_PREDICTED, SOURCE_OWN, SOURCE_NEARBY = 0, 1, 2


@dataclass
class CooperativeDepthResult:
    """Per feature pixel of every camera of the batch.

    Attributes:
        bins: (A_tot, N_cam, h, w) int64 bin that replaces the prediction, -1 where the prediction is used.
        source: (A_tot, N_cam, h, w) int8 ``SOURCE_PREDICTED`` / ``SOURCE_OWN`` / ``SOURCE_NEARBY``.
        target: (A_tot, N_cam, h, w) int64 depth-loss target bin, -1 where there is none.
        messages: per sample, the depth messages sent within it (sender, receiver = indices in the sample).
    """

    bins: torch.Tensor
    source: torch.Tensor
    target: torch.Tensor
    messages: list[list[Message]]


class DepthSources(abc.ABC):
    """Which projected depths replace the prediction (module docstring)."""

    #: the Table 3b name of the strategy (``bm2cp_config`` ``camera.depth_mode``).
    name: str

    def receives(self, receiver: int, sample_start: int) -> bool:
        """Whether agent ``receiver`` (batch row; its sample starts at row ``sample_start``) gets nearby depth."""
        return False

    @abc.abstractmethod
    def merge(self, own: torch.Tensor, nearby: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """``own`` / ``nearby`` (..., h, w) bins, -1 where none -> (bins used, -1: predicted; source codes;
        depth-loss target)."""


class PredictedDepth(DepthSources):
    """Table 3b "none": every pixel is lifted with its predicted distribution; the own projection is only
    the depth loss's target."""

    name = "none"

    def merge(self, own, nearby):
        source = torch.zeros(own.shape, dtype=torch.int8, device=own.device)
        return torch.full_like(own, -1), source, own


class OwnDepth(DepthSources):
    """Table 3b "ego": the agent's own LiDAR depth where it has one, the prediction elsewhere."""

    name = "ego"

    def merge(self, own, nearby):
        source = torch.zeros(own.shape, dtype=torch.int8, device=own.device)
        source[own >= 0] = SOURCE_OWN
        return own, source, own


@dataclass(frozen=True)
class NearbyDepth(DepthSources):
    """BM2CP's cooperative depth: own depth, then nearby agents' depth where the own is missing, then the
    prediction.

    Args:
        ego_only: only each sample's ego receives nearby depth (the collaborators then use their own LiDAR
            only); default: every agent does.
    """

    ego_only: bool = False
    name = "all"

    def receives(self, receiver, sample_start):
        return not self.ego_only or receiver == sample_start

    def merge(self, own, nearby):
        source = torch.zeros(own.shape, dtype=torch.int8, device=own.device)
        source[own >= 0] = SOURCE_OWN
        source[(own < 0) & (nearby >= 0)] = SOURCE_NEARBY
        merged = torch.where(own >= 0, own, nearby)
        return merged, source, merged


class CooperativeDepth(torch.nn.Module):
    """Projected depth from own and nearby LiDAR at the depth head's feature resolution (no parameters).

    Args:
        bins: the depth discretisation.
        sources: which depths are used (:class:`DepthSources`; default BM2CP's :class:`NearbyDepth`).
    """

    def __init__(self, *, bins: DepthBins, sources: DepthSources | None = None) -> None:
        super().__init__()
        sources = NearbyDepth() if sources is None else sources
        if not isinstance(sources, DepthSources):
            raise TypeError(f"sources must be a DepthSources, got {type(sources).__name__}")
        self.bins, self.sources = bins, sources

    def _bin_dtype(self) -> torch.dtype:
        return torch.uint8 if self.bins.num_bins <= 255 else torch.int16

    def forward(
        self,
        *,
        points: Sequence[torch.Tensor | None],
        has_lidar: torch.Tensor,
        to_ego: torch.Tensor,
        record_len: torch.Tensor,
        intrinsics: torch.Tensor,
        cam_to_lidar: torch.Tensor,
        cam_valid: torch.Tensor,
        image_size: tuple[int, int],
        feature_size: tuple[int, int],
        stride: int,
        received: Sequence[Sequence[Message]] | None = None,
    ) -> CooperativeDepthResult:
        """Args: ``points`` A_tot entries (N, >=3) own-frame or None; ``has_lidar`` (A_tot,); ``to_ego``
        (A_tot, 4, 4); ``record_len`` (B,); ``intrinsics`` (A_tot, N_cam, 3, 3) in resized-image pixels;
        ``cam_to_lidar`` (A_tot, N_cam, 4, 4); ``cam_valid`` (A_tot, N_cam) bool; sizes of the image (H, W) and of
        the feature map (h, w); the encoder ``stride``; ``received``: per sample, depth messages from agents
        outside the batch (an agent run in its own process), merged like those of the batch's own agents."""
        a_tot, n_cam = cam_valid.shape
        h, w = feature_size
        device = intrinsics.device
        none_bin = torch.full((a_tot, n_cam, h, w), -1, dtype=torch.long, device=device)
        big = self.bins.num_bins  # "no bin" while taking minima
        own = none_bin.clone()
        nearby = torch.full_like(none_bin, big)
        messages: list[list[Message]] = [[] for _ in range(int(record_len.numel()))]
        lidar_ok = [points[a] is not None and bool(has_lidar[a]) for a in range(a_tot)]
        cam_any = cam_valid.any(dim=1).tolist()
        cam_to_lidar64 = cam_to_lidar.double()
        lidar_to_cam = torch.linalg.inv(cam_to_lidar64)  # (A_tot, N_cam, 4, 4)
        to_ego64 = to_ego.double()
        counts = [int(n) for n in record_len.tolist()]
        for b, start in enumerate(sample_offsets(record_len)):
            agents = range(start, start + counts[b])
            for j in agents:  # sender: one projection of its points into all receivers' cameras at once
                if not lidar_ok[j]:
                    continue
                receivers = [i for i in agents if cam_any[i] and (i == j or self.sources.receives(i, start))]
                if not receivers:
                    continue
                rec = torch.tensor(receivers, device=device)
                t_j_to_i = torch.linalg.inv(to_ego64[rec]) @ to_ego64[j]  # (R, 4, 4)
                mats = lidar_to_cam[rec] @ t_j_to_i[:, None]  # (R, N_cam, 4, 4)
                depth = project_min_depth(
                    points=points[j],
                    lidar_to_cam=mats.reshape(-1, 4, 4).float(),
                    intrinsics=intrinsics[rec].reshape(-1, 3, 3),
                    image_size=image_size,
                    feature_size=feature_size,
                    stride=stride,
                ).view(len(receivers), n_cam, h, w)
                bins = self.bins.index(depth)
                bins = torch.where(cam_valid[rec][:, :, None, None], bins, torch.full_like(bins, -1))
                for r, i in enumerate(receivers):
                    if i == j:
                        own[i] = bins[r]
                        continue
                    has = bins[r] >= 0
                    nearby[i] = torch.where(has, torch.minimum(nearby[i], bins[r]), nearby[i])
                    idx = torch.nonzero(has.reshape(-1), as_tuple=False).reshape(-1)
                    messages[b].append(
                        Message(
                            sender=j - start,
                            receiver=i - start,
                            kind="depth",
                            values=bins[r].reshape(-1)[idx].to(self._bin_dtype()),
                            indices=idx,
                            shape=(n_cam, h, w),
                            transform=t_j_to_i[r].float(),
                        )
                    )
        for start, msgs in zip(sample_offsets(record_len), received or ()):
            for m in msgs:
                i = start + m.receiver
                if m.kind != "depth" or not (cam_any[i] and self.sources.receives(i, start)):
                    continue
                if tuple(m.shape) != (n_cam, h, w):
                    raise ValueError(f"depth message of shape {tuple(m.shape)} for cameras of {(n_cam, h, w)}")
                flat = nearby[i].reshape(-1)  # a view: updated in place
                idx = m.indices.to(device)
                flat[idx] = torch.minimum(flat[idx], m.values.to(device=device, dtype=torch.long))
        nearby = torch.where(nearby < big, nearby, none_bin)
        bins, source, target = self.sources.merge(own, nearby)
        return CooperativeDepthResult(bins=bins, source=source, target=target, messages=messages)
