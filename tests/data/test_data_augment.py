import numpy as np
import pytest
from data_fakes import agent, frame, world_boxes

from bm2cp.data.augment import (AugmentConfig, Augmenter, apply_augmentation, sample_augmentation,
                                similarity_matrix, transform_boxes_similarity)
from bm2cp.data.cooperative import CooperativeConfig, CooperativeSampleBuilder
from bm2cp.errors import ConfigError
from bm2cp.geometry.boxes import boxes_to_corners, points_in_boxes
from bm2cp.geometry.poses import relative_transform

G_CASES = [dict(flip=False, rotation=0.7, scale=1.0), dict(flip=True, rotation=0.0, scale=1.0),
           dict(flip=True, rotation=-2.5, scale=1.05), dict(flip=False, rotation=1.2, scale=0.93)]


def near_corner_points(boxes: np.ndarray) -> np.ndarray:
    """Points just inside every corner of every box (a strict containment probe), (N * 8, 3)."""
    c = boxes_to_corners(boxes)
    return (boxes[:, None, :3] + 0.98 * (c - boxes[:, None, :3])).reshape(-1, 3)


def sample_with_boxes():
    world = world_boxes(n=16, seed=5, spread=35.0)
    a = [agent(0, 0, 0, 0.1, world=world, n_cameras=2), agent(1, 15, -6, 0.8, world=world, n_cameras=1)]
    s = CooperativeSampleBuilder(config=CooperativeConfig(noise_xy_std=0.3, noise_yaw_std=0.3)).build(frame(a))
    assert len(s.gt_boxes) > 3 and len(s.agents[1].boxes) > 3
    return s


@pytest.mark.parametrize("gcase", G_CASES)
def test_points_and_boxes_stay_inside_each_other(gcase):
    s = sample_with_boxes()
    g = similarity_matrix(**gcase)
    out = apply_augmentation(s, g)
    for before, after in zip(s.agents, out.agents):  # own frame, own boxes
        probe = near_corner_points(before.boxes)
        probe_after = probe @ g[:3, :3].T + g[:3, 3]
        inside = points_in_boxes(probe_after, after.boxes)
        assert inside[np.arange(len(probe)), np.repeat(np.arange(len(before.boxes)), 8)].all()
        # Augmented points are G of the old ones (float32 precision).
        np.testing.assert_allclose(after.points[:, :3], before.points[:, :3] @ g[:3, :3].T + g[:3, 3], atol=1e-4)
        np.testing.assert_array_equal(after.points[:, 3], before.points[:, 3])
    # GT in the ego frame: points near the GT corners stay inside the augmented GT.
    probe = near_corner_points(s.gt_boxes) @ g[:3, :3].T + g[:3, 3]
    inside = points_in_boxes(probe, out.gt_boxes)
    assert inside[np.arange(len(probe)), np.repeat(np.arange(len(s.gt_boxes)), 8)].all()
    np.testing.assert_allclose(boxes_to_corners(out.gt_boxes).reshape(-1, 3)[:, :2].min(0),
                               (boxes_to_corners(s.gt_boxes).reshape(-1, 3) @ g[:3, :3].T + g[:3, 3])[:, :2].min(0),
                               atol=1e-9)


@pytest.mark.parametrize("gcase", G_CASES)
def test_collaborator_point_in_ego_frame_is_g_of_before(gcase):
    s = sample_with_boxes()
    g = similarity_matrix(**gcase)
    out = apply_augmentation(s, g)
    p = np.column_stack([s.agents[1].points[:, :3].astype(np.float64), np.ones(len(s.agents[1].points))])
    p_aug = np.column_stack([out.agents[1].points[:, :3].astype(np.float64), np.ones(len(p))])
    for t_before, t_after in ((s.to_ego[1], out.to_ego[1]), (s.to_ego_clean[1], out.to_ego_clean[1])):
        np.testing.assert_allclose((p_aug @ t_after.T)[:, :3], (p @ t_before.T @ g.T)[:, :3], atol=1e-4)
    # Poses stay consistent with the pairwise transforms; G is recorded.
    np.testing.assert_allclose(relative_transform(out.agents[1].lidar_pose, out.agents[0].lidar_pose),
                               out.to_ego_clean[1], atol=1e-9)
    np.testing.assert_allclose(out.augmentation, g)
    # A collaborator's own box, seen in the ego frame, lands where G puts it.
    box = s.agents[1].boxes[:1]
    pts = near_corner_points(box)
    ego_pts = (np.column_stack([pts, np.ones(8)]) @ s.to_ego_clean[1].T)[:, :3]
    ego_pts_aug = ego_pts @ g[:3, :3].T + g[:3, 3]
    own_aug = np.column_stack([pts @ g[:3, :3].T + g[:3, 3], np.ones(8)]) @ out.to_ego_clean[1].T
    np.testing.assert_allclose(own_aug[:, :3], ego_pts_aug, atol=1e-9)


