"""Vehicle models: classes car / SUV / van / truck / bus with randomised sizes and colours, built from parts.

A vehicle's body frame has x forward, y left, z up, origin on the ground below the box centre; its GT box is
``(0, 0, h/2, l, w, h, 0)`` in that frame and every part lies inside it (wheels touch the ground at z = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bm2cp.sim import meshes as M

#: Simulator class -> dataset class name (``bm2cp.data.types.VEHICLE_CLASSES``).
DATASET_CLASS = {"car": "Car", "suv": "Car", "van": "Van", "truck": "Truck", "bus": "Bus"}

# (length, width, height) ranges in metres, from common real vehicles of each class.
_SIZES = {
    "car": ((4.1, 4.9), (1.72, 1.88), (1.38, 1.55)),
    "suv": ((4.4, 5.0), (1.82, 2.0), (1.62, 1.85)),
    "van": ((4.8, 5.6), (1.9, 2.05), (1.9, 2.4)),
    "truck": ((6.5, 9.0), (2.3, 2.5), (2.8, 3.5)),
    "bus": ((10.0, 12.0), (2.45, 2.55), (3.0, 3.3)),
}

_PAINTS = np.array([
    [0.85, 0.85, 0.85], [0.05, 0.05, 0.06], [0.45, 0.46, 0.48], [0.7, 0.05, 0.04], [0.05, 0.12, 0.45],
    [0.92, 0.92, 0.9], [0.2, 0.22, 0.25], [0.55, 0.55, 0.6], [0.1, 0.3, 0.12], [0.8, 0.55, 0.1],
    [0.35, 0.12, 0.08], [0.6, 0.65, 0.7],
], dtype=np.float32)
_GLASS = (0.04, 0.06, 0.08)
_TYRE = (0.03, 0.03, 0.03)


@dataclass
class VehicleModel:
    """One vehicle's class, full box size (l, w, h), paint colour and body-frame mesh."""

    kind: str
    size: np.ndarray
    color: np.ndarray
    mesh: M.MeshSoup

    @property
    def dataset_class(self) -> str:
        return DATASET_CLASS[self.kind]


def _wheels(l: float, w: float, radius: float, axles: list[float], object_id: int) -> list[M.MeshSoup]:
    width = 0.24
    out = []
    for ax in axles:
        for side in (-1, 1):
            y0 = side * (w / 2 - width) if side > 0 else -w / 2
            out.append(M.cylinder(base=(ax, y0, radius), radius=radius, height=width, sections=10, axis="y",
                                  material=M.TYRE, color=_TYRE, object_id=object_id))
    return out


