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

from dataclasses import dataclass, field

import numpy as np

from bm2cp.sim.config import CameraConfig, RenderConfig
from bm2cp.sim.materials import surface_at
from bm2cp.sim.meshes import dot3, rotate
from bm2cp.sim.scene import FrameScene, OwnBody, box_exit
from bm2cp.sim.world import StaticWorld

#: OpenCV camera axes (x right, y down, z forward) expressed in a mount frame (x forward, y left, z up).
CV_TO_MOUNT = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
MAX_DEPTH = 255.0
CHUNK = 1 << 16  # rays per cast-and-shade chunk (measured: 2^15-2^16 fastest, 2^18 10 % slower)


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
    _body_exit: dict = field(default_factory=dict, repr=False, compare=False)

    def body_exit(self, body: OwnBody, cam_to_world: list[np.ndarray]) -> np.ndarray:
        """(R,) distance along each ray (all cameras concatenated) at which it leaves the carrier's box, 0 for
        rays that never cross it. The cameras ride on the body, so it is computed once per camera-in-body
        placement and box size, and reused every frame."""
        to_body = np.linalg.inv(body.pose)
        rel = np.stack([to_body @ pose for pose in cam_to_world])
        key = (np.round(rel, 6).tobytes(), np.round(body.size, 6).tobytes())
        if key not in self._body_exit:
            canon = OwnBody(object_id=body.object_id, pose=np.eye(4), size=body.size)
            dirs = np.concatenate([rotate(d, m[:3, :3]) for d, m in zip(self.dirs, rel)])
            origins = np.concatenate([np.broadcast_to(m[:3, 3], d.shape) for d, m in zip(self.dirs, rel)])
            t = box_exit(origins, dirs, canon)
            t[t > 0] += 1e-3
            self._body_exit[key] = t.astype(np.float32)
        return self._body_exit[key]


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
    # Rays start where they leave the carrier's box: the body is never hit, with no re-cast (scene.cast's
    # owner mechanism, which the LiDAR uses, costs a second pass here).
    t0 = rays.body_exit(body, cam_to_world) if body is not None else None
    color = np.empty((r, 3), np.float32)
    depth = np.zeros(r, np.float32)
    oid = np.full(r, -1, np.int32)
    for s0 in range(0, r, CHUNK):
        sl = slice(s0, min(s0 + CHUNK, r))
        _render_chunk(scene, world, origins_a[sl], dirs_a[sl], z_a[sl], None if t0 is None else t0[sl], sun, cfg,
                      color[sl], depth[sl], oid[sl])
    img = np.clip(color, 0, 1, out=color)
    np.power(img, 0.909 / 2, out=img)  # gamma 2.2, one pass in place
    img *= 255.0
    if cfg.pixel_noise > 0:
        img += cfg.pixel_noise * rng.standard_normal(img.shape, dtype=np.float32)
    img = np.clip(img, 0, 255, out=img).astype(np.uint8)
    out, start = [], 0
    for h, w in rays.sizes:
        sl = slice(start, start + h * w)
        out.append(Render(image=img[sl].reshape(h, w, 3), depth=depth[sl].reshape(h, w),
                          object_id=oid[sl].reshape(h, w)))
        start += h * w
    return out


def _render_chunk(scene: FrameScene, world: StaticWorld, origins: np.ndarray, dirs: np.ndarray, z: np.ndarray,
                  t0: np.ndarray | None, sun: np.ndarray, cfg: RenderConfig, color: np.ndarray, depth: np.ndarray,
                  oid: np.ndarray) -> None:
    """Cast and shade one chunk of camera rays, writing linear colour, depth and object ids in place.

    ``t0`` (R,) float32: distance from the camera at which each ray starts (past the carrier's body), or None.

    Shading runs in float32 on the hit rays only, reusing each gathered array and updating in place (the
    gathers and temporaries, not the arithmetic, bound its speed); hit points stay float64 for the textures.
    """
    f32 = np.float32
    sun32 = sun.astype(f32)
    if t0 is None:
        hits = scene.cast(origins, dirs)
    else:
        hits = scene.cast(origins + dirs * t0[:, None], dirs)
        hits.t += t0
    is_hit = hits.face >= 0
    hit = np.flatnonzero(is_hit)
    if hit.size < len(dirs):
        miss = np.flatnonzero(~is_hit)
        color[miss] = sky_color(dirs[miss], sun32)
    if not hit.size:
        return
    face = hits.face[hit]
    n = scene.normals32[face]
    d = dirs[hit]
    np.negative(n, out=n, where=(np.einsum("ij,ij->i", n, d) > 0)[:, None])  # face the camera
    t = hits.t[hit]
    p = origins[hit] + d * t[:, None]  # float64 world points (as Hits.points_at)
    surf = surface_at(world, scene.material[face], scene.color[face], p, n)
    lambert = dot3(n, sun32)
    np.maximum(lambert, 0, out=lambert)
    if cfg.shadows:
        li = np.flatnonzero(lambert > 0)  # shadow rays only for camera hits facing the sun
        if li.size:
            shadowed = scene.occluded(p[li] + n[li] * 0.03, np.broadcast_to(sun32, (len(li), 3)))
            lambert[li[shadowed]] = 0.0
    # c = albedo * (sun + hemispheric ambient), built in one (K, 3) buffer.
    light = lambert[:, None] * (cfg.sun_intensity * np.array([1.0, 0.96, 0.88], f32))
    sky_amb = (0.55 + 0.45 * n[:, 2]).astype(f32, copy=False)
    light += sky_amb[:, None] * (cfg.ambient * np.array([0.92, 0.96, 1.05], f32))
    c = surf.albedo  # a fresh array, shaded in place
    c *= light
    glossy = np.flatnonzero(surf.gloss > 0)
    if glossy.size:
        ng, dg = n[glossy], d[glossy]
        cos_v = np.abs(np.einsum("ij,ij->i", ng, dg))
        refl_dir = ng * (2 * cos_v)[:, None]
        refl_dir += dg
        fresnel = (1 - cos_v) ** 5
        fresnel *= 0.88
        fresnel += 0.12
        fresnel *= surf.gloss[glossy].astype(f32)
        refl = sky_color(refl_dir, sun32)
        refl *= 0.8
        rs = dot3(refl_dir, sun32)
        lit = np.flatnonzero((rs > 0) & (lambert[glossy] > 0))
        if lit.size:
            r = np.minimum(rs[lit], 1)
            refl[lit] += (((r ** 16) ** 5) * 2.5)[:, None]
        cg = c[glossy]
        cg += (refl - cg) * fresnel[:, None]
        c[glossy] = cg
    t32 = t.astype(f32)
    clear = np.exp(t32 * f32(-1.0 / cfg.haze_distance))  # c + (haze_rgb - c) * (1 - clear)
    c *= clear[:, None]
    np.subtract(1, clear, out=clear)
    c += clear[:, None] * np.array([0.75, 0.8, 0.88], f32)
    color[hit] = c
    zd = t32 * z[hit]
    zd[zd > MAX_DEPTH] = 0.0
    depth[hit] = zd
    oid[hit] = scene.object_id[face]  # ids are small: int32 halves the per-pixel id traffic
