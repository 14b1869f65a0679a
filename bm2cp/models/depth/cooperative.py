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

Modes (paper Table 3b): ``"none"`` no projection (pure prediction), ``"ego"`` own LiDAR only, ``"all"`` own +
nearby. The supervision target of the depth loss is the depth of the mode; in ``"none"`` it is the own
projection, used for the loss only (the distribution is still purely predicted), so the three modes differ in
what lifts the features, not in whether the depth head is trained.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Sequence

import torch

from bm2cp.models.camera.depth_bins import DepthBins
from bm2cp.models.comm.message import Message
from bm2cp.models.depth.projection import project_min_depth
from bm2cp.models.parts import sample_offsets

DepthMode = Literal["none", "ego", "all"]
ShareWith = Literal["all", "ego"]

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


class CooperativeDepth(torch.nn.Module):
    """Projected depth from own and nearby LiDAR at the depth head's feature resolution (no parameters).

    Args:
        bins: the depth discretisation.
        mode: ``"none"`` / ``"ego"`` / ``"all"`` (see module doc).
        share_with: ``"all"`` every agent receives nearby depth (default); ``"ego"`` only each sample's ego
            does (collaborators then use their own LiDAR only).
    """

    def __init__(self, *, bins: DepthBins, mode: DepthMode = "all", share_with: ShareWith = "all") -> None:
        super().__init__()
        if mode not in ("none", "ego", "all"):
            raise ValueError(f"depth mode must be 'none', 'ego' or 'all', got {mode!r}")
        if share_with not in ("all", "ego"):
            raise ValueError(f"share_with must be 'all' or 'ego', got {share_with!r}")
        self.bins, self.mode, self.share_with = bins, mode, share_with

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
    ) -> CooperativeDepthResult:
        """Args: ``points`` A_tot entries (N, >=3) own-frame or None; ``has_lidar`` (A_tot,); ``to_ego``
        (A_tot, 4, 4); ``record_len`` (B,); ``intrinsics`` (A_tot, N_cam, 3, 3) in resized-image pixels;
        ``cam_to_lidar`` (A_tot, N_cam, 4, 4); ``cam_valid`` (A_tot, N_cam) bool; sizes of the image (H, W) and of
        the feature map (h, w); the encoder ``stride``."""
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
                receivers = [i for i in agents if cam_any[i] and (i == j or self._receives(i, start))]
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
        nearby = torch.where(nearby < big, nearby, none_bin)
        return self._merge(own, nearby, messages)

    def _receives(self, receiver: int, sample_start: int) -> bool:
        """Whether ``receiver`` gets nearby depth (depth messages exist only in mode ``"all"``)."""
        if self.mode != "all":
            return False
        return self.share_with == "all" or receiver == sample_start

    def _merge(self, own: torch.Tensor, nearby: torch.Tensor, messages: list[list[Message]]) -> CooperativeDepthResult:
        none_bin = torch.full_like(own, -1)
        source = torch.zeros(own.shape, dtype=torch.int8, device=own.device)
        if self.mode == "none":
            return CooperativeDepthResult(bins=none_bin, source=source, target=own, messages=messages)
        source[own >= 0] = SOURCE_OWN
        if self.mode == "ego":
            return CooperativeDepthResult(bins=own, source=source, target=own, messages=messages)
        use_nearby = (own < 0) & (nearby >= 0)
        source[use_nearby] = SOURCE_NEARBY
        merged = torch.where(own >= 0, own, nearby)
        return CooperativeDepthResult(bins=merged, source=source, target=merged, messages=messages)
