"""The straightforward implementations that the optimised ones of issue #14 replace, kept as the reference the
benchmarks time against and the equivalence tests check against (same voxels, same losses and gradients).

``reference_code()`` swaps them into the live classes for the duration of a ``with`` block:
- ``voxelize``: one argsort of int64 keys over the compacted in-range points, advanced indexing;
- ``PillarFeatureNet.forward``: boolean-mask point gather and a ``scatter_reduce`` max over pillars;
- ``AnchorHead.forward``: three 1x1 convs; ``AnchorHead.loss``: per-sample target assignment whose standup
  rectangles of the anchors are recomputed on every call;
- ``CellAttention`` / ``AttentionFusion.forward``: 1x1 convs on padded (B, A, C, H, W) maps, every cell attended;
- ``receive_bev``: each message densified to (C, ny, nx) and warped by ``grid_sample``;
- ``ImageEncoder.forward``: the encoder on contiguous (NCHW) images.
- ``HeteroAgentAttention.forward`` (V2X-ViT's HMSA): edge matrices on the sender side, every (i, j) product run
  once per receiver type present and the rows of other types discarded.
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass
from typing import Iterator, Literal, Sequence

import torch
import torch.nn.functional as F

import bm2cp.models.collaboration as collaboration
import bm2cp.models.lidar.pillars as pillars
from bm2cp.models.camera.image_encoder import ImageEncoder, ImageFeatures
from bm2cp.models.fusion.attention import AttentionFusion, CellAttention, channel_norm
from bm2cp.models.fusion.collab import pad_agents
from bm2cp.models.fusion.v2xvit import NUM_TYPES, HeteroAgentAttention, typed_linear
from bm2cp.models.fusion.warp import warp_bev
from bm2cp.data.voxelize import Voxels
from bm2cp.geometry.boxes import limit_period
from bm2cp.geometry.iou import aligned_bev_iou
from bm2cp.models.heads.anchor_head import AnchorHead
from bm2cp.models.heads.anchors import encode_boxes
from bm2cp.models.heads.losses import sigmoid_focal_loss, sin_difference, smooth_l1
from bm2cp.models.heads.targets import IGNORE, NEGATIVE, POSITIVE
from bm2cp.models.parts import AgentFeatures, BEVGridSpec, CommOutput, HeadOutput, LossOutput, sample_offsets


@dataclass
class _Targets:
    labels: torch.Tensor
    box_targets: torch.Tensor
    dir_targets: torch.Tensor
    matched: torch.Tensor


def _draw(fn, device: torch.device, generator: torch.Generator | None) -> torch.Tensor:
    """Random draw on the generator's device (a CPU generator may serve CUDA points), moved to ``device``."""
    dev = device if generator is None else generator.device
    return fn(dev).to(device)


