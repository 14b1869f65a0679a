"""Spinning LiDAR model: ray pattern, Embree cast, range noise, CARLA-style dropout, intensity.

Intensity = reflectivity(material, paint) x |cos(incidence)| x exp(-attenuation x range), clipped to [0, 1]
(Lambertian return with CARLA's atmospheric attenuation). Points are returned in the LiDAR frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bm2cp.sim.config import LidarConfig
from bm2cp.sim.materials import surface_at
from bm2cp.sim.meshes import rotate
from bm2cp.sim.scene import FrameScene, OwnBody
from bm2cp.sim.world import StaticWorld


@dataclass
class LidarScan:
    """One sweep.

    Attributes:
        points: (N, 4) float32 x, y, z, intensity in the LiDAR frame.
        object_id: (N,) int64 id of the object each point lies on (vehicle id, or negative for scenery).
        face: (N,) int64 scene triangle of each point (for tests).
    """

    points: np.ndarray
    object_id: np.ndarray
    face: np.ndarray


def ray_directions(cfg: LidarConfig) -> np.ndarray:
    """(channels * steps, 3) unit directions in the LiDAR frame, channel-major."""
    elev = np.radians(np.linspace(cfg.fov_down, cfg.fov_up, cfg.channels))
    az = np.radians(np.arange(0.0, 360.0, cfg.azimuth_resolution))
    e, a = np.meshgrid(elev, az, indexing="ij")
    return np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], axis=-1).reshape(-1, 3)


def scan(*, scene: FrameScene, world: StaticWorld, cfg: LidarConfig, lidar_pose: np.ndarray, body: OwnBody | None,
         rng: np.random.Generator) -> LidarScan:
    """Cast one sweep from ``lidar_pose`` (LiDAR -> world) and turn hits into noisy points."""
    d_local = ray_directions(cfg)
    rot = lidar_pose[:3, :3]
    dirs = rotate(d_local, rot)
    origins = np.broadcast_to(lidar_pose[:3, 3], dirs.shape)
    owner = np.zeros(len(dirs), np.int64) if body is not None else None
    hits = scene.cast(origins, dirs, owner=owner, bodies=[body] if body is not None else None, drop_own=True,
                      max_t=cfg.max_range)
    keep = hits.hit & (hits.t >= cfg.min_range) & (hits.t <= cfg.max_range)
    idx = np.flatnonzero(keep)
    face = hits.face[idx]
    surf = surface_at(world, scene.material[face], scene.color[face], hits.points_at(idx), scene.normals[face])
    cos_inc = np.abs(np.einsum("ij,ij->i", scene.normals[face], dirs[idx]))
    rng_m = hits.t[idx]
    intensity = np.clip(surf.reflectivity * cos_inc * np.exp(-cfg.atmosphere_attenuation_rate * rng_m), 0.0, 1.0)
    p_drop = np.full(len(idx), cfg.dropoff_general_rate)
    low = intensity < cfg.dropoff_intensity_limit
    if cfg.dropoff_intensity_limit > 0:
        p_drop[low] = 1 - (1 - p_drop[low]) * (
            1 - cfg.dropoff_zero_intensity * (1 - intensity[low] / cfg.dropoff_intensity_limit))
    alive = rng.random(len(idx)) >= p_drop
    noisy = rng_m[alive] + rng.normal(0.0, cfg.noise_std, int(alive.sum()))
    pts = d_local[idx[alive]] * noisy[:, None]
    points = np.column_stack([pts, intensity[alive]]).astype(np.float32)
    return LidarScan(points=points, object_id=scene.object_id[face[alive]], face=face[alive])
