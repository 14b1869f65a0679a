"""BM2CP-robust: correct the shared relative poses before the collaborative forward pass (training-free).

Per sample (paper, Appendix "Robust BM2CP"): every agent detects alone (:mod:`.local_boxes`), the collaborators
send their boxes with uncertainty to the ego, the ego solves the agent-object pose graph (:mod:`.pose_graph`)
and the corrected collaborator -> ego transforms replace the shared ones in the batch. Everything downstream
reads only ``Batch.to_ego`` (cooperative depth builds its pairwise ``T_j->i = inv(to_ego[i]) @ to_ego[j]`` from
it, communication sends it with every message, the receiver warps with it), so shared depth maps and BEV
features are all brought into the ego frame with the corrected poses. ``samples[b].to_ego`` is replaced too;
``to_ego_clean`` and the GT are untouched.

Communication: each collaborator's correction payload is a ``"pose"`` :class:`Message` to the ego with (K, 6)
values ``(x, y, yaw, var_x, var_y, var_yaw)`` in its own frame; it is counted in the per-frame totals
(elements, bytes, log2), not in the paper's feature-only ``|F|_0`` figure. The ego solves the graph, so it sends
nothing back.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import torch
from torch import nn

from bm2cp.data.sample import Batch
from bm2cp.errors import ConfigError
from bm2cp.geometry.boxes import limit_period
from bm2cp.models.collaboration import NoCollaboration
from bm2cp.models.comm.message import Message
from bm2cp.models.parts import ModelOutput, sample_offsets
from bm2cp.models.robust.local_boxes import LocalBoxes, LocalBoxesConfig, detect_local
from bm2cp.models.robust.pose_graph import (
    PoseGraphConfig,
    PoseGraphResult,
    se2_from_matrix,
    solve_pose_graph,
)


@dataclass(frozen=True, kw_only=True)
class PoseCorrectionConfig:
    """Settings of the local detection and of the pose graph."""

    boxes: LocalBoxesConfig = field(default_factory=LocalBoxesConfig)
    graph: PoseGraphConfig = field(default_factory=PoseGraphConfig)


@dataclass(kw_only=True)
class CorrectedBatch:
    """The batch with corrected poses and what the correction produced.

    Attributes:
        batch: a copy of the input with ``to_ego`` (A_tot, 4, 4) and ``samples[b].to_ego`` corrected.
        results: B pose graph results (corrected ``to_ego`` in float64, which agents moved, objects used).
        messages: per sample, the collaborators' ``"pose"`` messages to the ego.
        local: A_tot local detections (own frames), ``None`` for agents without the sensor.
    """

    batch: Batch
    results: list[PoseGraphResult]
    messages: list[list[Message]]
    local: list[LocalBoxes | None]


def correct_batch(model: nn.Module, batch: Batch, *, config: PoseCorrectionConfig = PoseCorrectionConfig(),
                  local: Sequence[LocalBoxes | None] | None = None) -> CorrectedBatch:
    """Solve one pose graph per sample and put the corrected transforms into a copy of ``batch``.

    Args:
        model: the detector whose single-agent path gives the local boxes (unused when ``local`` is given).
        batch: collated samples; its ``to_ego`` are the shared (possibly noisy) poses.
        local: optional precomputed A_tot local detections (own frames) instead of running ``model``.
    """
    local = list(detect_local(model, batch, config=config.boxes) if local is None else local)
    if len(local) != len(batch.points):
        raise ValueError(f"{len(local)} local detections for {len(batch.points)} agents")
    shared = batch.to_ego.detach().to("cpu", torch.float64).numpy()
    corrected = shared.copy()
    results, messages = [], []
    for start, n in zip(sample_offsets(batch.record_len), batch.record_len.tolist()):
        rows = slice(start, start + int(n))
        obs = [None if d is None or len(d) == 0 else d.graph_boxes() for d in local[rows]]
        result = solve_pose_graph(shared[rows], obs, config=config.graph)
        corrected[rows] = result.to_ego
        results.append(result)
        messages.append([Message(sender=j, receiver=0, kind="pose", values=d.payload().to(batch.to_ego.device),
                                 transform=batch.to_ego[start + j].float())
                         for j, d in enumerate(local[rows]) if j > 0 and d is not None and len(d)])
    new_to_ego = torch.as_tensor(corrected, dtype=batch.to_ego.dtype, device=batch.to_ego.device)
    samples = []
    for b, s in enumerate(batch.samples):
        if b < len(results):
            s = dataclasses.replace(s, to_ego=results[b].to_ego.copy())
        samples.append(s)
    return CorrectedBatch(batch=dataclasses.replace(batch, to_ego=new_to_ego, samples=samples), results=results,
                          messages=messages, local=local)


def pose_errors(to_ego: np.ndarray, clean: np.ndarray) -> np.ndarray:
    """(A, 2) planar translation error (m) and absolute yaw error (rad) of (A, 4, 4) transforms vs clean ones."""
    d = se2_from_matrix(to_ego) - se2_from_matrix(clean)
    return np.stack([np.hypot(d[:, 0], d[:, 1]), np.abs(limit_period(d[:, 2]))], 1)


class PoseCorrectedDetector(nn.Module):
    """A trained detector evaluated with corrected poses (no new weights; evaluation only).

    ``forward(batch)`` corrects the poses, runs the wrapped model on the corrected batch and adds the pose
    messages to the output; ``postprocess`` is the wrapped model's. When the samples carry clean poses,
    :attr:`pose_stats` collects, per collaborator, ``(xy_before, yaw_before, xy_after, yaw_after)`` errors
    against them (a diagnostic; the correction never reads clean poses).
    """

    def __init__(self, *, model: nn.Module, config: PoseCorrectionConfig = PoseCorrectionConfig()) -> None:
        super().__init__()
        self.model = model
        self.config = config
        self.pose_stats: list[np.ndarray] = []

    @property
    def modalities(self) -> str:
        return getattr(self.model, "modalities", "both")

    def forward(self, batch: Batch) -> ModelOutput:
        fixed = correct_batch(self.model, batch, config=self.config)
        output = self.model(fixed.batch)
        output.messages = [list(m) + p for m, p in zip(output.messages, fixed.messages)]
        for s, res in zip(batch.samples, fixed.results):
            if s.num_agents > 1:
                clean = np.asarray(s.to_ego_clean, np.float64)
                before = pose_errors(np.asarray(s.to_ego, np.float64), clean)[1:]
                self.pose_stats.append(np.concatenate([before, pose_errors(res.to_ego, clean)[1:]], 1))
        return output

    def postprocess(self, output: ModelOutput, batch: Batch) -> list:
        return self.model.postprocess(output, batch)

    def loss(self, output: ModelOutput, batch: Batch):
        raise RuntimeError("pose correction is evaluation-only (training-free); train the wrapped model instead")

    def summary(self) -> dict[str, float | int]:
        """Mean pose errors before / after over the collaborators seen so far (empty without clean poses)."""
        if not self.pose_stats:
            return {}
        e = np.concatenate(self.pose_stats)
        return {"collaborators": int(len(e)), "xy_error_before_m": float(e[:, 0].mean()),
                "yaw_error_before_deg": float(np.degrees(e[:, 1].mean())), "xy_error_after_m": float(e[:, 2].mean()),
                "yaw_error_after_deg": float(np.degrees(e[:, 3].mean()))}


def pose_corrected(model: nn.Module, *, model_name: str,
                   config: PoseCorrectionConfig = PoseCorrectionConfig()) -> PoseCorrectedDetector:
    """``model`` wrapped for pose-corrected evaluation; :class:`ConfigError` when correction makes no sense."""
    collaboration = getattr(model, "collaboration", None)
    head = getattr(model, "head", None)
    if collaboration is None or not hasattr(model, "encode") or not hasattr(head, "decode_candidates"):
        raise ConfigError(f"--pose-correction: model {model_name!r} has no single-agent detection path "
                          "(encode + anchor head) to find the boxes the pose graph needs")
    if isinstance(collaboration, NoCollaboration):
        raise ConfigError(f"--pose-correction: model {model_name!r} collaborates with nobody (no_fusion): there "
                          "is no relative pose to correct")
    return PoseCorrectedDetector(model=model, config=config)
