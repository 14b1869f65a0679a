"""A tiny detector and an in-memory cooperative dataset for the engine tests (no reader, no zoo).

The detector follows the engine's model contract (``forward -> .messages``, ``loss -> LossOutput``,
``postprocess -> Detections``): per agent, a linear layer + ReLU averaged over its points; collaborators send
that vector to the ego as a dense one-cell BEV message; the ego fuses by max and a head regresses K boxes and
scores. Dropout exercises the RNG states of exact resume.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import nn
from torch.utils.data import Dataset

from bm2cp.data.collate import Collator
from bm2cp.data.sample import Batch, CooperativeSample
from bm2cp.data.types import AgentFrame
from bm2cp.engine.builders import Components
from bm2cp.engine.experiment import ExperimentConfig
from bm2cp.models.comm.message import Message
from bm2cp.models.parts import Detections, LossOutput


@dataclass
class TinyOutput:
    preds: torch.Tensor  # (B, K, 8) boxes + score logit
    messages: list[list[Message]]


class TinyDetector(nn.Module):
    modalities = "lidar"

    def __init__(self, *, k: int = 3, hidden: int = 16, dropout: float = 0.2) -> None:
        super().__init__()
        self.k = k
        self.encoder = nn.Linear(4, hidden)
        self.drop = nn.Dropout(dropout)
        self.head = nn.Linear(hidden, k * 8)

    def forward(self, batch: Batch) -> TinyOutput:
        hidden = self.encoder.out_features
        feats = []
        for p in batch.points:
            if p is None or len(p) == 0:
                feats.append(self.encoder.weight.new_zeros(hidden))
            else:
                feats.append(torch.relu(self.encoder(p)).mean(0))
        f = torch.stack(feats)
        fused, messages, start = [], [], 0
        for n in batch.record_len.tolist():
            fused.append(f[start:start + n].amax(0))
            messages.append([Message(sender=i, receiver=0, kind="bev", values=f[start + i].view(hidden, 1, 1))
                             for i in range(1, n)])
            start += n
        preds = self.head(self.drop(torch.stack(fused))).view(-1, self.k, 8)
        return TinyOutput(preds=preds, messages=messages)

    def loss(self, output: TinyOutput, batch: Batch) -> LossOutput:
        box_terms, cls_terms = [], []
        for b, gt in enumerate(batch.gt_boxes):
            m = min(len(gt), self.k)
            target = torch.zeros(self.k, device=gt.device)
            target[:m] = 1.0
            cls_terms.append(nn.functional.binary_cross_entropy_with_logits(output.preds[b, :, 7], target))
            box_terms.append(nn.functional.smooth_l1_loss(output.preds[b, :m, :7], gt[:m]) if m
                             else output.preds.new_zeros(()))
        box, cls = torch.stack(box_terms).mean(), torch.stack(cls_terms).mean()
        return LossOutput(total=box + cls, terms={"box": float(box.detach()), "cls": float(cls.detach())})

    def postprocess(self, output: TinyOutput, batch: Batch) -> list[Detections]:
        out = []
        for p in output.preds:
            scores = torch.sigmoid(p[:, 7])
            order = torch.argsort(scores, descending=True)
            boxes = p[order, :7].clone()
            boxes[:, 3:6] = boxes[:, 3:6].abs() + 0.1
            out.append(Detections(boxes=boxes, scores=scores[order]))
        return out


def make_sample(rng: np.random.Generator, index: int) -> CooperativeSample:
    n_agents = int(rng.integers(1, 4))
    agents = []
    for a in range(n_agents):
        pts = rng.normal(size=(int(rng.integers(5, 30)), 4)).astype(np.float32)
        agents.append(AgentFrame(agent_id=a, lidar_pose=np.eye(4), points=pts, cameras=None))
    m = int(rng.integers(0, 4))
    gt = np.concatenate([rng.uniform(-10, 10, size=(m, 3)), rng.uniform(1, 4, size=(m, 3)),
                         rng.uniform(-3, 3, size=(m, 1))], axis=1)
    to_ego = np.tile(np.eye(4), (n_agents, 1, 1))
    return CooperativeSample(scenario=f"scene{index // 4}", timestamp=index % 4, ego_id=0, agents=agents,
                             to_ego=to_ego, to_ego_clean=to_ego.copy(), gt_boxes=gt, gt_ids=np.arange(m))


class TinyDataset(Dataset):
    def __init__(self, n: int, seed: int) -> None:
        rng = np.random.default_rng(seed)
        self.samples = [make_sample(rng, i) for i in range(n)]

    def __len__(self) -> int:
        return len(self.samples)

    def __getitem__(self, index: int) -> CooperativeSample:
        return self.samples[index]


def tiny_factory(cfg: ExperimentConfig, *, dropout: float = 0.2, n_train: int = 12, n_val: int = 5) -> Components:
    return Components(model=TinyDetector(dropout=dropout), model_name=cfg.model.name,
                      train_set=TinyDataset(n_train, 1), val_set=TinyDataset(n_val, 2), collate=Collator())


def tiny_config(optim: dict | None = None, **run) -> ExperimentConfig:
    from bm2cp.config import config_from_dict

    data = {"name": "tiny", "model": {"name": "tiny"},
            "optim": {"lr": 0.01, "epochs": 3, "batch_size": 2, "milestones": [2], **(optim or {})},
            "run": {"progress": False, "tensorboard": False, "log_interval": 1, "device": "cpu", **run}}
    return config_from_dict(ExperimentConfig, data, "<tiny>")


def read_metrics(run_dir) -> list[dict]:
    import json
    from pathlib import Path

    return [json.loads(line) for line in (Path(run_dir) / "metrics.jsonl").read_text().splitlines() if line.strip()]
