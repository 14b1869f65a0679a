import pickle

import numpy as np
import pytest
import torch
from data_fakes import FakeReader, agent, frame, moving_scenario
from torch.utils.data import DataLoader

from bm2cp.data.augment import AugmentConfig
from bm2cp.data.collate import Collator, collate
from bm2cp.data.cooperative import CooperativeConfig
from bm2cp.data.dataset import CooperativeDataset, SampleError
from bm2cp.data.sample import Batch, CooperativeSample


def reader(**kw) -> FakeReader:
    return FakeReader(moving_scenario(4, scenario="a", n_cameras=2) + moving_scenario(3, scenario="b"), **kw)


def dataset(**kw) -> CooperativeDataset:
    args = dict(reader=reader(), split="train", config=CooperativeConfig())
    args.update(kw)
    return CooperativeDataset(**args)


def test_items_in_eval_mode_are_fixed_and_reproducible():
    ds = dataset()
    assert len(ds) == 7
    s = ds[5]
    assert isinstance(s, CooperativeSample) and (s.scenario, s.timestamp) == ("b", 11)
    assert s.ego_id == 0 and s.time_delay == 0 and np.allclose(s.augmentation, np.eye(4))
    np.testing.assert_array_equal(ds[5].gt_boxes, s.gt_boxes)
    assert ds[-1].timestamp == 12
    with pytest.raises(IndexError):
        ds[7]


def test_training_draws_random_ego_and_augmentation_per_item_and_epoch():
    ds = dataset(training=True, augment=AugmentConfig(), seed=4)
    egos = [ds[i].ego_id for i in range(len(ds))]
    assert set(egos) > {0} and set(egos) <= {0, 1, 2}
    assert egos == [ds[i].ego_id for i in range(len(ds))]  # seeded by (seed, epoch, item)
    g0 = ds[0].augmentation
    assert not np.allclose(g0, np.eye(4))
    ds.set_epoch(1)
    assert not np.allclose(ds[0].augmentation, g0)
    # Augmentation is never applied at test time.
    assert np.allclose(dataset(augment=AugmentConfig())[0].augmentation, np.eye(4))


def test_delay_uses_earlier_frame_clamped_at_scenario_start():
    ds = dataset(config=CooperativeConfig(time_delay=2))
    s = ds[3]  # scenario a, fourth frame (t index 3)
    assert s.time_delay == 2
    assert np.all(s.agents[0].points[:, 3] == np.float32(0.3))
    assert all(np.all(a.points[:, 3] == np.float32(0.1)) for a in s.agents[1:])
    assert ds[0].time_delay == 0 and ds[1].time_delay == 1 and ds[4].time_delay == 0  # b starts again
    assert all(np.all(a.points[:, 3] == 0.0) for a in ds[1].agents[1:])
    ds.reader.loads.clear()
    ds[0]
    assert ds.reader.loads == [("a", 10)]  # clamped: the current frame is reused, not read twice


def test_modalities_and_image_resize():
    r = reader()
    ds = CooperativeDataset(reader=r, split="train", config=CooperativeConfig(), modalities="lidar")
    assert all(a.cameras is None and a.points is not None for a in ds[0].agents)
    ds = CooperativeDataset(reader=r, split="train", config=CooperativeConfig(), modalities="camera",
                            image_hw=(30, 40))
    s = ds[0]
    assert all(a.points is None for a in s.agents)
    view = s.agents[0].cameras[0]
    assert view.image.shape == (30, 40, 3)
    orig = r.frames[("train", "a", 10)].agents[0].cameras[0]
    np.testing.assert_allclose(view.intrinsic[0, 0], orig.intrinsic[0, 0] / 2)
    with pytest.raises(ValueError, match="modalities"):
        CooperativeDataset(reader=r, split="train", config=CooperativeConfig(), modalities="radar")


def test_error_names_the_frame_also_from_a_worker():
    ds = dataset(reader=reader(fail_at=("a", 12)))
    with pytest.raises(SampleError, match=r"scenario 'a', frame 12 \(item 2\).*corrupt point cloud") as info:
        ds[2]
    assert isinstance(info.value.__cause__, ValueError)
    loader = DataLoader(ds, batch_size=1, num_workers=1, collate_fn=Collator(), sampler=[2])
    with pytest.raises(SampleError, match=r"scenario 'a', frame 12"):
        next(iter(loader))


