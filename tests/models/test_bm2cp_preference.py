import pytest
import torch

from bm2cp.models.comm.preference import PreferenceCommunication
from bm2cp.models.parts import AgentFeatures, BEVGridSpec, CellModality

GRID = BEVGridSpec(pc_range=(0.0, 0.0, -3.0, 3.0, 2.0, 1.0), voxel_size=(1.0, 1.0, 4.0))  # 2 x 3 cells
H_, L, C_, N_ = (int(c) for c in (CellModality.HYBRID, CellModality.LIDAR, CellModality.CAMERA, CellModality.NORMAL))


def _features(modality, channels=3):
    a = modality.shape[0]
    return AgentFeatures(
        bev=torch.arange(a * channels * 6, dtype=torch.float32).view(a, channels, 2, 3),
        grid=GRID, valid=torch.ones(a, dtype=torch.bool), occupancy=(modality > 0).float(), modality=modality,
    )


def test_preference_map_thresholds_and_the_no_hybrid_rule():
    comm = PreferenceCommunication()
    modality = torch.tensor([[[H_, L, C_], [N_, H_, L]], [[L, C_, N_], [L, L, C_]]]).view(2, 1, 2, 3)
    thr = comm.preference_map(modality, (2, 1, 2, 3), torch.device("cpu"))
    assert thr[0, 0].tolist() == [[0.0, 0.5, 0.5], [0.5, 0.0, 0.5]]
    assert thr[1, 0].tolist() == [[0.5] * 3] * 2  # no hybrid cell -> uniformly 0.5
    custom = PreferenceCommunication(lidar_threshold=0.3, camera_threshold=0.7, normal_threshold=0.9,
                                     no_hybrid_threshold=0.6)
    thr = custom.preference_map(modality, (2, 1, 2, 3), torch.device("cpu"))
    assert torch.allclose(thr[0, 0], torch.tensor([[0.0, 0.3, 0.7], [0.9, 0.0, 0.3]]))
    assert torch.allclose(thr[1], torch.full((1, 2, 3), 0.6))


def test_mask_and_sparse_messages():
    comm = PreferenceCommunication()
    # Sample 0: ego + 1 collaborator; sample 1: ego + 1 collaborator (without hybrid cells).
    modality = torch.tensor([[[L] * 3] * 2, [[H_, L, C_], [N_, L, L]], [[L] * 3] * 2, [[L, C_, N_], [L, L, L]]])
    modality = modality.view(4, 1, 2, 3)
    conf = torch.tensor([[0.1] * 6, [0.01, 0.6, 0.4, 0.9, 0.5, 0.7], [0.2] * 6, [0.51, 0.9, 0.2, 0.1, 0.3, 0.6]])
    conf = conf.view(4, 1, 2, 3)
    feats = _features(modality)
    out = comm(feats, record_len=torch.tensor([2, 2]), to_ego=torch.eye(4).repeat(4, 1, 1), confidence=conf)
    assert out.mask[0].sum() == 6 and out.mask[2].sum() == 6  # the ego keeps its whole map
    # Agent 1: hybrid cell 0 (0.01 > 0), 0.6 > 0.5, 0.9 > 0.5 (normal), 0.7 > 0.5; 0.4 and 0.5 stay home.
    assert out.mask[1, 0].reshape(-1).tolist() == [1.0, 1.0, 0.0, 1.0, 0.0, 1.0]
    assert out.mask[3, 0].reshape(-1).tolist() == [1.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    (m0,), (m1,) = out.messages
    assert (m0.sender, m0.receiver, m0.kind) == (1, 0, "bev")
    assert m0.indices.tolist() == [0, 1, 3, 5]
    assert torch.equal(m0.values, feats.bev[1].reshape(3, 6).t()[[0, 1, 3, 5]])
    assert m0.num_value_elements == 12 and m0.num_elements == 16 and m0.num_bytes == 12 * 4 + 4 * 8
    assert m1.indices.tolist() == [0, 1, 5]


def test_random_topk_in_training_the_mask_at_evaluation():
    """``train_selection="random_topk"``: in training each agent sends its K most important cells (K random), not
    the preference mask; at evaluation the preference mask as by default."""
    modality = torch.tensor([[[L] * 3] * 2, [[H_, L, C_], [N_, L, L]]]).view(2, 1, 2, 3)
    conf = torch.tensor([[0.1] * 6, [0.01, 0.6, 0.4, 0.9, 0.5, 0.7]]).view(2, 1, 2, 3)
    args = dict(record_len=torch.tensor([2]), to_ego=torch.eye(4).repeat(2, 1, 1), confidence=conf)
    default = PreferenceCommunication().eval()(_features(modality), **args).mask
    comm = PreferenceCommunication(train_selection="random_topk")
    assert torch.equal(comm.eval()(_features(modality), **args).mask, default)
    comm.train()
    seen = set()
    for seed in range(20):
        torch.manual_seed(seed)
        sent = comm(_features(modality), **args).mask[1, 0].reshape(-1)
        k = int(sent.sum())
        order = torch.argsort(conf[1].reshape(-1), descending=True)
        assert sent[order[:k]].tolist() == [1.0] * k and sent[order[k:]].sum() == 0  # the top k, nothing else
        seen.add(k)
    assert len(seen) >= 3  # K varies
    with pytest.raises(ValueError, match="train_selection"):
        PreferenceCommunication(train_selection="all")


def test_importance_gradient_reaches_the_map_only_when_asked():
    """``importance_gradient="head"``: the importance head trains on a detached map (no gradient into what the
    backbone made); ``backbone`` (default): the map gets the gradient too. The selection is the same."""
    from bm2cp.models.comm.importance import ImportanceHead

    modality = torch.tensor([[[L] * 3] * 2, [[H_, L, C_], [N_, L, L]]]).view(2, 1, 2, 3)
    args = dict(record_len=torch.tensor([2]), to_ego=torch.eye(4).repeat(2, 1, 1), confidence=None)
    masks = {}
    for mode in ("backbone", "head"):
        torch.manual_seed(0)
        comm = PreferenceCommunication(importance=ImportanceHead(channels=3), importance_gradient=mode)
        feats = _features(modality)
        bev = feats.bev.clone().requires_grad_(True)
        out = comm(AgentFeatures(bev=bev, grid=feats.grid, valid=feats.valid, occupancy=feats.occupancy,
                                 modality=modality), **args)
        out.importance.sum().backward()
        head_grad = comm.importance.net[0].weight.grad
        assert head_grad is not None and head_grad.abs().sum() > 0
        assert (bev.grad is not None and bev.grad.abs().sum() > 0) == (mode == "backbone")
        masks[mode] = out.mask
    assert torch.equal(masks["backbone"], masks["head"])
    with pytest.raises(ValueError, match="importance_gradient"):
        PreferenceCommunication(importance_gradient="none")