def build_vehicle(kind: str, rng: np.random.Generator, object_id: int) -> VehicleModel:
    """A randomised vehicle of class ``kind`` with its multi-part mesh in the body frame."""
    if kind not in _SIZES:
        raise ValueError(f"unknown vehicle class {kind!r}; known: {sorted(_SIZES)}")
    (l0, l1), (w0, w1), (h0, h1) = _SIZES[kind]
    l, w, h = rng.uniform(l0, l1), rng.uniform(w0, w1), rng.uniform(h0, h1)
    paint = _PAINTS[rng.integers(len(_PAINTS))] * rng.uniform(0.85, 1.1)
    paint = np.clip(paint, 0, 1).astype(np.float32)
    oid = object_id
    parts: list[M.MeshSoup] = []
    # Body sides sit 4 cm inside the box so the wheels' outer caps (flush with the box) never share a plane
    # with them (coplanar faces flicker between the two in ray casting).
    hl, hw = l / 2, w / 2 - 0.04
    if kind in ("car", "suv"):
        r = 0.31 if kind == "car" else 0.36
        clear = 0.18 if kind == "car" else 0.25
        belt = h * (0.52 if kind == "car" else 0.55)
        parts.append(M.tapered_box(x0=-hl, x1=hl, y_half=hw, z0=clear, z1=belt, top_x0=-hl + 0.05, top_x1=hl - 0.12,
                                   top_y_half=hw - 0.03, material=M.PAINT, color=paint, object_id=oid))
        c0 = -hl + (0.12 if kind == "car" else 0.05) * l
        c1 = hl - (0.35 if kind == "car" else 0.28) * l
        parts.append(M.tapered_box(x0=c0, x1=c1, y_half=hw - 0.06, z0=belt, z1=h, top_x0=c0 + 0.25 * (c1 - c0) * 0.6,
                                   top_x1=c1 - 0.35 * (c1 - c0) * 0.6, top_y_half=hw - 0.2, material=M.GLASS,
                                   color=_GLASS, object_id=oid))
        parts.append(M.tapered_box(x0=c0 + 0.2, x1=c1 - 0.45, y_half=hw - 0.19, z0=h - 0.04, z1=h,
                                   material=M.PAINT, color=paint, object_id=oid))  # roof panel
        axles = [hl - 0.2 * l, -hl + 0.2 * l]
    elif kind == "van":
        r = 0.36
        hood = hl - 0.16 * l
        parts.append(M.tapered_box(x0=-hl, x1=hood, y_half=hw, z0=0.3, z1=h, top_y_half=hw - 0.05,
                                   top_x0=-hl + 0.05, top_x1=hood - 0.1, material=M.PAINT, color=paint, object_id=oid))
        parts.append(M.tapered_box(x0=hood - 0.01, x1=hl, y_half=hw - 0.02, z0=0.3, z1=h * 0.48,
                                   top_x1=hl - 0.1, material=M.PAINT, color=paint, object_id=oid))
        parts.append(M.tapered_box(x0=hood - 0.7, x1=hood + 0.35, y_half=hw - 0.04, z0=h * 0.48, z1=h * 0.85,
                                   top_x1=hood - 0.1, material=M.GLASS, color=_GLASS, object_id=oid))
        axles = [hl - 0.17 * l, -hl + 0.2 * l]
    elif kind == "truck":
        r = 0.5
        cab = hl - 2.3
        cargo = np.clip(paint * 0 + rng.uniform(0.6, 0.95), 0, 1).astype(np.float32)
        parts.append(M.tapered_box(x0=cab, x1=hl, y_half=hw - 0.05, z0=0.55, z1=h * 0.8, top_x1=hl - 0.25,
                                   material=M.PAINT, color=paint, object_id=oid))
        parts.append(M.tapered_box(x0=hl - 0.35, x1=hl - 0.05, y_half=hw - 0.1, z0=h * 0.45, z1=h * 0.75,
                                   top_x1=hl - 0.25, material=M.GLASS, color=_GLASS, object_id=oid))
        parts.append(M.tapered_box(x0=-hl, x1=cab - 0.15, y_half=hw, z0=0.9, z1=h, material=M.PAINT,
                                   color=cargo, object_id=oid))
        parts.append(M.tapered_box(x0=-hl + 0.3, x1=hl - 0.3, y_half=hw - 0.4, z0=0.5, z1=0.9, material=M.TYRE,
                                   color=(0.08, 0.08, 0.08), object_id=oid))  # chassis
        axles = [hl - 1.2, -hl + 1.8, -hl + 0.8]
    else:  # bus
        r = 0.5
        parts.append(M.tapered_box(x0=-hl, x1=hl, y_half=hw, z0=0.35, z1=h * 0.45, material=M.PAINT, color=paint,
                                   object_id=oid))
        parts.append(M.tapered_box(x0=-hl + 0.05, x1=hl - 0.02, y_half=hw - 0.02, z0=h * 0.45, z1=h * 0.82,
                                   material=M.GLASS, color=_GLASS, object_id=oid))
        parts.append(M.tapered_box(x0=-hl, x1=hl, y_half=hw, z0=h * 0.82, z1=h, top_x1=hl - 0.15,
                                   top_y_half=hw - 0.08, material=M.PAINT, color=paint, object_id=oid))
        axles = [hl - 2.5, -hl + 2.8]
    parts += _wheels(l, w, r, axles, oid)
    return VehicleModel(kind=kind, size=np.array([l, w, h]), color=paint, mesh=M.merge(parts))


def sample_kind(rng: np.random.Generator, weights: dict[str, float]) -> str:
    kinds = sorted(weights)
    p = np.array([weights[k] for k in kinds], dtype=np.float64)
    if p.sum() <= 0 or (p < 0).any():
        raise ValueError(f"traffic class weights must be non-negative and not all zero: {weights}")
    return kinds[int(rng.choice(len(kinds), p=p / p.sum()))]