def test_collate_shapes_and_validity():
    ds = dataset(image_hw=(30, 40))
    samples = [ds[0], ds[5]]  # scenario a: agents 0, 1 with 2 cameras, 2 with none; b: 1 camera each, 2 none
    b = collate(samples)
    assert isinstance(b, Batch) and b.batch_size == 2
    a_tot = sum(s.num_agents for s in samples)
    assert b.record_len.tolist() == [s.num_agents for s in samples] and b.record_len.dtype == torch.int64
    assert b.to_ego.shape == (a_tot, 4, 4) and b.to_ego.dtype == torch.float32
    np.testing.assert_allclose(b.to_ego[3].numpy(), samples[1].to_ego[0], atol=1e-6)
    assert len(b.points) == a_tot and all(p.dtype == torch.float32 and p.shape[1] == 4 for p in b.points)
    cams = b.cameras
    assert cams.images.shape == (a_tot, 2, 3, 30, 40) and cams.images.dtype == torch.float32
    assert cams.intrinsics.shape == (a_tot, 2, 3, 3) and cams.cam_to_lidar.shape == (a_tot, 2, 4, 4)
    n_cams = [len(a.cameras or []) for s in samples for a in s.agents]
    expected_valid = torch.tensor([[j < n for j in range(2)] for n in n_cams])
    assert torch.equal(cams.valid, expected_valid)
    assert (cams.images[~cams.valid] == 0).all() and (cams.images[cams.valid].abs().sum((1, 2, 3)) > 0).all()
    assert torch.equal(cams.intrinsics[~cams.valid], torch.eye(3).expand(int((~cams.valid).sum()), 3, 3))
    v = samples[0].agents[0].cameras[1]
    np.testing.assert_allclose(cams.intrinsics[0, 1].numpy(), v.intrinsic, rtol=1e-6)
    np.testing.assert_allclose(cams.cam_to_lidar[0, 1].numpy(), v.cam_to_lidar, atol=1e-6)
    assert torch.equal(b.has_camera, torch.tensor([n > 0 for n in n_cams]))
    assert b.has_lidar.all()
    assert [g.shape[0] for g in b.gt_boxes] == [len(s.gt_boxes) for s in samples]
    assert all(g.dtype == torch.float32 and g.shape[1] == 7 for g in b.gt_boxes)
    assert b.samples == samples
    moved = b.to("cpu")
    assert moved.cameras.images.shape == cams.images.shape


def test_collate_resizes_mixed_sizes_and_handles_no_points_no_gt_no_camera():
    big = agent(0, 0, 0, n_points=0, n_cameras=1, cam_hw=(120, 160))
    small = agent(1, 10, 0, n_points=-1, n_cameras=1, cam_hw=(60, 80))
    s = dataset(reader=FakeReader([frame([big, small])]))[0]
    assert s.gt_boxes.shape == (0, 7)
    b = collate([s], image_hw=(60, 80))
    assert b.cameras.images.shape == (2, 1, 3, 60, 80)
    np.testing.assert_allclose(b.cameras.intrinsics[0, 0, 0, 0].item(), big.cameras[0].intrinsic[0, 0] / 2)
    assert b.points[0].shape == (0, 4) and b.points[1] is None
    assert b.has_lidar.tolist() == [True, False] and b.gt_boxes[0].shape == (0, 7)
    lidar_only = dataset(modalities="lidar")
    assert collate([lidar_only[0], lidar_only[1]]).cameras is None
    with pytest.raises(ValueError):
        collate([])


def test_dataloader_with_two_workers_matches_single_process():
    ds = dataset(image_hw=(30, 40), training=True, augment=AugmentConfig(),
                 config=CooperativeConfig(noise_xy_std=0.2, noise_yaw_std=0.2))
    clone = pickle.loads(pickle.dumps(ds))
    np.testing.assert_array_equal(clone[3].to_ego, ds[3].to_ego)
    collator = pickle.loads(pickle.dumps(Collator(image_hw=(30, 40))))
    loader = DataLoader(ds, batch_size=2, num_workers=2, collate_fn=collator, shuffle=False)
    batches = list(loader)
    assert [b.batch_size for b in batches] == [2, 2, 2, 1]
    for k, b in enumerate(batches):
        ref = collate([ds[i] for i in range(2 * k, min(2 * k + 2, len(ds)))], image_hw=(30, 40))
        assert torch.equal(b.record_len, ref.record_len) and torch.equal(b.to_ego, ref.to_ego)
        assert all(torch.equal(p, q) for p, q in zip(b.points, ref.points))
        assert torch.equal(b.cameras.images, ref.cameras.images)
        assert all(torch.equal(g, h) for g, h in zip(b.gt_boxes, ref.gt_boxes))
