"""GT range filter after augmentation, the range that covers every augmentation, and sensor drop-out."""

import dataclasses
import math

import numpy as np
import pytest
from data_fakes import FakeReader, agent, frame, moving_scenario

from bm2cp.data.augment import AugmentConfig, covering_range, similarity_matrix, transform_boxes_similarity
from bm2cp.data.cooperative import LITE_PC_RANGE, CooperativeConfig, CooperativeSampleBuilder
from bm2cp.data.dataset import CooperativeDataset
from bm2cp.data.sensors import SensorDropoutConfig, drop_sensors
from bm2cp.errors import ConfigError
from bm2cp.geometry.boxes import boxes_in_range, boxes_to_corners


def test_covering_range_holds_the_preimage_of_every_augmentation():
    """Points drawn inside pc_range, mapped back through many G of the config (extremes included), stay inside
    the covering range; and the range is tight: each bound is reached by some G."""
    cfg = AugmentConfig(flip_prob=0.5, rotation_deg=45.0, scale_range=(0.95, 1.05))
    r = covering_range(LITE_PC_RANGE, cfg)
    lo, hi = np.array(r[:3]), np.array(r[3:])
    x0, y0, z0, x1, y1, z1 = LITE_PC_RANGE
    corners = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])
    reached = np.zeros((2, 3), bool)
    for flip in (False, True):
        for theta in np.linspace(-45.0, 45.0, 181):
            for scale in (0.95, 1.0, 1.05):
                g = similarity_matrix(flip=flip, rotation=math.radians(theta), scale=scale)
                back = (corners - g[:3, 3]) @ np.linalg.inv(g[:3, :3]).T
                assert (back >= lo - 1e-9).all() and (back <= hi + 1e-9).all()
                reached[0] |= np.isclose(back.min(0), lo, atol=1e-6)
                reached[1] |= np.isclose(back.max(0), hi, atol=1e-6)
    assert reached.all()
    # No augmentation: the range itself.
    none = AugmentConfig(flip_prob=0.0, rotation_deg=0.0, scale_range=(1.0, 1.0))
    np.testing.assert_allclose(covering_range(LITE_PC_RANGE, none), LITE_PC_RANGE)


def _edge_scenario() -> FakeReader:
    """An ego at the origin with boxes near the grid's corners and just outside its short sides: a 45-degree
    rotation moves some into the grid and some out."""
    boxes = np.array([[48.0, 22.0, -1.0, 4.0, 1.8, 1.5, 0.0], [-48.0, -22.0, -1.0, 4.0, 1.8, 1.5, 0.3],
                      [0.0, 33.0, -1.0, 4.0, 1.8, 1.5, 0.0], [0.0, -34.0, -1.0, 4.0, 1.8, 1.5, 1.0],
                      [20.0, 5.0, -1.0, 4.0, 1.8, 1.5, 0.5], [30.0, -35.0, -1.0, 4.0, 1.8, 1.5, 0.0]])
    world = (boxes, np.arange(100, 100 + len(boxes), dtype=np.int64))
    ego = agent(0, 0.0, 0.0, world=world, n_cameras=0)
    ego = dataclasses.replace(ego, lidar_pose=np.eye(4))  # ego frame = world frame
    ego.boxes[:] = boxes
    return FakeReader([frame([ego], timestamp=t) for t in range(6)])


def test_training_labels_are_the_augmented_boxes_inside_the_grid():
    """Every box whose 8 corners lie in pc_range after the augmentation is labelled, and no other: the labels
    equal the unfiltered GT, augmented, then filtered (before the fix the filter came first: boxes rotated into
    the grid had no label and boxes rotated out kept theirs)."""
    r = _edge_scenario()
    cfg = CooperativeConfig(random_ego_in_training=False)
    ds = CooperativeDataset(reader=r, split="train", config=cfg, augment=AugmentConfig(rotation_deg=45.0),
                            training=True, seed=1)
    all_boxes = r.frames[("train", "s0", 0)].agents[0].boxes
    changed = 0
    for epoch in range(4):
        ds.set_epoch(epoch)
        for i in range(len(ds)):
            s = ds[i]
            moved = transform_boxes_similarity(all_boxes, s.augmentation)
            want = np.flatnonzero(boxes_in_range(moved, np.array(LITE_PC_RANGE), mode="all_corners"))
            assert s.gt_ids.tolist() == (100 + want).tolist()
            np.testing.assert_allclose(s.gt_boxes, moved[want], atol=1e-9)
            corners = boxes_to_corners(s.gt_boxes)
            assert (corners[..., :2] >= np.array(LITE_PC_RANGE[:2]) - 1e-9).all()
            assert (corners[..., :2] <= np.array(LITE_PC_RANGE[3:5]) + 1e-9).all()
            before = boxes_in_range(all_boxes, np.array(LITE_PC_RANGE), mode="all_corners")
            changed += int(set(want.tolist()) != set(np.flatnonzero(before).tolist()))
    assert changed > 0  # the scenario does move boxes across the grid's edge


