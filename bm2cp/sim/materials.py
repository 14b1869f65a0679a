"""Surface properties at ray hits, shared by the camera (albedo, gloss) and the LiDAR (reflectivity).

Procedural textures are functions of the world position of the hit, so the camera and the LiDAR see the same
lane paint, sidewalk tiles and windows: asphalt grain and paint (high LiDAR reflectivity, as retro-reflective
road paint is), sidewalk / lawn on block tops, window grids on facades (dark glass, low reflectivity).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bm2cp.sim import meshes as M
from bm2cp.sim.world import StaticWorld

# LiDAR reflectivity (0-1) per material id, from typical 905 nm values: paint 0.5, asphalt 0.1-0.2, concrete
# 0.3-0.4, vegetation 0.3, glass and rubber low, metal high.
_REFLECTIVITY = np.array([0.14, 0.35, 0.32, 0.34, 0.3, 0.28, 0.55, 0.5, 0.08, 0.05, 0.3, 0.6])
# Gloss (specular / reflection strength) per material for the camera.
_GLOSS = np.array([0.0, 0.0, 0.02, 0.0, 0.0, 0.0, 0.15, 0.35, 0.8, 0.02, 0.0, 0.4])


@dataclass
class Surface:
    """Per-hit properties: albedo (R, 3) float32 linear RGB, reflectivity (R,), gloss (R,)."""

    albedo: np.ndarray
    reflectivity: np.ndarray
    gloss: np.ndarray


def _hash(ix: np.ndarray, iy: np.ndarray) -> np.ndarray:
    """Per-cell pseudo-random value in [0, 1) (window tints; called on few points)."""
    return np.modf(np.abs(np.sin(ix * 12.9898 + iy * 78.233) * 43758.5453))[0]


def value_noise(texture: np.ndarray, x: np.ndarray, y: np.ndarray, cell: float) -> np.ndarray:
    """Smooth noise in [0, 1) with feature size ``cell`` metres: bilinear lookup in a tiling random texture."""
    size = texture.shape[0]
    # Texture padded by one wrapped row and column: the four corners are base, base+1, base+w, base+w+1.
    w = size + 1
    flat = np.pad(texture, ((0, 1), (0, 1)), mode="wrap").reshape(-1)
    gx, gy = x * (1.0 / cell), y * (1.0 / cell)
    fx0, fy0 = np.floor(gx), np.floor(gy)
    fx, fy = (gx - fx0).astype(np.float32), (gy - fy0).astype(np.float32)
    ix, iy = fx0.astype(np.int64), fy0.astype(np.int64)
    if size & (size - 1) == 0:  # power of two: a mask is the (non-negative) modulo
        ix &= size - 1
        iy &= size - 1
    else:
        ix %= size
        iy %= size
    base = iy * w
    base += ix
    a, b = flat[base], flat[base + 1]
    base += w
    c, d = flat[base], flat[base + 1]
    b -= a
    b *= fx
    a += b  # top row
    d -= c
    d *= fx
    c += d  # bottom row
    c -= a
    c *= fy
    a += c
    return a


def surface_at(world: StaticWorld, material: np.ndarray, color: np.ndarray, points: np.ndarray,
               normals: np.ndarray) -> Surface:
    """Surface of R hits given each hit's material id, face colour, world point and (outward) face normal."""
    albedo = color.astype(np.float32)  # a copy
    refl = _REFLECTIVITY[material].copy()
    gloss = _GLOSS[material].copy()
    x, y, z = points[:, 0], points[:, 1], points[:, 2]

    sel = np.flatnonzero(material == M.ASPHALT)
    if sel.size:
        tex = world.noise_texture
        grain = 0.8 + 0.25 * value_noise(tex, x[sel], y[sel], 2.5) + 0.12 * value_noise(tex, x[sel], y[sel], 0.3)
        albedo[sel] *= grain[:, None]
        white, yellow = world.roads.markings(points[sel, :2])
        albedo[sel[white]] = (0.78, 0.78, 0.76)
        albedo[sel[yellow]] = (0.75, 0.58, 0.12)
        refl[sel[white | yellow]] = 0.75

    sel = np.flatnonzero((material == M.GROUND) & (normals[:, 2] > 0.5))
    if sel.size:
        # Sidewalk = within sidewalk_width of the nearest carriageway edge (the grid's road lines).
        roads = world.roads
        u = np.abs(x[sel, None] - roads.xs[None]).min(axis=1)
        v = np.abs(y[sel, None] - roads.ys[None]).min(axis=1)
        walk = np.minimum(u, v) - roads.half_width < world.sidewalk_width
        seams = (np.mod(x[sel], 1.5) < 0.04) | (np.mod(y[sel], 1.5) < 0.04)
        n = value_noise(world.noise_texture, x[sel], y[sel], 1.7)
        concrete = np.array([0.56, 0.55, 0.52]) * (0.9 + 0.15 * n[:, None]) * np.where(seams, 0.75, 1.0)[:, None]
        lawn = np.array([0.16, 0.3, 0.1]) * (0.7 + 0.6 * n[:, None])
        albedo[sel] = np.where(walk[:, None], concrete, lawn)
        refl[sel] = np.where(walk, 0.35, 0.28)

    sel = np.flatnonzero((material == M.BUILDING) & (np.abs(normals[:, 2]) < 0.3))
    if sel.size:
        tx, ty = -normals[sel, 1], normals[sel, 0]
        u = x[sel] * tx + y[sel] * ty
        v = z[sel]
        bay = np.mod(u, 3.2) / 3.2
        floor = np.mod(v - 0.15, 3.3) / 3.3
        window = (bay > 0.22) & (bay < 0.78) & (floor > 0.3) & (floor < 0.82) & (v > 3.5)
        shop = (v > 0.5) & (v < 3.0) & (np.mod(u, 7.0) > 1.0)
        glass = window | shop
        tint = 0.06 + 0.05 * _hash(np.floor(u / 3.2), np.floor(v / 3.3))
        albedo[sel[glass]] = np.stack([tint[glass], tint[glass] * 1.15, tint[glass] * 1.35], axis=1)
        gloss[sel[glass]] = 0.5
        refl[sel[glass]] = 0.06

    sel = np.flatnonzero(material == M.FOLIAGE)
    if sel.size:
        albedo[sel] *= (0.7 + 0.6 * value_noise(world.noise_texture, x[sel] + z[sel], y[sel] - z[sel], 0.35))[:, None]
    np.clip(albedo, 0, 1, out=albedo)
    return Surface(albedo=albedo, reflectivity=refl, gloss=gloss)
