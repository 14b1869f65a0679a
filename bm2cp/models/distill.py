"""DiscoNet's knowledge distillation (Li et al., NeurIPS 2021, Sec. 3.3): a frozen early-fusion teacher's BEV
map supervises the student's fused ego map, cell by cell.

Teacher ([BM], the authors' BM2CP release github.com/byzhaoAI/BM2CP: ``point_pillar_disconet_teacher.py``,
``tools/train_w_kd.py``): the same PointPillars network
trained first as early fusion (the zoo's ``early``, run ``lite-early``), on the point clouds of the *same*
agents as the student's sample, merged in the ego frame with the *clean* poses (``samples[b].to_ego_clean``,
augmentation applied; the shared ``to_ego`` when the batch carries no samples), as [BM]'s teacher dataset
stacks them. Its map is the one its head reads, (B, C, ny, nx) on the ego grid: the student's fused map
(:attr:`ModelOutput.fused`) is on that grid in that frame, so the alignment is a check that grid and channels
agree, no resampling.

Loss ([BM] ``point_pillar_disconet_loss.py``): ``weight * mean_cells KL(softmax_c(T) || softmax_c(S))``, the
KL summed over channels at each cell and averaged over the B * ny * nx cells; [BM]'s ``nn.KLDivLoss`` mean
over elements is this divided by C (see :class:`~bm2cp.models.config.DistillConfig` for the weight). Only the
fused feature is distilled (the original also distils decoder layers, which our head has none of).

Frozen teacher. It is loaded on first use (training only: a student checkpoint evaluates without the teacher
file) from its checkpoint (a run folder, a checkpoint, or packaged weights named ``pretrained:<name>``: the lite
experiments' default is ``pretrained:lite-early``, :mod:`bm2cp.pretrained`), rebuilt from the config stored in
it (its ``imports:`` imported first), and held outside the module tree: it is in
neither ``parameters()`` (so never in the optimiser) nor ``state_dict()`` (the student's checkpoint holds the
student only), and ``student.train()`` does not reach it; it stays in eval mode (BatchNorm running statistics,
test-time pillar limits) with ``requires_grad`` off and runs under ``no_grad``. It follows the student's
device at each call. Loading it draws nothing from the global RNG, so a resumed run keeps its random stream.
"""

from __future__ import annotations

from pathlib import Path

import torch
import torch.nn.functional as F
import yaml

from bm2cp.data.sample import Batch
from bm2cp.errors import BM2CPError, ConfigError
from bm2cp.models.collaboration import EarlyFusion
from bm2cp.models.comm.exchange import exchange_points
from bm2cp.models.parts import AuxiliaryLoss, BEVGridSpec, ModelOutput

TEACHER_KEY = "model.params.distill.teacher"


def clean_to_ego(batch: Batch) -> torch.Tensor:
    """(A_tot, 4, 4) float32 agent -> ego transforms from the clean poses of ``batch.samples`` (the shared
    ``batch.to_ego`` when the batch carries no samples)."""
    if len(batch.samples) != batch.batch_size:
        return batch.to_ego.float()
    rows = [torch.as_tensor(s.to_ego_clean, dtype=torch.float32).reshape(-1, 4, 4) for s in batch.samples]
    return torch.cat(rows).to(batch.to_ego.device)


def cell_kl(student: torch.Tensor, teacher: torch.Tensor) -> torch.Tensor:
    """(B, C, H, W) maps -> scalar mean over cells of ``KL(softmax_c(teacher) || softmax_c(student))``."""
    kl = F.kl_div(F.log_softmax(student, dim=1), F.log_softmax(teacher, dim=1), reduction="none", log_target=True)
    return kl.sum(dim=1).mean()


