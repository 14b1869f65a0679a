"""End to end through the real OPV2V writer and reader: files on disk -> samples -> batches."""

import numpy as np
import torch
from data_fakes import moving_scenario
from torch.utils.data import DataLoader

from bm2cp.data.collate import Collator
from bm2cp.data.cooperative import CooperativeConfig, CooperativeSampleBuilder
from bm2cp.data.dataset import CooperativeDataset
from bm2cp.data.opv2v import OPV2VReader, OPV2VWriter


def test_opv2v_files_to_batches(tmp_path):
    frames = moving_scenario(3, scenario="2021_08_16_22_26_54", n_cameras=2)
    writer = OPV2VWriter(tmp_path, pcd_encoding="binary", intensity_field="intensity")
    for f in frames:
        writer.write_frame(f)
    cfg = CooperativeConfig(time_delay=1, noise_xy_std=0.2, noise_yaw_std=0.2)
    ds = CooperativeDataset(reader=OPV2VReader(tmp_path), split="train", config=cfg, image_hw=(30, 40))
    assert len(ds) == 3
    s = ds[2]
    ref = CooperativeSampleBuilder(config=cfg).build(frames[2], delayed_frame=frames[1])
    assert [a.agent_id for a in s.agents] == [a.agent_id for a in ref.agents] == [0, 1, 2]
    np.testing.assert_array_equal(s.gt_ids, ref.gt_ids)
    np.testing.assert_allclose(s.gt_boxes, ref.gt_boxes, atol=1e-5)
    np.testing.assert_allclose(s.to_ego, ref.to_ego, atol=1e-6)
    np.testing.assert_allclose(s.to_ego_clean, ref.to_ego_clean, atol=1e-6)
    assert np.allclose(s.agents[0].points[:, 3], 0.2) and all(np.allclose(a.points[:, 3], 0.1) for a in s.agents[1:])
    np.testing.assert_allclose(s.agents[1].cameras[1].cam_to_lidar, ref.agents[1].cameras[1].cam_to_lidar, atol=1e-6)

    batches = list(DataLoader(ds, batch_size=2, num_workers=2, collate_fn=Collator(image_hw=(30, 40))))
    assert [b.batch_size for b in batches] == [2, 1]
    b = batches[1]
    assert b.cameras.images.shape == (3, 2, 3, 30, 40)
    assert torch.equal(b.cameras.valid, torch.tensor([[True, True], [True, True], [False, False]]))
    np.testing.assert_allclose(b.gt_boxes[0].numpy(), ref.gt_boxes, atol=1e-5)
