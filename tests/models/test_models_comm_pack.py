"""send_cells / pack_to_ego: the one sending path of the dense, occupied, Where2comm and BM2CP communications
(When2com packs its kept agents with pack_to_ego)."""

from __future__ import annotations

import pytest
import torch

from bm2cp.models.comm.dense import DenseCommunication
from bm2cp.models.comm.message import pack_bev, pack_to_ego
from bm2cp.models.comm.occupied import OccupiedCommunication
from bm2cp.models.comm.preference import PreferenceCommunication
from bm2cp.models.comm.send import send_cells
from bm2cp.models.comm.where2comm import Where2commCommunication
from bm2cp.models.parts import AgentFeatures, BEVGridSpec, CellModality

GRID = BEVGridSpec(pc_range=(0.0, 0.0, -3.0, 4.0, 3.0, 1.0), voxel_size=(1.0, 1.0, 4.0))  # 3 x 4 cells


def _maps(agents: int, seed: int = 0):
    g = torch.Generator().manual_seed(seed)
    bev = torch.randn(agents, 5, GRID.ny, GRID.nx, generator=g, dtype=torch.float64)
    masks = (torch.rand(agents, 1, GRID.ny, GRID.nx, generator=g) > 0.5).double()
    to_ego = torch.randn(agents, 4, 4, generator=g, dtype=torch.float64)
    return bev, masks, to_ego


def _features(bev: torch.Tensor, valid: list[bool]) -> AgentFeatures:
    a = bev.shape[0]
    occupancy = torch.tensor(valid, dtype=bev.dtype).view(-1, 1, 1, 1).repeat(1, 1, GRID.ny, GRID.nx)
    return AgentFeatures(bev=bev, grid=GRID, valid=torch.tensor(valid), occupancy=occupancy,
                         modality=torch.full((a, 1, GRID.ny, GRID.nx), int(CellModality.HYBRID)))


def _same(m, ref) -> bool:
    return ((m.sender, m.receiver, m.kind, m.shape) == (ref.sender, ref.receiver, ref.kind, ref.shape)
            and torch.equal(m.values, ref.values) and torch.equal(m.transform, ref.transform)
            and (m.indices is None) == (ref.indices is None)
            and (m.indices is None or torch.equal(m.indices, ref.indices)))


def test_valid_collaborators_send_their_selection_in_order_and_invalid_ones_send_nothing():
    bev, masks, to_ego = _maps(6)
    record_len = torch.tensor([3, 1, 2])  # egos at rows 0, 3, 4
    valid = [True, True, False, True, True, True]
    out = send_cells(_features(bev, valid), record_len=record_len, to_ego=to_ego, selection=masks)
    # row 2 sends nothing; a lone ego gets nothing
    assert [[m.sender for m in s] for s in out.messages] == [[1], [], [1]]
    for m, row in zip([out.messages[0][0], out.messages[2][0]], [1, 5]):
        ref = pack_bev(sender=m.sender, receiver=0, features=bev[row], mask=masks[row], transform=to_ego[row].float())
        assert _same(m, ref) and m.is_sparse and m.transform.dtype == torch.float32
    assert out.mask.dtype == bev.dtype
    assert (out.mask[[0, 3, 4]] == 1).all() and (out.mask[2] == 0).all()
    assert torch.equal(out.mask[[1, 5]], masks[[1, 5]])


def test_no_selection_sends_whole_maps_and_bool_selections_are_accepted():
    bev, masks, to_ego = _maps(3)
    feats = _features(bev, [True, True, True])
    dense = send_cells(feats, record_len=torch.tensor([3]), to_ego=to_ego)
    assert [m.sender for m in dense.messages[0]] == [1, 2]
    assert all(not m.is_sparse and torch.equal(m.values, bev[m.sender]) for m in dense.messages[0])
    assert (dense.mask == 1).all() and dense.mask.is_contiguous()
    as_bool = send_cells(feats, record_len=torch.tensor([3]), to_ego=to_ego, selection=masks > 0)
    as_float = send_cells(feats, record_len=torch.tensor([3]), to_ego=to_ego, selection=masks)
    assert torch.equal(as_bool.mask, as_float.mask)
    assert all(_same(m, r) for m, r in zip(as_bool.messages[0], as_float.messages[0]))
    with pytest.raises(ValueError, match="selection"):
        send_cells(feats, record_len=torch.tensor([3]), to_ego=to_ego, selection=masks[:, :, :2])


@pytest.mark.parametrize("comm", [DenseCommunication(), OccupiedCommunication(), PreferenceCommunication(),
                                  Where2commCommunication(smooth_kernel=0)], ids=lambda c: type(c).__name__)
def test_every_communication_leaves_out_a_collaborator_without_features(comm):
    """An agent without the model's sensors has no data: it sends no message, not even an empty one."""
    bev = torch.ones(3, 2, GRID.ny, GRID.nx, dtype=torch.float64)
    bev[1] = 0.0
    conf = torch.full((3, 1, GRID.ny, GRID.nx), 0.9, dtype=torch.float64)
    out = comm.eval()(_features(bev, [True, False, True]), record_len=torch.tensor([3]),
                      to_ego=torch.eye(4, dtype=torch.float64).repeat(3, 1, 1), confidence=conf)
    (m2,) = out.messages[0]
    assert m2.sender == 2 and m2.num_value_elements == 2 * GRID.ny * GRID.nx
    assert (out.mask[1] == 0).all() and (out.mask[[0, 2]] == 1).all()


def test_pack_to_ego_follows_the_given_senders():
    bev, _, to_ego = _maps(5)
    msgs = pack_to_ego(bev=bev, to_ego=to_ego, start=2, senders=[4, 3])
    assert [m.sender for m in msgs] == [2, 1]
    assert torch.equal(msgs[0].values, bev[4]) and torch.equal(msgs[1].transform, to_ego[3].float())
    assert pack_to_ego(bev=bev, to_ego=to_ego, start=0, senders=[]) == []
