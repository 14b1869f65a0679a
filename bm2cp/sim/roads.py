"""The road network: a grid of two-way roads with signalised intersections, lanes as a directed graph.

Choices (recorded here because the issue allows "grid or ring"): only the grid layout is built; its outer
roads close the network, so every lane ends at an intersection and traffic never leaves the world. Right-hand
traffic. At an intersection a lane may go straight (same lane index) or turn right from the kerb lane; left
turns exist only where straight is impossible (T stems, corners), so with two signal phases (north-south,
east-west, separated by an all-red time) no two allowed movements of the same phase cross.

Road cross-section (from the centre line outwards, each side): ``lanes_per_direction`` lanes of
``lane_width``, a parking strip of ``parking_width``, then a raised sidewalk of ``sidewalk_width``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bm2cp.sim.config import WorldConfig

_DIRS = {"N": (0.0, 1.0), "S": (0.0, -1.0), "E": (1.0, 0.0), "W": (-1.0, 0.0)}
_STEP = {"N": (0, 1), "S": (0, -1), "E": (1, 0), "W": (-1, 0)}
_RIGHT = {"N": "E", "E": "S", "S": "W", "W": "N"}
_LEFT = {v: k for k, v in _RIGHT.items()}


@dataclass
class Lane:
    """A directed centre-line path vehicles follow.

    Attributes:
        points: (K, 2) world xy polyline, about 1 m spacing.
        cum_s: (K,) arc length at each point.
        successors: lane indices a vehicle may continue on at the end.
        signal: (node index, axis) of the traffic light at the lane's end, or None (no stop line).
        connector: True for a path inside an intersection.
        turn: True for a turning connector (driven at the traffic config's turn speed).
        kerb: True for the road lane next to the parking strip.
    """

    points: np.ndarray
    cum_s: np.ndarray
    successors: list[int]
    signal: tuple[int, int] | None
    connector: bool
    turn: bool = False
    kerb: bool = False

    @property
    def length(self) -> float:
        return float(self.cum_s[-1])

    def pose_at(self, s: float) -> tuple[float, float, float]:
        """(x, y, heading) at arc length ``s`` (clamped to the lane)."""
        s = float(np.clip(s, 0.0, self.length))
        i = int(np.clip(np.searchsorted(self.cum_s, s) - 1, 0, len(self.cum_s) - 2))
        seg = self.points[i + 1] - self.points[i]
        seg_len = max(self.cum_s[i + 1] - self.cum_s[i], 1e-9)
        p = self.points[i] + seg * (s - self.cum_s[i]) / seg_len
        return float(p[0]), float(p[1]), float(np.arctan2(seg[1], seg[0]))


def _polyline(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    return points, np.concatenate([[0.0], np.cumsum(seg)])


def _line(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    n = max(2, int(np.ceil(np.linalg.norm(b - a))) + 1)
    return a + (b - a) * np.linspace(0, 1, n)[:, None]


def _bezier(a: np.ndarray, c: np.ndarray, b: np.ndarray) -> np.ndarray:
    t = np.linspace(0, 1, 16)[:, None]
    return (1 - t) ** 2 * a + 2 * (1 - t) * t * c + t ** 2 * b


class GridRoads:
    """Grid road network: road centre lines at ``xs`` (running north-south) and ``ys`` (east-west).

    Attributes:
        xs, ys: road centre-line coordinates; node (i, j) is the intersection at (xs[i], ys[j]).
        half_width: carriageway half width (lanes + parking), also the intersection half size.
        lanes: the lane graph.
        signalised: per node, True when it has a traffic light (3 or 4 roads meet).
    """

    def __init__(self, *, cfg: WorldConfig, rng: np.random.Generator) -> None:
        if cfg.layout != "grid":
            raise ValueError(f"world.layout {cfg.layout!r}: only 'grid' is implemented")
        self.cfg = cfg
        sizes_x = rng.uniform(cfg.block_size_min, cfg.block_size_max, cfg.blocks_x)
        sizes_y = rng.uniform(cfg.block_size_min, cfg.block_size_max, cfg.blocks_y)
        self.xs = np.concatenate([[0.0], np.cumsum(sizes_x)]) - sizes_x.sum() / 2
        self.ys = np.concatenate([[0.0], np.cumsum(sizes_y)]) - sizes_y.sum() / 2
        self.n_lanes = cfg.lanes_per_direction
        self.lane_width = cfg.lane_width
        self.half_width = self.n_lanes * cfg.lane_width + cfg.parking_width
        nx, ny = len(self.xs), len(self.ys)
        self.node_xy = np.array([[x, y] for x in self.xs for y in self.ys])
        self.degree = np.array([sum(self._neighbor(i, j, d) is not None for d in _DIRS)
                                for i in range(nx) for j in range(ny)])
        self.signalised = self.degree >= 3
        self.lanes: list[Lane] = []
        self._build_lanes()

    # -- topology -------------------------------------------------------------------------------------------
    def node_index(self, i: int, j: int) -> int:
        return i * len(self.ys) + j

    def _neighbor(self, i: int, j: int, d: str) -> tuple[int, int] | None:
        di, dj = _STEP[d]
        a, b = i + di, j + dj
        return (a, b) if 0 <= a < len(self.xs) and 0 <= b < len(self.ys) else None

    def _lane_points(self, i: int, j: int, d: str, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Start and end of road lane k leaving node (i, j) in direction d."""
        di = np.array(_DIRS[d])
        right = np.array([di[1], -di[0]])
        a = self.node_xy[self.node_index(i, j)]
        ni, nj = self._neighbor(i, j, d)
        b = self.node_xy[self.node_index(ni, nj)]
        off = right * (k + 0.5) * self.lane_width
        return a + di * self.half_width + off, b - di * self.half_width + off

    def _build_lanes(self) -> None:
        nx, ny = len(self.xs), len(self.ys)
        road: dict[tuple[int, int, str, int], int] = {}
        for i in range(nx):
            for j in range(ny):
                for d in _DIRS:
                    if self._neighbor(i, j, d) is None:
                        continue
                    for k in range(self.n_lanes):
                        a, b = self._lane_points(i, j, d, k)
                        pts, cum = _polyline(_line(a, b))
                        road[(i, j, d, k)] = len(self.lanes)
                        self.lanes.append(Lane(pts, cum, [], None, False, kerb=k == self.n_lanes - 1))
        for (i, j, d, k), lane_idx in road.items():
            ni, nj = self._neighbor(i, j, d)
            node = self.node_index(ni, nj)
            moves = []
            if self._neighbor(ni, nj, d) is not None:
                moves.append((d, k))
                if k == self.n_lanes - 1 and self._neighbor(ni, nj, _RIGHT[d]) is not None:
                    moves.append((_RIGHT[d], k))
            else:
                moves += [(t, k) for t in (_RIGHT[d], _LEFT[d]) if self._neighbor(ni, nj, t) is not None]
            lane = self.lanes[lane_idx]
            if self.signalised[node]:
                lane.signal = (node, 0 if d in "NS" else 1)
            for d2, k2 in moves:
                out_idx = road[(ni, nj, d2, k2)]
                a, b = lane.points[-1], self.lanes[out_idx].points[0]
                dv = np.array(_DIRS[d])
                pts = _line(a, b) if d2 == d else _bezier(a, a + dv * np.dot(b - a, dv), b)
                p, cum = _polyline(pts)
                self.lanes.append(Lane(p, cum, [out_idx], None, True, turn=d2 != d))
                lane.successors.append(len(self.lanes) - 1)

    # -- geometry for the world builder ----------------------------------------------------------------------
    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(x0, y0, x1, y1) of the outer road centre lines."""
        return float(self.xs[0]), float(self.ys[0]), float(self.xs[-1]), float(self.ys[-1])

    def blocks(self) -> list[tuple[float, float, float, float]]:
        """Raised city blocks (x0, y0, x1, y1) between the carriageways, sidewalks included."""
        hw = self.half_width
        return [(self.xs[i] + hw, self.ys[j] + hw, self.xs[i + 1] - hw, self.ys[j + 1] - hw)
                for i in range(len(self.xs) - 1) for j in range(len(self.ys) - 1)]

    def outer_blocks(self, depth: float) -> list[tuple[float, float, float, float]]:
        """The four strips outside the outer roads (so the world's edge is built up, not empty)."""
        x0, y0, x1, y1 = self.extent
        hw = self.half_width
        return [(x0 - hw - depth, y0 - hw - depth, x1 + hw + depth, y0 - hw),
                (x0 - hw - depth, y1 + hw, x1 + hw + depth, y1 + hw + depth),
                (x0 - hw - depth, y0 - hw, x0 - hw, y1 + hw),
                (x1 + hw, y0 - hw, x1 + hw + depth, y1 + hw)]

    def kerb_lines(self) -> list[tuple[np.ndarray, np.ndarray, float]]:
        """Parking-strip centre lines (start, end, heading) beside every kerb lane, clear of the crosswalks."""
        out = []
        shift = self.cfg.parking_width / 2 + self.lane_width / 2
        for lane in self.lanes:
            if not lane.kerb or lane.length < 20:
                continue
            a, b = lane.points[0], lane.points[-1]
            dv = (b - a) / np.linalg.norm(b - a)
            right = np.array([dv[1], -dv[0]]) * shift
            out.append((a + right + dv * 6.0, b + right - dv * 6.0, float(np.arctan2(dv[1], dv[0]))))
        return out

    def signal_green(self, node: int, axis: int, t: float, *, green: float, all_red: float,
                     offsets: np.ndarray) -> bool:
        """Two-phase light: axis 0 (north-south) green, all red, axis 1 green, all red."""
        cycle = 2 * (green + all_red)
        ph = (t + offsets[node]) % cycle
        start = 0.0 if axis == 0 else green + all_red
        return start <= ph < start + green

    def markings(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Road paint at world points on the asphalt: (white (M,) bool, yellow (M,) bool).

        Double yellow centre line, dashed white lane dividers (3 m dash, 6 m gap), solid edge lines, stop lines
        on the approach side and zebra crosswalks at each intersection.
        """
        x, y = xy[:, 0], xy[:, 1]
        u = x - _nearest(self.xs, x)
        v = y - _nearest(self.ys, y)
        hw, lw, n = self.half_width, self.lane_width, self.n_lanes
        white = np.zeros(len(xy), bool)
        yellow = np.zeros(len(xy), bool)
        # The two road directions are disjoint (|u| < hw with |v| >= hw, or the reverse; intersections have
        # no paint but crosswalks), so each runs its tests on its own points only.
        for lat, along, other in ((u, y, v), (v, x, u)):
            idx = np.flatnonzero((np.abs(lat) < hw) & (np.abs(other) >= hw))
            if not idx.size:
                continue
            la, al, ot = lat[idx], along[idx], other[idx]
            a = np.abs(la)
            edge = np.abs(ot) - hw
            approach = (np.sign(la) == -np.sign(ot)) if lat is u else (np.sign(la) == np.sign(ot))
            yellow[idx] = (a > 0.06) & (a < 0.18) & (edge > 0.0)
            w = np.zeros(len(idx), bool)
            if n > 1:
                dash = (np.mod(al, 9.0) < 3.0) & (edge > 5.0)
                for k in range(1, n):
                    w |= (np.abs(a - k * lw) < 0.07) & dash
            w |= (np.abs(a - n * lw) < 0.08) & (edge > 5.0)
            w |= approach & (a < n * lw) & (edge > 3.6) & (edge < 4.05)
            w |= (edge > 0.4) & (edge < 3.2) & (np.mod(la, 1.1) < 0.55) & (a < n * lw + 0.3)
            white[idx] = w
        return white, yellow


def _nearest(grid: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Nearest value of the sorted ``grid`` to each x (the lower one on a tie, as argmin picks)."""
    hi = np.clip(np.searchsorted(grid, x), 1, len(grid) - 1) if len(grid) > 1 else np.zeros(len(x), np.int64)
    lo = np.maximum(hi - 1, 0)
    g_lo, g_hi = grid[lo], grid[hi]
    return np.where(np.abs(x - g_lo) <= np.abs(x - g_hi), g_lo, g_hi)
