"""Sensor geometry: LiDAR returns lie on visible surfaces, depth agrees with LiDAR, boxes match silhouettes."""

import numpy as np

from bm2cp.geometry.poses import transform_points


def test_lidar_returns_lie_on_visible_surfaces(tiny_frames):
    sim, frames = tiny_frames
    sf = frames[0]
    scene = sf.truth.scene
    noise = sim.cfg.lidar.noise_std
    for a_idx, agent in enumerate(sf.frame.agents.values()):
        pts = agent.points
        assert pts is not None and len(pts) > 1000
        assert pts.dtype == np.float32 and 0.0 <= pts[:, 3].min() and pts[:, 3].max() <= 1.0
        world = transform_points(pts[:, :3].astype(np.float64), agent.lidar_pose)
        face = sf.truth.scans_face[a_idx]
        # On the surface: distance to the plane of the triangle the return came from is within range noise.
        n = scene.normals[face]
        v0 = scene.soup.vertices[scene.soup.faces[face, 0]]
        plane_dist = np.abs(np.einsum("ij,ij->i", n, world - v0))
        cos_inc = np.abs(np.einsum("ij,ij->i", n, (world - agent.lidar_pose[:3, 3]) /
                                   np.linalg.norm(world - agent.lidar_pose[:3, 3], axis=1, keepdims=True)))
        assert np.all(plane_dist <= 6 * noise * cos_inc + 1e-3)
        # Visible: re-casting along each return's ray finds nothing closer than the return (within noise).
        origin = agent.lidar_pose[:3, 3]
        d = world - origin
        r = np.linalg.norm(d, axis=1)
        hits = scene.cast(np.broadcast_to(origin, d.shape), d / r[:, None])
        assert np.all(hits.hit)
        assert np.all(np.abs(hits.t - r) <= 6 * noise + 1e-3)
        assert np.all(r <= sim.agents[a_idx].lidar.max_range + 6 * noise)


def test_lidar_never_sees_its_own_carrier(tiny_frames):
    _, frames = tiny_frames
    for sf in frames:
        for a_idx, carrier in enumerate(sf.truth.carrier_vehicle):
            if carrier >= 0:
                col = int(np.flatnonzero(sf.truth.ids == carrier)[0])
                assert sf.truth.lidar_hits[a_idx, col] == 0


def test_depth_image_agrees_with_lidar(tiny_frames):
    _, frames = tiny_frames
    checked = 0
    for agent in frames[0].frame.agents.values():
        for cam in agent.cameras:
            pts = transform_points(agent.points[:, :3].astype(np.float64), np.linalg.inv(cam.cam_to_lidar))
            front = pts[pts[:, 2] > 1.0]
            uv = front @ cam.intrinsic.T
            u = np.round(uv[:, 0] / uv[:, 2]).astype(int)
            v = np.round(uv[:, 1] / uv[:, 2]).astype(int)
            ok = (u >= 0) & (u < cam.width) & (v >= 0) & (v < cam.height)
            # A pixel covers a range of depths (a lot of them on the ground near the horizon): compare with the
            # span of the 3x3 neighbourhood around the pixel the point falls in.
            pad = np.pad(cam.depth, 1, mode="edge")
            win = np.lib.stride_tricks.sliding_window_view(pad, (3, 3))[v[ok], u[ok]].reshape(-1, 9)
            valid = (win > 0).all(axis=1)
            if valid.sum() < 50:
                continue
            z = front[ok, 2][valid]
            lo, hi = win[valid].min(axis=1), win[valid].max(axis=1)
            inside = (z >= lo * 0.98 - 0.05) & (z <= hi * 1.02 + 0.05)
            # Different viewpoints (LiDAR on the roof, camera on the bonnet) disagree at occlusion edges only.
            assert inside.mean() > 0.9
            centre = cam.depth[v[ok], u[ok]][valid]
            assert np.median(np.abs(centre - z) / z) < 0.03
            checked += 1
    assert checked >= 2


def test_box_centre_projects_inside_its_silhouette(tiny_frames):
    sim, frames = tiny_frames
    checked = 0
    for sf in frames:
        truth = sf.truth
        for a_idx, agent in enumerate(sf.frame.agents.values()):
            for cam, oid in zip(agent.cameras, truth.camera_object_ids[a_idx]):
                to_cam = np.linalg.inv(agent.lidar_pose @ cam.cam_to_lidar)
                centres = transform_points(truth.boxes_world[:, :3], to_cam)
                uv = centres @ cam.intrinsic.T
                with np.errstate(divide="ignore", invalid="ignore"):
                    u = np.round(uv[:, 0] / uv[:, 2])
                    v = np.round(uv[:, 1] / uv[:, 2])
                for k, vid in enumerate(truth.ids):
                    if centres[k, 2] < 2.0 or not (0 <= u[k] < cam.width and 0 <= v[k] < cam.height):
                        continue
                    pixels = int((oid == vid).sum())
                    if pixels < 40:
                        continue
                    at = oid[int(v[k]), int(u[k])]
                    # Either the centre pixel shows the vehicle, or something nearer hides the centre.
                    assert at == vid or cam.depth[int(v[k]), int(u[k])] < centres[k, 2]
                    checked += int(at == vid)
    assert checked >= 3


def test_intensity_follows_material_and_incidence(tiny_frames):
    from bm2cp.sim import meshes as M

    sim, frames = tiny_frames
    pts, face, rng = [], [], []
    for sf in frames:
        for a_idx, agent in enumerate(sf.frame.agents.values()):
            pts.append(transform_points(agent.points.astype(np.float64), agent.lidar_pose))
            face.append(sf.truth.scans_face[a_idx])
            rng.append(np.linalg.norm(agent.points[:, :2], axis=1))
    scene = frames[0].truth.scene  # static faces come first and are the same in every frame
    pts, face, rng = np.concatenate(pts), np.concatenate(face), np.concatenate(rng)
    road = scene.material[face] == M.ASPHALT
    white, yellow = sim.world.roads.markings(pts[road, :2])
    paint, plain = pts[road][white | yellow, 3], pts[road][~(white | yellow), 3]
    assert len(paint) > 20 and paint.mean() > 2.5 * plain.mean()
    # Road returns get weaker with range (more grazing incidence, attenuation); the roof hides the first ~5 m.
    plain_r = rng[road][~(white | yellow)]
    assert plain[plain_r < 15].mean() > 1.5 * plain[(plain_r > 25) & (plain_r < 45)].mean()