def load_teacher(path: str, *, grid: BEVGridSpec, channels: int) -> torch.nn.Module:
    """The frozen early-fusion detector of ``path`` (a run folder, a checkpoint or ``pretrained:<name>``),
    checked to produce (C, ny, nx) maps on the student's head ``grid``; every problem is a one-line
    :class:`ConfigError` naming the key."""
    from bm2cp.engine.checkpoint import load_model_weights, read_model_metadata, resolve_checkpoint
    from bm2cp.models.zoo import build_model  # the zoo builds the student too: imported here, not at the top
    from bm2cp.plugins import import_modules
    from bm2cp.pretrained import is_reference, resolve_reference

    if not path:
        raise ConfigError(f"{TEACHER_KEY}: DiscoNet's student trains against an early-fusion teacher; train it "
                          f"first (bm2cp train lite-early --out runs/early) and set {TEACHER_KEY}=runs/early")
    try:
        if not is_reference(path) and not Path(path).exists():
            raise ConfigError(f"{TEACHER_KEY}: {path}: no such run folder or checkpoint; DiscoNet's student trains "
                              "against an early-fusion teacher: train it first with the student's data and "
                              f"model.params (e.g. bm2cp train full-early-opv2v --out {path}), or point {TEACHER_KEY} "
                              "at its run folder (at the lite scale: pretrained:lite-early, the packaged weights)")
        weights, _ = resolve_checkpoint(resolve_reference(path))
        meta = read_model_metadata(weights)
        stored = yaml.safe_load(meta.get("config", "")) or {}
        section = stored.get("model", {}) if isinstance(stored, dict) else {}
        if not isinstance(section, dict) or "name" not in section:
            raise ConfigError(f"{weights}: holds no training config to rebuild the teacher from")
        imports = stored.get("imports") or []
        import_modules(imports if isinstance(imports, list) else [imports], where=f"{weights} (stored config): imports")
        with torch.random.fork_rng(devices=[]):  # its random init is overwritten: keep the student's RNG stream
            teacher = build_model(section["name"], section.get("params") or {})
        if not isinstance(getattr(teacher, "collaboration", None), EarlyFusion):
            raise ConfigError(f"{weights}: a {section['name']!r} model, not an early-fusion detector")
        head_grid, c = teacher.head.grid, teacher.ego_backbone.out_channels
        if head_grid != grid or c != channels:
            raise ConfigError(f"{weights}: its maps ({c} channels on {head_grid}) are not the student's "
                              f"({channels} channels on {grid}); train the teacher with the student's model.params")
        load_model_weights(teacher, weights, model_name=section["name"])
    except BM2CPError as exc:
        message = str(exc)
        raise ConfigError(message if message.startswith(TEACHER_KEY) else f"{TEACHER_KEY}: {message}") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{TEACHER_KEY}: {path}: unreadable stored config ({exc})".replace("\n", " ")) from None
    teacher.eval()
    for p in teacher.parameters():
        p.requires_grad_(False)
    return teacher


class DistillationLoss(AuxiliaryLoss):
    """``{"distill": weight * mean_cells KL(softmax_c(T) || softmax_c(S))}`` with T the frozen teacher's map
    of the batch and S ``output.fused`` (module docstring).

    Args:
        teacher: the teacher's run folder / checkpoint (``distill.teacher``), loaded on first use; or the
            teacher model itself (tests), frozen here.
        weight: lambda on the per-cell KL (``distill.weight``).
        grid, channels: the student's fused map (its head grid and channel count), checked against the teacher.
    """

    def __init__(self, *, teacher: str | torch.nn.Module, weight: float, grid: BEVGridSpec, channels: int) -> None:
        super().__init__()
        self.source = teacher if isinstance(teacher, str) else ""
        self.weight, self.grid, self.channels = float(weight), grid, int(channels)
        # A list keeps the teacher out of the module tree (no parameters, state_dict or train() propagation).
        self._held: list[torch.nn.Module] = []
        if not isinstance(teacher, str):
            teacher.eval()
            for p in teacher.parameters():
                p.requires_grad_(False)
            self._held.append(teacher)

    @property
    def teacher(self) -> torch.nn.Module:
        """The frozen teacher, loaded from :attr:`source` on first use."""
        if not self._held:
            self._held.append(load_teacher(self.source, grid=self.grid, channels=self.channels))
        return self._held[0]

    @torch.no_grad()
    def teacher_map(self, batch: Batch) -> torch.Tensor:
        """(B, C, ny, nx) the teacher's map of ``batch``: the agents' points merged with the clean poses."""
        teacher = self.teacher
        device = batch.record_len.device
        if next(teacher.parameters()).device != device:
            teacher.to(device)
        teacher.eval()  # whatever a caller did to it
        merged, _ = exchange_points(batch.points, batch.record_len, clean_to_ego(batch), teacher.lidar_encoder.grid)
        feats, _ = teacher.encode(merged, None)
        return teacher.ego_backbone(feats).bev

    def forward(self, output: ModelOutput, batch: Batch) -> dict[str, torch.Tensor]:
        if output.fused is None:
            raise ValueError("distillation needs the student's fused map (ModelOutput.fused): an intermediate fusion")
        target = self.teacher_map(batch)
        if target.shape != output.fused.shape:
            raise ValueError(f"teacher map {tuple(target.shape)} does not match the fused map "
                             f"{tuple(output.fused.shape)}")
        return {"distill": self.weight * cell_kl(output.fused, target.to(output.fused.dtype))}


__all__ = ["DistillationLoss", "TEACHER_KEY", "cell_kl", "clean_to_ego", "load_teacher"]
