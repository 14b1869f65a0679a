"""The static world: asphalt, raised blocks with sidewalks, buildings, walls, trees, street lights, traffic-light
poles, and the vehicles parked along the kerb (static, but vehicles with persistent ids and GT boxes).

Everything is in the world frame (x east, y north, z up; ground at z = 0) and drawn from one random generator,
so a seed gives the same world.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.sim import meshes as M
from bm2cp.sim.config import TrafficConfig, WorldConfig
from bm2cp.sim.roads import GridRoads
from bm2cp.sim.vehicles import VehicleModel, build_vehicle, sample_kind

_FACADES = np.array([[0.72, 0.66, 0.58], [0.62, 0.6, 0.58], [0.55, 0.36, 0.28], [0.8, 0.78, 0.72],
                     [0.45, 0.47, 0.5], [0.68, 0.58, 0.45], [0.85, 0.83, 0.78], [0.5, 0.42, 0.38]], np.float32)


@dataclass
class ParkedVehicle:
    """A parked vehicle: its model and its body pose (4x4 body -> world)."""

    vehicle_id: int
    model: VehicleModel
    pose: np.ndarray


@dataclass
class StaticWorld:
    """Static scenery mesh plus what textures and traffic need.

    Attributes:
        roads: the road network.
        mesh: all static triangles (object id STATIC_ID).
        blocks: (B, 4) raised block rectangles (x0, y0, x1, y1), for the sidewalk / lawn texture.
        sidewalk_width: sidewalk band width inside each block edge.
        parked: parked vehicles (ids 0 .. P-1).
        noise_texture: (256, 256) float32 tiling random texture for procedural surface grain.
    """

    roads: GridRoads
    mesh: M.MeshSoup
    blocks: np.ndarray
    sidewalk_width: float
    parked: list[ParkedVehicle]
    noise_texture: np.ndarray


def _block_sides(rect, faces: str):
    """(start, along, inward, length) for the requested sides of a rectangle: 'S', 'N', 'W', 'E'."""
    x0, y0, x1, y1 = rect
    sides = {"S": ((x0, y0), (1, 0), (0, 1), x1 - x0), "N": ((x1, y1), (-1, 0), (0, -1), x1 - x0),
             "W": ((x0, y1), (0, -1), (1, 0), y1 - y0), "E": ((x1, y0), (0, 1), (-1, 0), y1 - y0)}
    return [tuple(np.asarray(v, dtype=np.float64) if i < 3 else v for i, v in enumerate(sides[f])) for f in faces]


class _Builder:
    def __init__(self, cfg: WorldConfig, rng: np.random.Generator) -> None:
        self.cfg, self.rng = cfg, rng
        self.parts: list[M.MeshSoup] = []

    def building(self, centre_xy, size, yaw: float) -> None:
        cfg, rng = self.cfg, self.rng
        h = rng.uniform(cfg.building_height_min, cfg.building_height_max) if rng.random() < 0.8 else \
            rng.uniform(cfg.building_height_max, 1.8 * cfg.building_height_max)
        colour = np.clip(_FACADES[rng.integers(len(_FACADES))] * rng.uniform(0.85, 1.1), 0, 1)
        m = M.box(center=(centre_xy[0], centre_xy[1], cfg.kerb_height + h / 2), size=(size[0], size[1], h), yaw=yaw,
                  material=M.BUILDING, color=colour, drop_bottom=True)
        m.material[:2] = M.ROOF  # the top face comes first once the bottom is dropped
        m.color[:2] = (0.3, 0.3, 0.32)
        self.parts.append(m)

    def wall(self, a, b, inward) -> None:
        h = self.rng.uniform(1.2, 2.6)
        mid = (a + b) / 2 + inward * 0.2
        yaw = np.arctan2(*(b - a)[::-1])
        colour = (0.62, 0.58, 0.52) if self.rng.random() < 0.5 else (0.45, 0.42, 0.4)
        self.parts.append(M.box(center=(mid[0], mid[1], self.cfg.kerb_height + h / 2),
                                size=(np.linalg.norm(b - a), 0.3, h), yaw=yaw, material=M.WALL, color=colour,
                                drop_bottom=True))

    def tree(self, xy) -> None:
        rng, z0 = self.rng, self.cfg.kerb_height
        trunk_h, r = rng.uniform(1.8, 3.2), rng.uniform(1.4, 2.8)
        self.parts.append(M.cylinder(base=(xy[0], xy[1], z0), radius=rng.uniform(0.12, 0.22), height=trunk_h + r,
                                     sections=6, material=M.TRUNK, color=(0.3, 0.2, 0.12)))
        green = np.array([0.18, 0.36, 0.12]) * rng.uniform(0.75, 1.25)
        self.parts.append(M.sphere(center=(xy[0], xy[1], z0 + trunk_h + r * 0.9),
                                   radii=(r, r, r * rng.uniform(0.85, 1.2)), material=M.FOLIAGE,
                                   color=np.clip(green, 0, 1), jitter=rng.uniform(0.8, 1.15, 12)))

    def street_light(self, xy, towards_road) -> None:
        z0, h = self.cfg.kerb_height, self.rng.uniform(6.5, 8.0)
        self.parts.append(M.cylinder(base=(xy[0], xy[1], z0), radius=0.1, height=h, sections=6, material=M.POLE,
                                     color=(0.35, 0.36, 0.38)))
        arm = xy + towards_road * 0.9
        yaw = np.arctan2(towards_road[1], towards_road[0])
        self.parts.append(M.box(center=(arm[0], arm[1], z0 + h - 0.1), size=(1.8, 0.12, 0.12), yaw=yaw,
                                material=M.POLE, color=(0.35, 0.36, 0.38)))
        head = xy + towards_road * 1.7
        self.parts.append(M.box(center=(head[0], head[1], z0 + h - 0.22), size=(0.6, 0.3, 0.15), yaw=yaw,
                                material=M.LAMP, color=(0.85, 0.85, 0.8)))

    def signal_pole(self, xy, facing_yaw: float) -> None:
        z0 = self.cfg.kerb_height
        self.parts.append(M.cylinder(base=(xy[0], xy[1], z0), radius=0.12, height=4.2, sections=6, material=M.POLE,
                                     color=(0.2, 0.2, 0.2)))
        self.parts.append(M.box(center=(xy[0], xy[1], z0 + 3.7), size=(0.35, 0.35, 1.0), yaw=facing_yaw,
                                material=M.POLE, color=(0.12, 0.12, 0.1)))


def _side_frontage(b: _Builder, start, along, inward, length, max_depth, sidewalk: float, corner_skip: float):
    """Buildings / gaps / walls along one block side; trees and street lights on its sidewalk."""
    cfg, rng = b.cfg, b.rng
    t = corner_skip
    while t < length - corner_skip - 6.0:
        front = min(rng.uniform(10.0, 28.0), length - corner_skip - t)
        if front < 6.0:
            break
        if rng.random() < cfg.building_gap_prob:
            if rng.random() < cfg.wall_prob:
                b.wall(start + along * t + inward * sidewalk, start + along * (t + front) + inward * sidewalk, inward)
        else:
            depth = min(rng.uniform(10.0, 22.0), max_depth)
            if depth > 4.0:
                setback = rng.uniform(0.0, 1.5)
                c = start + along * (t + front / 2) + inward * (sidewalk + setback + depth / 2)
                b.building(c, (front - rng.uniform(0.2, 1.0), depth), float(np.arctan2(along[1], along[0])))
        t += front
    n_trees = int(length // cfg.tree_spacing)
    for s in np.linspace(8.0, length - 8.0, max(n_trees, 0)):
        if rng.random() < 0.8:
            b.tree(start + along * (s + rng.uniform(-2, 2)) + inward * 1.4)
    for s in np.arange(cfg.pole_spacing / 2, length - 5.0, cfg.pole_spacing):
        b.street_light(start + along * s + inward * 0.5, -inward)


def build_world(*, cfg: WorldConfig, traffic: TrafficConfig, rng: np.random.Generator) -> StaticWorld:
    """Roads, blocks, buildings, clutter and parked vehicles of one scenario."""
    roads = GridRoads(cfg=cfg, rng=rng)
    b = _Builder(cfg, rng)
    x0, y0, x1, y1 = roads.extent
    margin = roads.half_width + 60.0
    b.parts.append(M.ground_quad(x0=x0 - margin - 400, y0=y0 - margin - 400, x1=x1 + margin + 400,
                                 y1=y1 + margin + 400, z=0.0, material=M.ASPHALT, color=(0.2, 0.2, 0.21)))
    sw = cfg.sidewalk_width
    inner, outer = roads.blocks(), roads.outer_blocks(depth=40.0)
    for rect in inner + outer:
        rx0, ry0, rx1, ry1 = rect
        b.parts.append(M.box(center=((rx0 + rx1) / 2, (ry0 + ry1) / 2, cfg.kerb_height / 2),
                             size=(rx1 - rx0, ry1 - ry0, cfg.kerb_height), material=M.GROUND,
                             color=(0.5, 0.5, 0.5), drop_bottom=True))
    for rect in inner:
        w, h = rect[2] - rect[0], rect[3] - rect[1]
        for face, (start, along, inward, length) in zip("SNWE", _block_sides(rect, "SNWE")):
            depth_room = (h if face in "SN" else w) / 2 - sw - 1.0
            skip = 2.0 if face in "SN" else min(24.0 + sw, length / 3)
            _side_frontage(b, start, along, inward, length, depth_room, sw, skip)
    for rect, face in zip(outer, "NSEW"):
        (start, along, inward, length), = _block_sides(rect, face)
        _side_frontage(b, start, along, inward, length, 30.0, sw, 2.0)
    hw = roads.half_width
    for n in np.flatnonzero(roads.signalised):
        cx, cy = roads.node_xy[n]
        for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
            b.signal_pole((cx + sx * (hw + 0.6), cy + sy * (hw + 0.6)), float(np.arctan2(-sy, -sx)))
    parked = _park(roads, traffic, cfg, rng)
    blocks = np.array(inner + outer, dtype=np.float64)
    texture = rng.random((256, 256), dtype=np.float32)
    return StaticWorld(roads=roads, mesh=M.merge(b.parts), blocks=blocks, sidewalk_width=sw, parked=parked,
                       noise_texture=texture)


def _park(roads: GridRoads, traffic: TrafficConfig, cfg: WorldConfig, rng) -> list[ParkedVehicle]:
    parked: list[ParkedVehicle] = []
    weights = {k: v for k, v in traffic.class_weights.items() if k in ("car", "suv", "van")} or {"car": 1.0}
    for a, bpt, yaw in roads.kerb_lines():
        length = float(np.linalg.norm(bpt - a))
        dv = (bpt - a) / max(length, 1e-9)
        t = rng.uniform(0.0, 3.0)
        while t < length - 3.0:
            model = build_vehicle(sample_kind(rng, weights), rng, len(parked))
            l = float(model.size[0])
            if t + l > length:
                break
            if rng.random() < cfg.parked_fraction:
                c = a + dv * (t + l / 2)
                pose = pose_from_xyz_yaw(c[0], c[1], 0.0, yaw + rng.normal(0, 0.02))
                parked.append(ParkedVehicle(vehicle_id=len(parked), model=model, pose=pose))
            t += l + rng.uniform(1.0, 2.5)
    return parked