def test_test_time_gt_is_unchanged():
    """Without augmentation the dataset's GT is the builder's pc_range GT (test behaviour kept)."""
    r = FakeReader(moving_scenario(3))
    cfg = CooperativeConfig()
    ds = CooperativeDataset(reader=r, split="train", config=cfg)
    builder = CooperativeSampleBuilder(config=cfg)
    for i in range(len(ds)):
        ref = builder.build(r.frames[("train", "s0", 10 + i)])
        np.testing.assert_array_equal(ds[i].gt_ids, ref.gt_ids)
        np.testing.assert_array_equal(ds[i].gt_boxes, ref.gt_boxes)
    assert ds.gt_range == cfg.pc_range


# -- sensor drop-out ----------------------------------------------------------------------------------------


def test_drop_sensors_never_both_and_respects_the_ego_choice():
    agents = [agent(k, 5.0 * k, 0.0, n_cameras=1) for k in range(4)]
    cfg = SensorDropoutConfig(lidar_prob=0.3, camera_prob=0.4, include_ego=False)
    out = drop_sensors(agents, cfg, [0.1, 0.1, 0.5, 0.9])
    assert out[0] is agents[0]  # the ego is kept
    assert out[1].points is None and out[1].cameras is not None
    assert out[2].points is not None and out[2].cameras is None
    assert out[3] is agents[3]
    with_ego = drop_sensors(agents, dataclasses.replace(cfg, include_ego=True), [0.1, 0.9, 0.9, 0.9])
    assert with_ego[0].points is None and with_ego[0].cameras is not None
    lidar_only = [agent(0, 0.0, 0.0, n_cameras=0)]
    assert drop_sensors(lidar_only, SensorDropoutConfig(lidar_prob=1.0), [0.0])[0].points is not None
    assert agents[1].points is not None  # inputs untouched
    with pytest.raises(ValueError, match="one draw per agent"):
        drop_sensors(agents, cfg, [0.1])


@pytest.mark.parametrize("kw, key", [(dict(lidar_prob=1.2), "lidar_prob"), (dict(camera_prob=-0.1), "camera_prob"),
                                     (dict(lidar_prob=0.6, camera_prob=0.6), "exceeds 1")])
def test_dropout_config_is_checked(kw, key):
    with pytest.raises(ConfigError, match=key):
        SensorDropoutConfig(**kw)


def test_dataset_dropout_only_in_training_with_its_own_stream():
    r = FakeReader(moving_scenario(4, n_cameras=1))
    drop = SensorDropoutConfig(lidar_prob=0.4, camera_prob=0.4)
    kw = dict(reader=r, split="train", config=CooperativeConfig(), augment=AugmentConfig(), seed=2)
    plain = CooperativeDataset(training=True, **kw)
    dropped = CooperativeDataset(training=True, sensor_dropout=drop, **kw)
    test = CooperativeDataset(training=False, sensor_dropout=drop, **kw)
    lost = 0
    for epoch in range(3):
        plain.set_epoch(epoch)
        dropped.set_epoch(epoch)
        for i in range(len(plain)):
            a, b = plain[i], dropped[i]
            # Ego, augmentation and GT draws are unchanged by the drop-out stream.
            assert a.ego_id == b.ego_id
            np.testing.assert_array_equal(a.augmentation, b.augmentation)
            np.testing.assert_array_equal(a.gt_ids, b.gt_ids)
            for x, y in zip(a.agents, b.agents):
                assert y.has_lidar or y.has_camera
                if x.has_lidar and x.has_camera:
                    lost += int(not y.has_lidar) + int(not y.has_camera)
                else:
                    assert (y.has_lidar, y.has_camera) == (x.has_lidar, x.has_camera)
            assert [d.agent_id for d in dropped[i].agents] == [d.agent_id for d in b.agents]
            assert [(d.has_lidar, d.has_camera) for d in dropped[i].agents] == \
                [(d.has_lidar, d.has_camera) for d in b.agents]  # reproducible
    assert lost > 0
    clean = CooperativeDataset(training=False, **kw)
    for i in range(len(test)):  # no drop-out at test time
        assert [(x.has_lidar, x.has_camera) for x in test[i].agents] == \
            [(x.has_lidar, x.has_camera) for x in clean[i].agents]
