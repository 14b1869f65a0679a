"""Pinhole cameras: mount poses, intrinsics, and a ray-traced shaded RGB image plus GT depth per camera.

Pixel (row j, column i) is the ray through image point (u, v) = (i, j) of the intrinsic (principal point at
(W/2, H/2), as in OPV2V), so projecting a point with the intrinsic and rounding gives its pixel. Depth is the
distance along the camera z axis (OpenCV), 0 where the ray meets the sky or a surface farther than 255 m (the
uint16 depth PNG holds depth x 256). Shading: sun (Lambert, shadow rays for lit camera hits only) plus
hemispheric sky ambient, sky reflections and sun highlights on glossy surfaces (paint, glass, windows), haze
with distance, a sky gradient with sun glow, gamma 2.2 and sensor noise. All cameras of one agent are cast as one
batch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bm2cp.sim.config import CameraConfig, RenderConfig
from bm2cp.sim.materials import surface_at
from bm2cp.sim.meshes import dot3, rotate
from bm2cp.sim.scene import FrameScene, OwnBody
from bm2cp.sim.world import StaticWorld

#: OpenCV camera axes (x right, y down, z forward) expressed in a mount frame (x forward, y left, z up).
CV_TO_MOUNT = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
MAX_DEPTH = 255.0
CHUNK = 1 << 17  # rays per cast-and-shade chunk


def intrinsic_of(cfg: CameraConfig) -> np.ndarray:
    return np.array([[cfg.focal, 0.0, cfg.width / 2], [0.0, cfg.focal, cfg.height / 2], [0.0, 0.0, 1.0]])


def camera_to_mount(cfg: CameraConfig) -> np.ndarray:
    """4x4 OpenCV camera -> mount frame (vehicle body, or RSU LiDAR frame), from yaw (CCW) and pitch (down)."""
    yaw, pitch = np.radians(cfg.yaw), np.radians(cfg.pitch)
    rz = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1.0]])
    ry = np.array([[np.cos(pitch), 0, np.sin(pitch)], [0, 1.0, 0], [-np.sin(pitch), 0, np.cos(pitch)]])
    m = np.eye(4)
    m[:3, :3] = rz @ ry @ CV_TO_MOUNT
    m[:3, 3] = (cfg.x, cfg.y, cfg.z)
    return m


@dataclass
class Render:
    """One camera's output: image (H, W, 3) uint8, depth (H, W) float32 metres, object id per pixel (H, W):
    the vehicle id where a vehicle is seen, negative for scenery and sky."""

    image: np.ndarray
    depth: np.ndarray
    object_id: np.ndarray


@dataclass
class CameraRays:
    """Unit ray directions of a camera set in their own OpenCV frames, computed once per rig.

    Attributes:
        dirs: per camera (H*W, 3) float32, row-major pixels; z: per camera (H*W,) float32 z component
            (depth = distance * z).
    """

    dirs: list[np.ndarray]
    z: list[np.ndarray]
    sizes: list[tuple[int, int]]


def camera_rays(cams: list[CameraConfig]) -> CameraRays:
    dirs, zs, sizes = [], [], []
    for cam in cams:
        jj, ii = np.mgrid[0:cam.height, 0:cam.width].astype(np.float64)
        d = np.stack([(ii - cam.width / 2) / cam.focal, (jj - cam.height / 2) / cam.focal,
                      np.ones(ii.shape)], axis=-1).reshape(-1, 3)
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        dirs.append(d.astype(np.float32))
        zs.append(d[:, 2].astype(np.float32))
        sizes.append((cam.height, cam.width))
    return CameraRays(dirs=dirs, z=zs, sizes=sizes)


def sky_color(dirs: np.ndarray, sun: np.ndarray) -> np.ndarray:
    """(R, 3) float32 sky radiance: horizon-to-zenith gradient, a sun disc and its halo."""
    elev = dirs[:, 2]
    t = np.sqrt(np.clip(elev, 0, 1))
    horizon = np.array([0.78, 0.84, 0.92], np.float32)
    zenith = np.array([0.22, 0.42, 0.78], np.float32)
    col = horizon + (zenith - horizon) * t[:, None]
    col[elev < 0] = horizon * 0.8
    glow = dot3(dirs, sun).astype(np.float32)
    near = np.flatnonzero(glow > 0.7)  # the halo (g^8) is < 6 % below this; skip the power elsewhere
    if near.size:
        g = glow[near]
        g8 = (g * g) ** 4
        col[near] += g8[:, None] * np.array([0.25, 0.2, 0.1], np.float32) + ((g8 ** 25) * 3.0)[:, None]
    return col


def render_cameras(*, scene: FrameScene, world: StaticWorld, rays: CameraRays, cam_to_world: list[np.ndarray],
                   body: OwnBody | None, sun: np.ndarray, cfg: RenderConfig, rng: np.random.Generator) -> list[Render]:
    """Render all cameras of one agent; ``cam_to_world`` are OpenCV camera -> world poses.

    The rays of all cameras form one batch, cast and shaded in chunks of ``CHUNK`` rays: the gathers of the
    shading are memory bound and run several times faster on cache-sized pieces.
    """
    dirs_a = np.concatenate([rotate(d, pose[:3, :3]) for d, pose in zip(rays.dirs, cam_to_world)])
    origins_a = np.concatenate([np.broadcast_to(pose[:3, 3], d.shape) for d, pose in zip(rays.dirs, cam_to_world)])
    z_a = np.concatenate(rays.z)
    r = len(dirs_a)
    color = np.empty((r, 3), np.float32)
    depth = np.zeros(r, np.float32)
    oid = np.full(r, -1, np.int64)
    for s0 in range(0, r, CHUNK):
        sl = slice(s0, min(s0 + CHUNK, r))
        _render_chunk(scene, world, origins_a[sl], dirs_a[sl], z_a[sl], body, sun, cfg, color[sl], depth[sl],
                      oid[sl])
    img = np.clip(color, 0, 1, out=color)
    np.power(img, 0.909 / 2, out=img)  # gamma 2.2, one pass in place
    img *= 255.0
    if cfg.pixel_noise > 0:
        img += cfg.pixel_noise * rng.standard_normal(img.shape, dtype=np.float32)
    img = np.clip(img, 0, 255).astype(np.uint8)
    out, start = [], 0
    for h, w in rays.sizes:
        sl = slice(start, start + h * w)
        out.append(Render(image=img[sl].reshape(h, w, 3), depth=depth[sl].reshape(h, w),
                          object_id=oid[sl].reshape(h, w)))
        start += h * w
    return out


def _render_chunk(scene: FrameScene, world: StaticWorld, origins: np.ndarray, dirs: np.ndarray, z: np.ndarray,
                  body: OwnBody | None, sun: np.ndarray, cfg: RenderConfig, color: np.ndarray, depth: np.ndarray,
                  oid: np.ndarray) -> None:
    """Cast and shade one chunk of camera rays, writing linear colour, depth and object ids in place."""
    owner = np.zeros(len(dirs), np.int64) if body is not None else None
    hits = scene.cast(origins, dirs, owner=owner, bodies=[body] if body is not None else None, drop_own=False)
    hit = np.flatnonzero(hits.hit)
    miss = np.flatnonzero(~hits.hit)
    color[miss] = sky_color(dirs[miss], sun)
    face = hits.face[hit]
    n = scene.normals32[face]
    d = dirs[hit]
    facing = np.einsum("ij,ij->i", n, d)
    n *= np.where(facing > 0, -1.0, 1.0).astype(np.float32)[:, None]
    p = hits.points_at(hit)
    surf = surface_at(world, scene.material[face], scene.color[face], p, n)
    lambert = np.clip(dot3(n, sun), 0, None).astype(np.float32)
    if cfg.shadows:
        li = np.flatnonzero(lambert > 0)  # shadow rays only for camera hits facing the sun
        if li.size:
            shadowed = scene.occluded(p[li] + n[li] * 0.03, np.broadcast_to(sun, (len(li), 3)))
            lambert[li[shadowed]] = 0.0
    ambient = (cfg.ambient * (0.55 + 0.45 * n[:, 2:3])) * np.array([0.92, 0.96, 1.05], np.float32)
    sun_rgb = cfg.sun_intensity * np.array([1.0, 0.96, 0.88], np.float32)
    c = surf.albedo * (lambert[:, None] * sun_rgb + ambient)
    glossy = np.flatnonzero(surf.gloss > 0)
    if glossy.size:
        ng, dg = n[glossy], d[glossy]
        cos_v = np.abs(np.einsum("ij,ij->i", ng, dg))
        refl_dir = dg + 2 * cos_v[:, None] * ng
        fresnel = (surf.gloss[glossy] * (0.12 + 0.88 * (1 - cos_v) ** 5)).astype(np.float32)
        rs = np.clip(dot3(refl_dir, sun), 0, 1).astype(np.float32)
        spec = np.where(lambert[glossy] > 0, (rs ** 16) ** 5 * 2.5, 0.0).astype(np.float32)
        c[glossy] = c[glossy] * (1 - fresnel[:, None]) + fresnel[:, None] * (
            sky_color(refl_dir, sun) * 0.8 + spec[:, None])
    t = hits.t[hit]
    haze = (1 - np.exp(-t / cfg.haze_distance)).astype(np.float32)
    c += (np.array([0.75, 0.8, 0.88], np.float32) - c) * haze[:, None]
    color[hit] = c
    zd = (t * z[hit]).astype(np.float32)
    depth[hit] = np.where(zd <= MAX_DEPTH, zd, 0.0)
    oid[hit] = scene.object_id[face]
