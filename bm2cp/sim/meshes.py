"""Triangle meshes of the world, with a material, a colour and an object id per face.

:class:`MeshSoup` is a plain container (numpy arrays, world or body frame). Builders make the primitives the
world is assembled from (boxes, tapered boxes, cylinders, spheres) and the multi-part vehicle meshes (body,
cabin, wheels). Faces are wound counter-clockwise seen from outside, so face normals point outwards.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Material ids; their optical / LiDAR properties live in bm2cp.sim.materials.
ASPHALT, GROUND, BUILDING, WALL, TRUNK, FOLIAGE, POLE, PAINT, GLASS, TYRE, ROOF, LAMP = range(12)

#: Object id of static scenery (buildings, ground, trees...). Vehicles use their persistent id (>= 0),
#: roadside-unit structures use -2, -3, ...
STATIC_ID = -1


def rotate(x: np.ndarray, r: np.ndarray) -> np.ndarray:
    """(N, 3) rows mapped by the 3x3 ``r`` (``x @ r.T``) in x's dtype, without BLAS: OpenBLAS threads on a
    busy 2-core machine made this product 100x slower than the arithmetic."""
    r = np.asarray(r, dtype=x.dtype)
    return np.einsum("ij,kj->ik", x, r)


def dot3(x: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(N, 3) rows dotted with one 3-vector, without BLAS (see :func:`rotate`)."""
    # In x's dtype: a float64 scalar would promote float32 rows to a float64 pass.
    v = np.asarray(v, dtype=x.dtype if x.dtype.kind == "f" else np.float64)
    return x[:, 0] * v[0] + x[:, 1] * v[1] + x[:, 2] * v[2]


@dataclass
class MeshSoup:
    """Triangles with per-face attributes.

    Attributes:
        vertices: (V, 3) float64.
        faces: (F, 3) int64 vertex indices, CCW seen from outside.
        material: (F,) int16 material id.
        color: (F, 3) float32 linear RGB albedo in [0, 1].
        object_id: (F,) int64 owner object (vehicle id, STATIC_ID, or an RSU structure id).
    """

    vertices: np.ndarray
    faces: np.ndarray
    material: np.ndarray
    color: np.ndarray
    object_id: np.ndarray

    @property
    def num_faces(self) -> int:
        return int(self.faces.shape[0])

    def transformed(self, transform: np.ndarray) -> MeshSoup:
        """A copy with vertices mapped by a 4x4 transform."""
        t = np.asarray(transform, dtype=np.float64)
        return MeshSoup(rotate(self.vertices, t[:3, :3]) + t[:3, 3], self.faces, self.material, self.color,
                        self.object_id)

    def with_object_id(self, object_id: int) -> MeshSoup:
        return MeshSoup(self.vertices, self.faces, self.material, self.color,
                        np.full(self.num_faces, object_id, dtype=np.int64))


def empty_soup() -> MeshSoup:
    return MeshSoup(np.zeros((0, 3)), np.zeros((0, 3), np.int64), np.zeros(0, np.int16),
                    np.zeros((0, 3), np.float32), np.zeros(0, np.int64))


def merge(parts: list[MeshSoup]) -> MeshSoup:
    """Concatenate meshes (vertex indices offset)."""
    parts = [p for p in parts if p.num_faces]
    if not parts:
        return empty_soup()
    offsets = np.cumsum([0] + [p.vertices.shape[0] for p in parts[:-1]])
    return MeshSoup(
        np.concatenate([p.vertices for p in parts]),
        np.concatenate([p.faces + o for p, o in zip(parts, offsets)]),
        np.concatenate([p.material for p in parts]).astype(np.int16),
        np.concatenate([p.color for p in parts]).astype(np.float32),
        np.concatenate([p.object_id for p in parts]).astype(np.int64),
    )


def _soup(vertices: np.ndarray, faces: np.ndarray, material: int, color, object_id: int) -> MeshSoup:
    f = np.asarray(faces, dtype=np.int64)
    return MeshSoup(np.asarray(vertices, dtype=np.float64), f, np.full(len(f), material, np.int16),
                    np.tile(np.asarray(color, np.float32), (len(f), 1)), np.full(len(f), object_id, np.int64))


# Corner order: bottom 0-3 then top 4-7, each CCW from above starting at (-x, -y).
_BOX_FACES = np.array([
    [0, 2, 1], [0, 3, 2],  # bottom (normal -z)
    [4, 5, 6], [4, 6, 7],  # top (+z)
    [0, 1, 5], [0, 5, 4],  # -y side
    [1, 2, 6], [1, 6, 5],  # +x side
    [2, 3, 7], [2, 7, 6],  # +y side
    [3, 0, 4], [3, 4, 7],  # -x side
])


