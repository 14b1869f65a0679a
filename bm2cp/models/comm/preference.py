"""BM2CP modality-guided communication (paper Sec. 3.4): preference map, confidence mask, sparse messages.

1. *Preference map* ``T``: each BEV cell gets the threshold of its preferred voxel category
   (hybrid > LiDAR > camera > normal, :mod:`bm2cp.models.fusion.modal_categories`): 0 for hybrid cells (always
   sent: ``sigmoid > 0``), 0.5 for the others (configurable per category). An agent without any hybrid cell
   (a missing camera or LiDAR, or no overlap) uses ``no_hybrid_threshold`` (0.5) uniformly (paper appendix B.3).
2. *Importance* ``f_cls(F_i)``: by default the communication's own :class:`ImportanceHead` on the agent's BEV,
   a calibrated object probability (:mod:`bm2cp.models.comm.importance` says why the detection head's
   focal-loss scores are not one). Without a head (``importance=None``) it is the detection head's sigmoid
   confidence, max over anchors, given by the detector as ``confidence`` (the release's choice).
3. *Binary mask* ``M = importance > T``; a collaborator sends only the masked cells, as an explicit sparse
   ``"bev"`` :class:`Message` (cell indices ``iy * nx + ix`` and their (K, C) features in its own frame, with its
   shared sender -> ego transform). The ego uses its whole map and sends nothing to itself; a collaborator
   without features (neither of the model's sensors) sends nothing (:func:`~bm2cp.models.comm.send.send_cells`).

The mask is a hard selection in training and testing alike by default (``train_selection="mask"``; the release's
"even agents send everything" left over from Where2comm is not reproduced); gradients flow through the sent
values, not the selection. ``train_selection="random_topk"`` trains on Where2comm's selection instead (each
collaborator's K most important cells, K uniform over all sparsities,
:func:`~bm2cp.models.comm.where2comm.random_topk_selection`) and keeps the preference mask for evaluation: a
choice the paper does not make, for a fusion that would otherwise see few collaborator cells in training (an
agent without hybrid cells sends only cells of importance above 0.5).

``importance_gradient`` says where the importance loss's gradient goes: ``backbone`` (default) into the map
the head reads too, so the shared backbone (in the multi-scale model: its stages, deblocks and shrink header,
through the sender's side pass) also learns the GT footprint beside detection; ``head``: the map is detached,
only the head learns to read it. The paper trains its ``f_cls`` with the detector; the choice is ours.
"""

from __future__ import annotations

from typing import Literal, get_args

import torch

from bm2cp.models.comm.importance import ImportanceHead
from bm2cp.models.comm.send import send_cells
from bm2cp.models.comm.where2comm import random_topk_selection
from bm2cp.models.parts import AgentFeatures, CellModality, CommOutput, Communication

#: What a collaborator sends in training (module docstring).
TrainSelection = Literal["mask", "random_topk"]
TRAIN_SELECTIONS: tuple[str, ...] = get_args(TrainSelection)
#: What the importance loss trains (module docstring).
ImportanceGradient = Literal["backbone", "head"]
IMPORTANCE_GRADIENTS: tuple[str, ...] = get_args(ImportanceGradient)


class PreferenceCommunication(Communication):
    """Send the cells whose confidence exceeds their modality's preference threshold.

    Args:
        importance: the importance head (its logits are returned in :attr:`CommOutput.importance` for its
            loss); ``None`` reads the detector's ``confidence`` instead.
        hybrid_threshold, lidar_threshold, camera_threshold, normal_threshold: per-category thresholds.
        no_hybrid_threshold: uniform threshold of an agent with no hybrid cell.
        train_selection: ``mask`` (the preference mask in training too) or ``random_topk`` (module docstring).
        importance_gradient: ``backbone`` (the head's map receives the importance gradient) or ``head`` (the
            map is detached; module docstring).
    """

    def __init__(
        self,
        *,
        importance: ImportanceHead | None = None,
        hybrid_threshold: float = 0.0,
        lidar_threshold: float = 0.5,
        camera_threshold: float = 0.5,
        normal_threshold: float = 0.5,
        no_hybrid_threshold: float = 0.5,
        train_selection: TrainSelection = "mask",
        importance_gradient: ImportanceGradient = "backbone",
    ) -> None:
        super().__init__()
        if train_selection not in TRAIN_SELECTIONS:
            raise ValueError(f"train_selection must be one of {TRAIN_SELECTIONS}, got {train_selection!r}")
        if importance_gradient not in IMPORTANCE_GRADIENTS:
            raise ValueError(f"importance_gradient must be one of {IMPORTANCE_GRADIENTS}, got {importance_gradient!r}")
        self.train_selection = train_selection
        self.importance_gradient = importance_gradient
        self.importance = importance
        self.needs_confidence = importance is None
        self.reads_maps = importance is not None  # its own head scores the maps
        by_category = {
            CellModality.NORMAL: normal_threshold,
            CellModality.CAMERA: camera_threshold,
            CellModality.LIDAR: lidar_threshold,
            CellModality.HYBRID: hybrid_threshold,
        }
        table = torch.tensor([float(by_category[c]) for c in sorted(CellModality)], dtype=torch.float32)
        self.register_buffer("table", table, persistent=False)
        self.no_hybrid_threshold = float(no_hybrid_threshold)

    def preference_map(self, modality: torch.Tensor | None, shape: tuple[int, ...], device: torch.device) -> torch.Tensor:
        """(A, 1, ny, nx) thresholds from the cells' preferred categories (``modality``, int64, same shape).

        Without modality information every cell is treated as an agent without hybrid cells.
        """
        if modality is None:
            return torch.full(shape, self.no_hybrid_threshold, device=device)
        thr = self.table.to(device)[modality.long()]
        has_hybrid = (modality == int(CellModality.HYBRID)).flatten(1).any(dim=1)
        return torch.where(has_hybrid.view(-1, 1, 1, 1), thr, torch.full_like(thr, self.no_hybrid_threshold))

    def forward(
        self,
        features: AgentFeatures,
        *,
        record_len: torch.Tensor,
        to_ego: torch.Tensor,
        confidence: torch.Tensor | None,
    ) -> CommOutput:
        bev = features.bev
        a, _, ny, nx = bev.shape
        logits = None
        if self.importance is not None:
            logits = self.importance(bev if self.importance_gradient == "backbone" else bev.detach())
            confidence = torch.sigmoid(logits)
        if confidence is None:
            raise ValueError("BM2CP communication needs the per-agent confidence map (needs_confidence=True)")
        if tuple(confidence.shape) != (a, 1, ny, nx):
            raise ValueError(f"confidence {tuple(confidence.shape)} does not match features {(a, 1, ny, nx)}")
        modality = features.modality
        if modality is not None and tuple(modality.shape) != (a, 1, ny, nx):
            raise ValueError(f"modality {tuple(modality.shape)} does not match features {(a, 1, ny, nx)}")
        if self.training and self.train_selection == "random_topk":
            selection = random_topk_selection(confidence.detach())
        else:
            selection = confidence.detach() > self.preference_map(modality, (a, 1, ny, nx), bev.device)
        return send_cells(features, record_len=record_len, to_ego=to_ego, selection=selection, importance=logits)