@pytest.mark.parametrize("gcase", G_CASES)
def test_camera_projection_unchanged(gcase):
    s = sample_with_boxes()
    g = similarity_matrix(**gcase)
    out = apply_augmentation(s, g)
    for before, after in zip(s.agents[0].cameras, out.agents[0].cameras):
        np.testing.assert_array_equal(before.image, after.image)
        x = np.array([[12.0, 3.0, -0.5, 1.0], [-5.0, 9.0, 0.2, 1.0]])  # LiDAR frame before augmentation
        cam_b = x @ np.linalg.inv(before.cam_to_lidar).T
        cam_a = (x @ g.T) @ np.linalg.inv(after.cam_to_lidar).T
        np.testing.assert_allclose(cam_a, cam_b, atol=1e-9)  # same camera coordinates, hence pixels and depth


def test_box_rule_flip_rotation_scale():
    boxes = np.array([[10.0, 2.0, -1.0, 4.0, 2.0, 1.5, 0.3]])
    f = transform_boxes_similarity(boxes, similarity_matrix(flip=True, rotation=0.0, scale=1.0))
    np.testing.assert_allclose(f, [[10.0, -2.0, -1.0, 4.0, 2.0, 1.5, -0.3]], atol=1e-12)
    r = transform_boxes_similarity(boxes, similarity_matrix(flip=False, rotation=np.pi / 2, scale=2.0))
    np.testing.assert_allclose(r, [[-4.0, 20.0, -2.0, 8.0, 4.0, 3.0, 0.3 + np.pi / 2]], atol=1e-12)
    assert transform_boxes_similarity(np.zeros((0, 7)), np.eye(4)).shape == (0, 7)


def test_sampling_is_seeded_and_within_ranges():
    cfg = AugmentConfig(flip_prob=0.5, rotation_deg=30.0, scale_range=(0.9, 1.1))
    gs = [sample_augmentation(cfg, np.random.default_rng(i)) for i in range(200)]
    np.testing.assert_array_equal(gs[7], sample_augmentation(cfg, np.random.default_rng(7)))
    dets = np.array([np.linalg.det(g[:3, :3]) for g in gs])
    scales = np.cbrt(np.abs(dets))
    assert scales.min() >= 0.9 - 1e-12 and scales.max() <= 1.1 + 1e-12
    assert 60 < (dets < 0).sum() < 140  # about half flipped
    for g in gs:
        lin = g[:3, :3] / np.cbrt(abs(np.linalg.det(g[:3, :3])))
        np.testing.assert_allclose(lin @ lin.T, np.eye(3), atol=1e-12)
        np.testing.assert_allclose(g[:3, 2], [0, 0, lin[2, 2] * np.cbrt(abs(np.linalg.det(g[:3, :3])))])
        assert lin[2, 2] == pytest.approx(1.0)  # z stays up
    yaw = np.array([np.arctan2(g[1, 0], g[0, 0]) for g in gs])  # first column = s (cos, sin)
    assert np.abs(np.degrees(yaw)).max() <= 30.0 + 1e-9
    with pytest.raises(ConfigError):
        AugmentConfig(scale_range=(1.1, 0.9))
    with pytest.raises(ConfigError):
        AugmentConfig(flip_prob=2.0)


def test_input_not_modified_and_agent_without_points():
    s = sample_with_boxes()
    s.agents[1].points = None
    pts0 = s.agents[0].points.copy()
    out = Augmenter(config=AugmentConfig())(s, np.random.default_rng(1))
    np.testing.assert_array_equal(s.agents[0].points, pts0)
    assert out.agents[1].points is None and np.allclose(s.augmentation, np.eye(4))
