"""The per-agent context a collaborative fusion reads (V2X-ViT): ``collate`` carries each agent's
infrastructure flag and the sample's time delay (collaborators only), and ``Batch`` defaults and moves them."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from bm2cp.data.collate import collate
from bm2cp.data.sample import Batch, CooperativeSample
from bm2cp.data.types import AgentFrame


def _sample(infra: list[bool], delay: int) -> CooperativeSample:
    agents = [AgentFrame(agent_id=i, lidar_pose=np.eye(4), points=np.zeros((3, 4), np.float32), cameras=None,
                         is_infrastructure=flag) for i, flag in enumerate(infra)]
    n = len(agents)
    return CooperativeSample(scenario="s", timestamp=0, ego_id=0, agents=agents, to_ego=np.tile(np.eye(4), (n, 1, 1)),
                             to_ego_clean=np.tile(np.eye(4), (n, 1, 1)), gt_boxes=np.zeros((0, 7)),
                             gt_ids=np.zeros(0, np.int64), time_delay=delay)


def test_collate_carries_infrastructure_flags_and_collaborator_delays():
    b = collate([_sample([False, True], 2), _sample([False, False, True], 0), _sample([False], 3)])
    assert b.is_infrastructure.tolist() == [False, True, False, False, True, False]
    assert b.time_delay.tolist() == [0, 2, 0, 0, 0, 0] and b.time_delay.dtype == torch.int64
    moved = b.to("cpu")
    assert torch.equal(moved.is_infrastructure, b.is_infrastructure) and torch.equal(moved.time_delay, b.time_delay)


def test_batch_defaults_to_vehicles_without_delay_and_checks_shapes():
    kw = dict(record_len=torch.tensor([2]), to_ego=torch.eye(4).repeat(2, 1, 1), points=[None, None], cameras=None,
              has_lidar=torch.zeros(2, dtype=torch.bool), has_camera=torch.zeros(2, dtype=torch.bool), gt_boxes=[])
    b = Batch(**kw)
    assert b.is_infrastructure.tolist() == [False, False] and b.time_delay.tolist() == [0, 0]
    with pytest.raises(ValueError, match="time_delay"):
        Batch(**kw, time_delay=torch.zeros(3, dtype=torch.int64))