def tapered_box(*, x0: float, x1: float, y_half: float, z0: float, z1: float, top_x0: float | None = None,
                top_x1: float | None = None, top_y_half: float | None = None, material: int,
                color=(0.5, 0.5, 0.5), object_id: int = STATIC_ID) -> MeshSoup:
    """Axis-aligned box [x0, x1] x [-y_half, y_half] x [z0, z1] whose top face may be shrunk (cabins, hoods)."""
    tx0 = x0 if top_x0 is None else top_x0
    tx1 = x1 if top_x1 is None else top_x1
    ty = y_half if top_y_half is None else top_y_half
    v = np.array([[x0, -y_half, z0], [x1, -y_half, z0], [x1, y_half, z0], [x0, y_half, z0],
                  [tx0, -ty, z1], [tx1, -ty, z1], [tx1, ty, z1], [tx0, ty, z1]])
    return _soup(v, _BOX_FACES, material, color, object_id)


def box(*, center, size, yaw: float = 0.0, material: int, color=(0.5, 0.5, 0.5),
        object_id: int = STATIC_ID, drop_bottom: bool = False) -> MeshSoup:
    """Box of full ``size`` (l, w, h) centred at ``center``, rotated by ``yaw`` about z."""
    l, w, h = size
    m = tapered_box(x0=-l / 2, x1=l / 2, y_half=w / 2, z0=-h / 2, z1=h / 2, material=material, color=color,
                    object_id=object_id)
    if drop_bottom:  # never seen from above ground; saves triangles
        m = MeshSoup(m.vertices, m.faces[2:], m.material[2:], m.color[2:], m.object_id[2:])
    c, s = np.cos(yaw), np.sin(yaw)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    m.vertices = rotate(m.vertices, rot) + np.asarray(center, dtype=np.float64)
    return m


def cylinder(*, base, radius: float, height: float, sections: int = 8, axis: str = "z", material: int,
             color=(0.5, 0.5, 0.5), object_id: int = STATIC_ID) -> MeshSoup:
    """Closed prism approximating a cylinder; ``base`` is the centre of the first cap; axis "z" (up) or "y"."""
    ang = np.arange(sections) * 2 * np.pi / sections
    ring = np.stack([radius * np.cos(ang), radius * np.sin(ang)], axis=1)
    bottom = np.column_stack([ring, np.zeros(sections)])
    top = np.column_stack([ring, np.full(sections, height)])
    verts = np.concatenate([bottom, top, [[0, 0, 0], [0, 0, height]]])
    i = np.arange(sections)
    j = (i + 1) % sections
    cb, ct = 2 * sections, 2 * sections + 1
    faces = np.concatenate([
        np.stack([i, j, j + sections], 1), np.stack([i, j + sections, i + sections], 1),
        np.stack([np.full(sections, cb), j, i], 1), np.stack([np.full(sections, ct), i + sections, j + sections], 1),
    ])
    if axis == "y":  # the rotation (x, y, z) -> (x, z, -y) turns the z axis into +y and keeps the winding
        verts = verts[:, [0, 2, 1]] * np.array([1.0, 1.0, -1.0])
    return _soup(verts + np.asarray(base, dtype=np.float64), faces, material, color, object_id)


def _unit_icosphere() -> tuple[np.ndarray, np.ndarray]:
    t = (1 + 5 ** 0.5) / 2
    v = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
                  [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]], dtype=np.float64)
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
                  [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5],
                  [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]])
    return v, f


def sphere(*, center, radii, material: int, color=(0.5, 0.5, 0.5), object_id: int = STATIC_ID,
           jitter: np.ndarray | None = None) -> MeshSoup:
    """Icosahedron (20 faces) scaled to ``radii`` (rx, ry, rz); ``jitter`` (12,) scales vertices for irregular
    tree crowns."""
    v, f = _unit_icosphere()
    if jitter is not None:
        v = v * jitter[:, None]
    return _soup(v * np.asarray(radii) + np.asarray(center, dtype=np.float64), f, material, color, object_id)


def ground_quad(*, x0: float, y0: float, x1: float, y1: float, z: float, material: int, color,
                object_id: int = STATIC_ID) -> MeshSoup:
    v = np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]])
    return _soup(v, [[0, 1, 2], [0, 2, 3]], material, color, object_id)
