"""pack_collaborators / pack_to_ego: the collaborators' bev messages to their ego, shared by the dense, occupied,
Where2comm, When2com and BM2CP communications."""

from __future__ import annotations

import torch

from bm2cp.models.comm.message import pack_bev, pack_collaborators, pack_to_ego
from bm2cp.models.comm.preference import PreferenceCommunication
from bm2cp.models.parts import AgentFeatures, BEVGridSpec, CellModality

GRID = BEVGridSpec(pc_range=(0.0, 0.0, -3.0, 4.0, 3.0, 1.0), voxel_size=(1.0, 1.0, 4.0))  # 3 x 4 cells


def _maps(agents: int, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    bev = torch.randn(agents, 5, GRID.ny, GRID.nx, generator=g, dtype=torch.float64)
    masks = (torch.rand(agents, 1, GRID.ny, GRID.nx, generator=g) > 0.5).double()
    to_ego = torch.randn(agents, 4, 4, generator=g, dtype=torch.float64)
    return bev, masks, to_ego


def _same(m, ref) -> bool:
    return ((m.sender, m.receiver, m.kind, m.shape) == (ref.sender, ref.receiver, ref.kind, ref.shape)
            and torch.equal(m.values, ref.values) and torch.equal(m.transform, ref.transform)
            and (m.indices is None) == (ref.indices is None)
            and (m.indices is None or torch.equal(m.indices, ref.indices)))


def test_collaborators_send_in_order_with_their_sample_index():
    bev, masks, to_ego = _maps(6)
    record_len = torch.tensor([3, 1, 2])  # egos at rows 0, 3, 4
    sends = torch.tensor([True, True, False, True, True, True])
    out = pack_collaborators(bev=bev, to_ego=to_ego, record_len=record_len, sends=sends, masks=masks)
    assert [[m.sender for m in s] for s in out] == [[1], [], [1]]  # row 2 does not send; a lone ego gets nothing
    for m, row in zip([out[0][0], out[2][0]], [1, 5]):
        ref = pack_bev(sender=m.sender, receiver=0, features=bev[row], mask=masks[row], transform=to_ego[row].float())
        assert _same(m, ref) and m.is_sparse
    every = pack_collaborators(bev=bev, to_ego=to_ego, record_len=record_len, sends=None)
    assert [[m.sender for m in s] for s in every] == [[1, 2], [], [1]]
    assert all(not m.is_sparse and torch.equal(m.values, bev[start + m.sender])
               for start, s in zip([0, 3, 4], every) for m in s)


def test_transform_is_float32_and_masks_select_cells():
    bev, masks, to_ego = _maps(3)
    (m1, m2), = pack_collaborators(bev=bev, to_ego=to_ego, record_len=torch.tensor([3]), sends=None, masks=masks)
    assert m1.transform.dtype == torch.float32 and torch.equal(m1.transform, to_ego[1].float())
    assert m1.indices.tolist() == torch.nonzero(masks[1].reshape(-1) > 0).reshape(-1).tolist()
    assert m2.num_value_elements == 5 * int(masks[2].sum())


def test_pack_to_ego_follows_the_given_senders():
    bev, _, to_ego = _maps(5)
    msgs = pack_to_ego(bev=bev, to_ego=to_ego, start=2, senders=[4, 3])
    assert [m.sender for m in msgs] == [2, 1]
    assert torch.equal(msgs[0].values, bev[4]) and torch.equal(msgs[1].transform, to_ego[3].float())
    assert pack_to_ego(bev=bev, to_ego=to_ego, start=0, senders=[]) == []


def test_preference_invalid_collaborator_sends_an_empty_message():
    """BM2CP packs every collaborator: one without features has an empty mask, so its message carries nothing
    (counted as 0), and its transform is float32 like every other communication's."""
    a = 3
    modality = torch.full((a, 1, GRID.ny, GRID.nx), int(CellModality.HYBRID))
    feats = AgentFeatures(bev=torch.ones(a, 2, GRID.ny, GRID.nx, dtype=torch.float64), grid=GRID,
                          valid=torch.tensor([True, False, True]),
                          occupancy=torch.ones(a, 1, GRID.ny, GRID.nx, dtype=torch.float64), modality=modality)
    conf = torch.full((a, 1, GRID.ny, GRID.nx), 0.9, dtype=torch.float64)
    out = PreferenceCommunication()(feats, record_len=torch.tensor([3]), to_ego=torch.eye(4, dtype=torch.float64)
                                    .repeat(a, 1, 1), confidence=conf)
    (m1, m2), = out.messages
    assert (m1.sender, m1.num_elements, m1.num_bytes) == (1, 0, 0)
    assert (m2.sender, m2.num_value_elements) == (2, 2 * GRID.ny * GRID.nx)
    assert m1.transform.dtype == m2.transform.dtype == torch.float32