def voxelize(
    clouds: Sequence[torch.Tensor | None],
    *,
    grid: BEVGridSpec,
    max_points: int,
    max_voxels: int,
    mode: Literal["first", "random"] = "first",
    generator: torch.Generator | None = None,
) -> Voxels:
    """Group the points of several clouds into voxels of ``grid``.

    Args:
        clouds: point clouds (N_i, F >= 3) float, xyz first, each in the frame of ``grid``; ``None`` or empty
            clouds give no voxels. All on one device.
        grid: voxel grid (range and voxel size).
        max_points: P, points kept per voxel.
        max_voxels: voxels kept per cloud.
        mode: ``"first"`` or ``"random"`` selection when a cap is hit (module docstring).
        generator: random generator for ``mode="random"``.

    Returns:
        :class:`Voxels` with ``coords[:, 0]`` the index of the cloud in ``clouds``.
    """
    if mode not in ("first", "random"):
        raise ValueError(f"mode must be 'first' or 'random', got {mode!r}")
    if max_points < 1 or max_voxels < 1:
        raise ValueError(f"max_points and max_voxels must be positive, got {max_points}, {max_voxels}")
    present = [(i, c) for i, c in enumerate(clouds) if c is not None and c.shape[0] > 0]
    ref = next((c for c in clouds if c is not None), None)
    device = ref.device if ref is not None else torch.device("cpu")
    nfeat = ref.shape[1] if ref is not None else 4
    if not present:
        return Voxels(
            features=torch.zeros((0, max_points, nfeat), device=device),
            num_points=torch.zeros(0, dtype=torch.long, device=device),
            coords=torch.zeros((0, 4), dtype=torch.long, device=device),
        )
    pts = torch.cat([c for _, c in present], dim=0).float()
    cloud = torch.cat(
        [torch.full((c.shape[0],), i, dtype=torch.long, device=device) for i, c in present], dim=0
    )

    lo = torch.tensor(grid.pc_range[:3], device=device, dtype=torch.float32)
    hi = torch.tensor(grid.pc_range[3:], device=device, dtype=torch.float32)
    vs = torch.tensor(grid.voxel_size, device=device, dtype=torch.float32)
    dims = torch.tensor([grid.nx, grid.ny, grid.nz], device=device)
    xyz = pts[:, :3]
    inside = ((xyz >= lo) & (xyz < hi)).all(dim=1)
    pts, cloud, xyz = pts[inside], cloud[inside], xyz[inside]
    # Clamp guards the float rounding of points a hair below the upper bound.
    ijk = torch.minimum(((xyz - lo) / vs).floor().long(), dims - 1).clamp(min=0)  # (ix, iy, iz)
    cells = grid.nx * grid.ny * grid.nz
    key = cloud * cells + (ijk[:, 2] * grid.ny + ijk[:, 1]) * grid.nx + ijk[:, 0]

    n = key.shape[0]
    if mode == "random":
        perm = _draw(lambda dev: torch.randperm(n, device=dev, generator=generator), device, generator)
    else:
        perm = torch.arange(n, device=device)
    order = torch.argsort(key[perm], stable=True)
    src = perm[order]  # point index in sorted order; within a voxel in cloud (or random) order
    skey = key[src]
    ukey, inverse, counts = torch.unique_consecutive(skey, return_inverse=True, return_counts=True)
    starts = torch.cumsum(counts, 0) - counts
    rank = torch.arange(n, device=device) - starts[inverse]

    # Voxel selection per cloud: by first appearance (first point's cloud index), or by a random priority.
    ucloud = ukey // cells
    if mode == "random":
        u = ukey.shape[0]
        prio = _draw(lambda dev: torch.rand(u, device=dev, generator=generator, dtype=torch.float64), device, generator)
    else:
        prio = src[starts].double() / max(n, 1)
    vorder = torch.argsort(ucloud.double() * 2.0 + prio)
    vcloud = ucloud[vorder]
    first_of_cloud = torch.searchsorted(vcloud, vcloud, right=False)
    vrank = torch.arange(vorder.shape[0], device=device) - first_of_cloud
    keep_v = vrank < max_voxels
    kept = vorder[keep_v]  # unique-voxel ids in output order
    new_id = torch.full((ukey.shape[0],), -1, dtype=torch.long, device=device)
    new_id[kept] = torch.arange(kept.shape[0], device=device)

    vid = new_id[inverse]
    take = (vid >= 0) & (rank < max_points)
    features = pts.new_zeros((kept.shape[0], max_points, pts.shape[1]))
    features[vid[take], rank[take]] = pts[src[take]]
    num_points = torch.minimum(counts[kept], torch.tensor(max_points, device=device))
    k = ukey[kept]
    rem = k % cells
    coords = torch.stack([k // cells, rem // (grid.ny * grid.nx), (rem // grid.nx) % grid.ny, rem % grid.nx], 1)
    return Voxels(features=features, num_points=num_points, coords=coords)


def pfn_forward(self, voxels: Voxels) -> torch.Tensor:
    f = voxels.features
    v, p, _ = f.shape
    if v == 0:
        return f.new_zeros((0, self.out_channels))
    # Work on the real points only (flattened), never on the (V, P, C) padded tensor.
    real = torch.arange(p, device=f.device)[None, :] < voxels.num_points[:, None]  # (V, P)
    vid = torch.nonzero(real)[:, 0]
    pts = f[real]  # (K, F)
    n = voxels.num_points.to(f.dtype)
    mean = pts.new_zeros((v, 3)).index_add_(0, vid, pts[:, :3]) / n[:, None]
    lo = torch.tensor(self.grid.pc_range[:3], device=f.device, dtype=f.dtype)
    vs = torch.tensor(self.grid.voxel_size, device=f.device, dtype=f.dtype)
    centre = lo + (voxels.coords[:, [3, 2, 1]].to(f.dtype) + 0.5) * vs  # (ix, iy, iz) -> metres
    aug = torch.cat([pts[:, :4], pts[:, :3] - mean[vid], pts[:, :3] - centre[vid]], dim=-1)
    x = torch.relu(self.norm(self.linear(aug)))  # (K, C): BN over real points only
    # ReLU output is >= 0 and every pillar has a real point, so a zero start never wins the max.
    index = vid[:, None].expand(-1, self.out_channels)
    return x.new_zeros((v, self.out_channels)).scatter_reduce(0, index, x, reduce="amax", include_self=True)


def head_forward(self, bev: torch.Tensor, grid: BEVGridSpec) -> HeadOutput:
    if grid.shape != self.grid.shape or tuple(bev.shape[-2:]) != self.grid.shape:
        raise ValueError(f"head built for a {self.grid.shape} grid got maps {tuple(bev.shape)} on {grid.shape}")
    return HeadOutput(
        cls_logits=self.cls(bev),
        box_reg=self.reg(bev),
        dir_logits=None if self.dir is None else self.dir(bev),
        grid=grid,
    )


def head_loss(self, out: HeadOutput, gt_boxes: Sequence[torch.Tensor]) -> LossOutput:
    cls, reg, dirl = self._flat(out)
    n = cls.shape[0]
    if len(gt_boxes) != n:
        raise ValueError(f"{n} prediction maps but {len(gt_boxes)} GT sets")
    with torch.no_grad():
        targets = [
            _assign_targets(self.anchors, g.to(self.anchors.device).reshape(-1, 7), pos_iou=self.pos_iou,
                           neg_iou=self.neg_iou, dir_offset=self.dir_offset)
            for g in gt_boxes
        ]
    labels = torch.stack([t.labels for t in targets])
    box_t = torch.stack([t.box_targets for t in targets])
    pos = labels == POSITIVE
    norm = pos.sum(dim=1, keepdim=True).clamp(min=1).to(cls.dtype)
    cared = (labels >= 0).to(cls.dtype)
    focal = sigmoid_focal_loss(cls, pos.to(cls.dtype), alpha=self.focal_alpha, gamma=self.focal_gamma)
    cls_loss = (focal * cared / norm).sum() / n
    p, t = sin_difference(reg, box_t)
    reg_el = smooth_l1(p - t, beta=self.beta).sum(dim=-1)
    reg_loss = (reg_el * pos.to(cls.dtype) / norm).sum() / n
    total = self.cls_weight * cls_loss + self.reg_weight * reg_loss
    terms = {"cls": float(cls_loss.detach()), "reg": float(reg_loss.detach())}
    if dirl is not None:
        dir_t = torch.stack([t.dir_targets for t in targets])
        ce = F.cross_entropy(dirl.reshape(-1, 2), dir_t.reshape(-1), reduction="none").view_as(dir_t)
        dir_loss = (ce * pos.to(cls.dtype) / norm).sum() / n
        total = total + self.dir_weight * dir_loss
        terms["dir"] = float(dir_loss.detach())
    terms["num_pos"] = float(pos.sum()) / n
    return LossOutput(total=total, terms=terms)


def _assign_targets(
    anchors: torch.Tensor,
    gt_boxes: torch.Tensor,
    *,
    pos_iou: float = 0.6,
    neg_iou: float = 0.45,
    dir_offset: float = math.pi / 4,
) -> AnchorTargets:
    """Targets of (L, 7) anchors against (M, 7) GT boxes (same frame); M may be 0 (all anchors negative)."""
    n_anchor = anchors.shape[0]
    device = anchors.device
    labels = torch.full((n_anchor,), NEGATIVE, dtype=torch.long, device=device)
    box_targets = anchors.new_zeros((n_anchor, 7))
    dir_targets = torch.zeros(n_anchor, dtype=torch.long, device=device)
    matched = torch.full((n_anchor,), -1, dtype=torch.long, device=device)
    if gt_boxes.shape[0] == 0:
        return _Targets(labels, box_targets, dir_targets, matched)
    gt = gt_boxes.to(anchors.dtype)
    iou = aligned_bev_iou(anchors, gt)  # (L, M)
    best_iou, best_gt = iou.max(dim=1)
    gt_best = iou.max(dim=0).values  # (M,)
    forced = (iou == gt_best[None, :]) & (gt_best[None, :] > 0)  # each GT's best anchor(s)
    is_forced = forced.any(dim=1)
    forced_gt = torch.argmax(forced.to(torch.int8), dim=1)
    pos = (best_iou > pos_iou) | is_forced
    match = torch.where(best_iou > pos_iou, best_gt, forced_gt)
    labels[(best_iou >= neg_iou) & ~pos] = IGNORE
    labels[pos] = POSITIVE
    matched[pos] = match[pos]
    g = gt[match[pos]]
    box_targets[pos] = encode_boxes(g, anchors[pos])
    rot = limit_period(g[:, 6] - dir_offset, 0.0, 2 * math.pi)
    dir_targets[pos] = torch.floor(rot / math.pi).long().clamp(0, 1)
    return _Targets(labels, box_targets, dir_targets, matched)


def attention_scores(self, x: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    b, a, c, h, w = x.shape
    d = c // self.heads
    normed = channel_norm(x.reshape(b * a, c, h, w))
    q = self.q(normed.view(b, a, c, h, w)[:, 0]).view(b, 1, self.heads, d, h, w)
    k = self.k(normed).view(b, a, self.heads, d, h, w)
    logits = (q * k).sum(dim=3) / math.sqrt(d)  # (B, A, heads, H, W)
    logits = logits.masked_fill(mask <= 0, float("-inf"))
    return logits, torch.softmax(logits, dim=1)


def attention_forward(self, x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    b, a, c, h, w = x.shape
    _, weights = self.scores(x, mask)
    v = self.v(x.reshape(b * a, c, h, w)).view(b, a, self.heads, c // self.heads, h, w)
    fused = (weights.unsqueeze(3) * v).sum(dim=1).reshape(b, c, h, w)
    return x[:, 0] + self.out(fused)


def attention_fusion_forward(self, features: torch.Tensor, mask: torch.Tensor, record_len: torch.Tensor) -> torch.Tensor:
    x, m = pad_agents(features, mask, record_len)
    m = m.clone()
    m[:, 0] = 1.0  # the ego always attends to itself, so the softmax is never empty
    return self.attention(x, m)


def receive_bev(
    features: AgentFeatures, comm: CommOutput, record_len: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    bev = features.bev
    a, c, ny, nx = bev.shape
    offsets = sample_offsets(record_len)
    rows, dense, sent, transforms = [], [], [], []
    for start, msgs in zip(offsets, comm.messages):
        for m in msgs:
            if m.kind != "bev":
                continue
            rows.append(start + m.sender)
            dense.append(m.to_dense())
            sent.append(m.sent_mask())
            transforms.append(m.transform)
    ego_idx = torch.tensor(offsets, dtype=torch.long, device=bev.device)
    maps = bev.new_zeros((a, c, ny, nx)).index_copy(0, ego_idx, bev.index_select(0, ego_idx))
    mask = bev.new_zeros((a, 1, ny, nx))
    mask[ego_idx] = 1.0
    if rows:
        idx = torch.tensor(rows, dtype=torch.long, device=bev.device)
        t = torch.stack(transforms)
        warped = warp_bev(torch.stack(dense), t, features.grid)
        wmask = warp_bev(torch.stack(sent), t, features.grid, mode="nearest")
        maps = maps.index_copy(0, idx, warped)
        mask = mask.index_copy(0, idx, wmask)
    return maps, mask


def image_encoder_forward(self, images: torch.Tensor) -> ImageFeatures:
    x = self.trunk(images)
    return ImageFeatures(depth_logits=self.depth_head(x), features=self.image_head(x))


def hmsa_forward(self, x: torch.Tensor, keep: torch.Tensor, types: torch.Tensor) -> torch.Tensor:
    b, l, h, w, _ = x.shape
    flat, tflat = x.reshape(b * l, h, w, -1), types.reshape(-1)
    q, k, v = (typed_linear(p, flat, tflat).view(b, l, h, w, self.heads, self.dim_head)
               for p in (self.q, self.k, self.v))
    key_bias = torch.zeros_like(keep, dtype=x.dtype).masked_fill(~keep, float("-inf"))
    key_bias = key_bias.permute(0, 2, 3, 1)[:, None, :, :, None, :]
    out = None
    present = torch.unique(types).tolist()
    for t in present:
        edge = NUM_TYPES * t + types
        kw = torch.einsum("bjmpq,bjhwmq->bjhwmp", self.w_att[edge], k)
        logits = torch.stack([(q * kw[:, j:j + 1]).sum(-1) for j in range(l)], dim=-1)
        att = torch.softmax(logits / math.sqrt(self.dim_head) + key_bias, dim=-1)
        msg = torch.einsum("bjhwmp,bjmpc->bjhwmc", v, self.w_msg[edge])
        o = sum(att[..., j:j + 1] * msg[:, j:j + 1] for j in range(l))
        rows = (types == t)[:, :, None, None, None, None]
        out = o if len(present) == 1 else torch.where(rows, o, o.new_zeros(()) if out is None else out)
    out = typed_linear(self.out, out.reshape(b * l, h, w, -1), tflat)
    return self.drop(out).view(b, l, h, w, -1)


#: (owner, attribute, reference) of every patched implementation.
_PATCHES = (
    (pillars, "voxelize", voxelize),
    (pillars.PillarFeatureNet, "forward", pfn_forward),
    (AnchorHead, "forward", head_forward),
    (AnchorHead, "loss", head_loss),
    (CellAttention, "scores", attention_scores),
    (CellAttention, "forward", attention_forward),
    (AttentionFusion, "forward", attention_fusion_forward),
    (collaboration, "receive_bev", receive_bev),
    (ImageEncoder, "forward", image_encoder_forward),
    (HeteroAgentAttention, "forward", hmsa_forward),
)


@contextlib.contextmanager
def reference_code() -> Iterator[None]:
    """Run the reference implementations inside the block (patched into the classes, restored after)."""
    saved = [(owner, name, getattr(owner, name)) for owner, name, _ in _PATCHES]
    for owner, name, ref in _PATCHES:
        setattr(owner, name, ref)
    try:
        yield
    finally:
        for owner, name, value in saved:
            setattr(owner, name, value)
