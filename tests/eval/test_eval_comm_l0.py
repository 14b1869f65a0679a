"""The L0 count (non-zero sent values, the paper's Comm) next to values, elements and bytes."""

from __future__ import annotations

import math

import numpy as np
import torch

from bm2cp.engine.inference import FrameResult, _pack, _unpack
from bm2cp.eval.evaluator import DetectionEvaluator
from bm2cp.eval.predictions import FramePredictions, load_predictions, save_predictions
from bm2cp.models.comm.message import Message, pack_bev, total_nonzero


def test_message_counts_non_zero_values_only():
    values = torch.tensor([[0.0, 1.5, 0.0], [2.0, 0.0, 0.0]]).reshape(3, 2)  # 2 of 6 non-zero
    dense = Message(sender=1, receiver=0, kind="bev", values=values.t().reshape(2, 3, 1))
    assert dense.num_value_elements == 6 and dense.num_nonzero == 2 and dense.num_elements == 6
    features = torch.zeros(4, 2, 3)
    features[0, 0, 0], features[2, 1, 2] = 3.0, -1.0  # two non-zero values (one negative), in two cells
    mask = torch.zeros(1, 2, 3)
    mask[0, 0, 0] = mask[0, 0, 1] = mask[0, 1, 2] = 1.0  # three cells sent, one all zeros
    sparse = pack_bev(sender=1, receiver=0, features=features, mask=mask)
    assert sparse.num_value_elements == 12 and sparse.num_nonzero == 2
    assert sparse.num_elements == 15  # indices are numbers sent, but not feature values
    assert total_nonzero([dense, sparse]) == 4
    empty = pack_bev(sender=1, receiver=0, features=features, mask=torch.zeros(1, 2, 3))
    assert empty.num_nonzero == 0


def test_evaluator_reports_log2_l0_beside_the_other_volumes():
    ev = DetectionEvaluator()
    box = np.array([[0.0, 0.0, 0.0, 4.0, 2.0, 1.5, 0.0]])
    ev.process(box, np.array([0.9]), box, num_elements=1000, num_bytes=4000, num_nonzero=300)
    ev.process(box, np.array([0.9]), box, num_elements=3000, num_bytes=12000, num_nonzero=500)
    r = ev.evaluate()
    assert r.mean_nonzero == 400 and math.isclose(r.comm_log2_l0, math.log2(400))
    assert math.isclose(r.comm_log2, math.log2(2000))  # the values + indices volume is kept
    comm = r.to_dict()["communication"]
    assert comm["log2_l0"] == r.comm_log2_l0 and comm["mean_nonzero"] == 400 and comm["mean_elements"] == 2000
    assert DetectionEvaluator().evaluate().comm_log2_l0 is None


def test_frames_and_predictions_keep_the_l0_count(tmp_path):
    frame = FrameResult(index=3, scenario="s", timestamp=7, ego_id=1, boxes=np.zeros((0, 7), np.float32),
                        scores=np.zeros(0, np.float32), gt_boxes=np.zeros((0, 7), np.float32), num_elements=90,
                        num_value_elements=80, num_nonzero=37, num_bytes=400, num_messages=2)
    (back,) = _unpack(_pack([frame]).numpy())
    assert back.num_nonzero == 37 and back.num_value_elements == 80 and back.num_bytes == 400
    path = tmp_path / "p.npz"
    save_predictions(path, [FramePredictions(frame_id="a", pred_boxes=np.zeros((0, 7)), pred_scores=np.zeros(0),
                                             gt_boxes=np.zeros((0, 7)), num_elements=90.0, num_nonzero=37.0)])
    assert load_predictions(path).frames[0].num_nonzero == 37.0
    # A file written before the count existed loads with the count unmeasured.
    with np.load(path, allow_pickle=False) as npz:
        old = {k: npz[k] for k in npz.files if k != "num_nonzero"}
    np.savez(tmp_path / "old.npz", **old)
    assert load_predictions(tmp_path / "old.npz").frames[0].num_nonzero is None
