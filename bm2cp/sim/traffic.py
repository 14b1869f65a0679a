"""Moving traffic: vehicles follow the lane graph, keep their distance (IDM car-following against whatever
lies on their path ahead, parked cars and crossing vehicles included) and stop at red lights; steps of ``dt``.

Every vehicle (moving or parked) keeps its id for the whole scenario. :meth:`Traffic.snapshot` returns the
poses of all vehicles at the current time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bm2cp.geometry.poses import pose_from_xyz_yaw
from bm2cp.sim.config import TrafficConfig
from bm2cp.sim.vehicles import VehicleModel, build_vehicle, sample_kind
from bm2cp.sim.world import StaticWorld

_LOOKAHEAD = np.arange(1.0, 45.0, 2.0)  # metres along the path ahead of the vehicle centre
_NEAREST = 16  # obstacles considered per vehicle (nearest centres)


@dataclass
class VehicleSnapshot:
    """All vehicles at one time step (world frame).

    Attributes:
        ids: (N,) int64 persistent ids.
        models: N vehicle models (class, size, mesh in the body frame).
        poses: (N, 4, 4) body -> world, origin on the ground below the box centre.
        speeds: (N,) m/s.
        moving: (N,) bool, False for parked vehicles.
    """

    ids: np.ndarray
    models: list[VehicleModel]
    poses: np.ndarray
    speeds: np.ndarray
    moving: np.ndarray

    def boxes_world(self) -> np.ndarray:
        """(N, 7) world boxes (x, y, z, l, w, h, yaw)."""
        if not len(self.ids):
            return np.zeros((0, 7))
        sizes = np.stack([m.size for m in self.models])
        yaw = np.arctan2(self.poses[:, 1, 0], self.poses[:, 0, 0])
        centre = self.poses[:, :3, 3] + self.poses[:, :3, 2] * (sizes[:, 2:3] / 2)
        return np.column_stack([centre, sizes, yaw])


class Traffic:
    """Lane-following traffic over a static world; moving vehicle ids follow the parked ones."""

    def __init__(self, *, world: StaticWorld, cfg: TrafficConfig, rng: np.random.Generator) -> None:
        self.world, self.cfg, self.rng = world, cfg, rng
        self.lanes = world.roads.lanes
        self.time = 0.0
        self.signal_offsets = rng.uniform(0, 2 * (cfg.signal_green + cfg.signal_all_red), len(world.roads.node_xy))
        lane, s, models = [], [], []
        next_id = len(world.parked)
        for li, ln in enumerate(self.lanes):
            if ln.connector:
                continue
            t = rng.uniform(2.0, 10.0)
            while True:
                model = build_vehicle(sample_kind(rng, cfg.class_weights), rng, next_id)
                t += model.size[0] / 2
                if t > ln.length - model.size[0] / 2 - 8.0:
                    break
                lane.append(li)
                s.append(t)
                models.append(model)
                next_id += 1
                t += model.size[0] / 2 + 6.0 + rng.exponential(100.0 / max(cfg.vehicles_per_100m, 1e-3))
        self.models = models
        self.ids = np.arange(len(world.parked), next_id, dtype=np.int64)
        self.lane = np.array(lane, dtype=np.int64)
        self.s = np.array(s, dtype=np.float64)
        self.v0 = rng.uniform(cfg.speed_min, cfg.speed_max, len(lane))
        self.v = self.v0 * rng.uniform(0.4, 1.0, len(lane))
        self.next_lane = np.array([self._choose(li) for li in lane], dtype=np.int64)
        self.length = np.array([m.size[0] for m in models])
        self.width = np.array([m.size[1] for m in models])
        p = world.parked
        self._parked_xyyaw = np.array([[q.pose[0, 3], q.pose[1, 3], np.arctan2(q.pose[1, 0], q.pose[0, 0])]
                                       for q in p]).reshape(-1, 3)
        self._parked_lw = np.array([q.model.size[:2] for q in p]).reshape(-1, 2)

    def _choose(self, lane_idx: int) -> int:
        succ = self.lanes[lane_idx].successors
        return int(succ[self.rng.integers(len(succ))])

    def _xy_yaw(self) -> np.ndarray:
        out = np.zeros((len(self.s), 3))
        for i, (li, s) in enumerate(zip(self.lane, self.s)):
            out[i] = self.lanes[li].pose_at(s)
        return out

    def _paths(self) -> np.ndarray:
        """(N, P, 2) points at the look-ahead distances along each vehicle's planned path."""
        out = np.zeros((len(self.s), len(_LOOKAHEAD), 2))
        for i in range(len(self.s)):
            chain = [self.lane[i], self.next_lane[i]]
            chain.append(self.lanes[chain[-1]].successors[0])
            chain.append(self.lanes[chain[-1]].successors[0])
            d = self.s[i] + _LOOKAHEAD
            for li in chain:
                ln = self.lanes[li]
                here = d <= ln.length
                sel = here & (d >= 0)
                out[i, sel, 0] = np.interp(d[sel], ln.cum_s, ln.points[:, 0])
                out[i, sel, 1] = np.interp(d[sel], ln.cum_s, ln.points[:, 1])
                d = np.where(here, -1.0, d - ln.length)
        return out

    def step(self) -> None:
        """Advance all moving vehicles by one ``dt``."""
        cfg, dt = self.cfg, self.cfg.dt
        n = len(self.s)
        if n == 0:
            self.time += dt
            return
        me = self._xy_yaw()
        obs = np.concatenate([me, self._parked_xyyaw])
        obs_lw = np.concatenate([np.column_stack([self.length, self.width]), self._parked_lw])
        obs_v = np.concatenate([self.v, np.zeros(len(self._parked_xyyaw))])
        paths = self._paths()
        # Only the K obstacles nearest to each vehicle can be on its path within the look-ahead.
        centre_d = np.hypot(me[:, None, 0] - obs[None, :, 0], me[:, None, 1] - obs[None, :, 1])
        centre_d[np.arange(n), np.arange(n)] = np.inf
        k = min(_NEAREST, obs.shape[0] - 1)
        if k <= 0:
            cand = np.zeros((n, 0), dtype=np.int64)
        else:
            cand = np.argpartition(centre_d, k - 1, axis=1)[:, :k]  # (N, K)
        o = obs[cand]  # (N, K, 3)
        rel = paths[:, :, None, :] - o[:, None, :, :2]  # (N, P, K, 2)
        c, s = np.cos(o[..., 2])[:, None], np.sin(o[..., 2])[:, None]
        lw = obs_lw[cand][:, None]
        lx = np.abs(rel[..., 0] * c + rel[..., 1] * s) - lw[..., 0] / 2
        ly = np.abs(-rel[..., 0] * s + rel[..., 1] * c) - lw[..., 1] / 2
        dist = np.hypot(np.maximum(lx, 0), np.maximum(ly, 0))
        blocked = dist < (self.width[:, None, None] / 2 + 0.3)
        first = np.where(blocked.any(axis=1), np.argmax(blocked, axis=1), -1)  # (N, K)
        gap_all = np.where(first >= 0, _LOOKAHEAD[np.maximum(first, 0)] - self.length[:, None] / 2, np.inf)
        best = np.argmin(gap_all, axis=1) if k > 0 else np.zeros(n, dtype=np.int64)
        gap = gap_all[np.arange(n), best] if k > 0 else np.full(n, np.inf)
        leader = cand[np.arange(n), best] if k > 0 else np.zeros(n, dtype=np.int64)
        heading_cos = np.cos(obs[leader, 2] - me[:, 2])
        v_lead = np.where(np.isfinite(gap), obs_v[leader] * np.clip(heading_cos, 0, 1), self.v)
        # Red lights: a standing obstacle at the stop line, unless the vehicle can no longer stop comfortably.
        for i in range(n):
            ln = self.lanes[self.lane[i]]
            if ln.signal is None:
                continue
            node, axis = ln.signal
            if self.world.roads.signal_green(node, axis, self.time, green=cfg.signal_green,
                                             all_red=cfg.signal_all_red, offsets=self.signal_offsets):
                continue
            to_line = ln.length - self.s[i] - self.length[i] / 2 - 0.5
            if to_line > 0 and self.v[i] ** 2 / (2 * to_line) < 5.0 and to_line < gap[i]:
                gap[i], v_lead[i] = to_line, 0.0
        desired = self.v0.copy()
        for i in range(n):
            ln, nxt = self.lanes[self.lane[i]], self.lanes[self.next_lane[i]]
            if ln.turn:
                desired[i] = min(desired[i], cfg.turn_speed)
            elif nxt.turn:
                desired[i] = min(desired[i], cfg.turn_speed + 0.35 * max(ln.length - self.s[i], 0.0))
        a_max, b = cfg.idm_accel, cfg.idm_decel
        s_star = cfg.idm_gap + self.v * cfg.idm_headway + self.v * (self.v - v_lead) / (2 * np.sqrt(a_max * b))
        acc = a_max * (1 - (self.v / desired) ** 4 - (np.maximum(s_star, 0) / np.maximum(gap, 0.1)) ** 2)
        acc = np.clip(acc, -9.0, a_max)
        self.v = np.maximum(self.v + acc * dt, 0.0)
        self.s += self.v * dt
        for i in range(n):
            while self.s[i] > self.lanes[self.lane[i]].length:
                self.s[i] -= self.lanes[self.lane[i]].length
                self.lane[i] = self.next_lane[i]
                self.next_lane[i] = self._choose(self.lane[i])
        self.time += dt

    def renumber(self, mapping: dict[int, int]) -> None:
        """Swap vehicle ids (a permutation ``old -> new`` of existing ids), before any frame is recorded."""
        if sorted(mapping) != sorted(mapping.values()):
            raise ValueError("renumber needs a permutation of existing ids")
        for q in self.world.parked:
            if q.vehicle_id in mapping:
                q.vehicle_id = mapping[q.vehicle_id]
                q.model.mesh = q.model.mesh.with_object_id(q.vehicle_id)
        for k, vid in enumerate(self.ids.tolist()):
            if vid in mapping:
                self.ids[k] = mapping[vid]
                self.models[k].mesh = self.models[k].mesh.with_object_id(mapping[vid])

    def snapshot(self) -> VehicleSnapshot:
        """Parked then moving vehicles at the current time."""
        parked = self.world.parked
        me = self._xy_yaw() if len(self.s) else np.zeros((0, 3))
        poses = [q.pose for q in parked] + [pose_from_xyz_yaw(x, y, 0.0, yaw) for x, y, yaw in me]
        return VehicleSnapshot(
            ids=np.concatenate([[q.vehicle_id for q in parked], self.ids]).astype(np.int64),
            models=[q.model for q in parked] + list(self.models),
            poses=np.array(poses).reshape(-1, 4, 4),
            speeds=np.concatenate([np.zeros(len(parked)), self.v]),
            moving=np.concatenate([np.zeros(len(parked), bool), np.ones(len(self.s), bool)]),
        )
