"""One Embree scene per frame (static world + every vehicle at its pose) and batched ray casting.

Ray casting uses Embree through embreex, the binding behind trimesh's ``RayMeshIntersector``: one scene
is built per frame and each batch is one call returning the hit triangle and distance (``output=1``), or an
occlusion query for shadow rays. Calling the binding directly (rather than through trimesh's wrapper, which
re-normalises and copies every batch) saves about a fifth of the cast time. Vertices are shifted to the scene
centre before the float32 conversion, which keeps about 0.1 mm precision over a 1 km world.

A sensor never sees its own carrier: rays whose first hit belongs to the ray's own object are either dropped
(LiDAR, as OPV2V removes ego-body points) or re-cast from where they leave the carrier's bounding box (cameras
look past their own car).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh

from bm2cp.sim import meshes as M
from bm2cp.sim.traffic import VehicleSnapshot


@dataclass
class Hits:
    """First hits of R rays (world frame).

    Attributes:
        face: (R,) int64 triangle index, -1 for a miss.
        t: (R,) float64 distance along the (unit) ray from its original origin, inf for a miss.
        origins, dirs: the rays, kept to compute hit points on demand (:meth:`points_at`).
    """

    face: np.ndarray
    t: np.ndarray
    origins: np.ndarray
    dirs: np.ndarray

    @property
    def hit(self) -> np.ndarray:
        return self.face >= 0

    def points_at(self, idx: np.ndarray) -> np.ndarray:
        """(K, 3) float64 world hit points of the rays ``idx`` (which must be hits)."""
        return self.origins[idx] + self.dirs[idx] * self.t[idx, None]

    @property
    def points(self) -> np.ndarray:
        """(R, 3) hit points, NaN for misses."""
        out = np.full((len(self.face), 3), np.nan)
        idx = np.flatnonzero(self.hit)
        out[idx] = self.points_at(idx)
        return out


@dataclass
class OwnBody:
    """An object a sensor must not see: its id and its oriented bounding box (world pose, full size)."""

    object_id: int
    pose: np.ndarray
    size: np.ndarray


class FrameScene:
    """All triangles of one time step with per-face attributes, and an Embree intersector over them."""

    def __init__(self, *, static: M.MeshSoup, vehicles: VehicleSnapshot, extra: list[M.MeshSoup] | None = None):
        parts = [static] + [m.mesh.transformed(p) for m, p in zip(vehicles.models, vehicles.poses)] + (extra or [])
        soup = M.merge(parts)
        self.soup = soup
        tri = soup.vertices[soup.faces]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        norm = np.linalg.norm(n, axis=1, keepdims=True)
        self.normals = n / np.maximum(norm, 1e-12)
        self.normals32 = self.normals.astype(np.float32)
        self.material = soup.material
        self.color = soup.color
        self.object_id = soup.object_id
        self._shift = soup.vertices.mean(axis=0) if soup.vertices.size else np.zeros(3)
        self._embree = rtcore_scene.EmbreeScene()
        TriangleMesh(scene=self._embree, vertices=(soup.vertices - self._shift).astype(np.float32),
                     indices=soup.faces.astype(np.int32))

    @property
    def num_faces(self) -> int:
        return int(self.soup.num_faces)

    def _first(self, origins: np.ndarray, dirs: np.ndarray, max_t: float | None = None
               ) -> tuple[np.ndarray, np.ndarray]:
        if len(origins) == 0:
            return np.zeros(0, np.int64), np.zeros(0)
        o = np.ascontiguousarray(origins - self._shift, dtype=np.float32)
        # A finite tfar lets Embree stop traversing boxes beyond it (rays that would hit only there miss).
        dists = None if max_t is None else np.full(len(o), max_t, np.float32)
        res = self._embree.run(o, np.ascontiguousarray(dirs, dtype=np.float32), dists, output=1)
        face = res["primID"].astype(np.int64)
        t = res["tfar"].astype(np.float64)
        t[face < 0] = np.inf
        return face, t

    def cast(self, origins: np.ndarray, dirs: np.ndarray, *, owner: np.ndarray | None = None,
             bodies: list[OwnBody] | None = None, drop_own: bool = False, max_t: float | None = None) -> Hits:
        """First hits of rays ``origins + t * dirs`` (dirs unit length).

        ``origins`` (R, 3) may be a broadcast view, ``dirs`` float32 or float64. ``owner`` (R,) indexes
        ``bodies`` per ray (-1: none). Rays hitting their owner's body are dropped (``drop_own``) or re-cast
        from the exit of the owner's bounding box. With ``max_t``, nothing beyond that distance is hit
        (the re-cast of ``drop_own=False`` ignores it).
        """
        face, t = self._first(origins, dirs, max_t)
        if owner is not None and bodies:
            own_ids = np.array([b.object_id for b in bodies], dtype=np.int64)
            h = face >= 0
            own = np.zeros(len(face), bool)
            has = h & (owner >= 0)
            own[has] = self.object_id[face[has]] == own_ids[owner[has]]
            if drop_own:
                face[own], t[own] = -1, np.inf
            elif own.any():
                idx = np.flatnonzero(own)
                t_exit = np.zeros(len(idx))
                for k, body in enumerate(bodies):
                    sel = owner[idx] == k
                    if sel.any():
                        t_exit[sel] = box_exit(origins[idx[sel]], dirs[idx[sel]], body)
                start = origins[idx] + dirs[idx].astype(np.float64) * (t_exit + 1e-3)[:, None]
                f2, t2 = self._first(start, dirs[idx])
                bad = (f2 >= 0) & (self.object_id[np.maximum(f2, 0)] == own_ids[owner[idx]])
                f2[bad], t2[bad] = -1, np.inf
                face[idx], t[idx] = f2, t2 + t_exit + 1e-3
        return Hits(face=face, t=t, origins=origins, dirs=dirs)

    def occluded(self, origins: np.ndarray, dirs: np.ndarray) -> np.ndarray:
        """(R,) bool: does anything lie along each ray (shadow rays)."""
        if len(origins) == 0:
            return np.zeros(0, bool)
        o = np.ascontiguousarray(origins - self._shift, dtype=np.float32)
        res = self._embree.run(o, np.ascontiguousarray(dirs, dtype=np.float32), query="OCCLUDED")
        return np.asarray(res) >= 0


def box_exit(origins: np.ndarray, dirs: np.ndarray, body: OwnBody) -> np.ndarray:
    """Distance at which rays leave the body's box (slab method in the body frame); 0 if never inside."""
    inv = np.linalg.inv(body.pose)
    o = M.rotate(origins, inv[:3, :3]) + inv[:3, 3]
    d = M.rotate(dirs, inv[:3, :3])
    half = body.size / 2 + 0.05
    lo = np.array([-half[0], -half[1], -0.05])
    hi = np.array([half[0], half[1], body.size[2] + 0.05])
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo - o) / d
        t2 = (hi - o) / d
    t_far = np.nanmin(np.maximum(t1, t2), axis=1)
    return np.maximum(np.nan_to_num(t_far, nan=0.0, posinf=0.0), 0.0)
