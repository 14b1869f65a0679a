"""Agent-object pose graph in SE(2) (CoAlign, Lu et al. 2023) that corrects the collaborators' shared poses.

Frames: every agent pose ``xi_i = (x, y, yaw)`` and every object node ``O_k = (x, y, yaw)`` live in the ego
LiDAR frame; the ego is fixed at its ``to_ego`` (the identity). An observation ``z_ik = (x, y, yaw)`` is object
k's box as agent i detected it, in agent i's own LiDAR frame, with a diagonal covariance ``(var_x, var_y,
var_yaw)`` in that frame.

Residuals (whitened, stacked for ``scipy.optimize.least_squares``):

- agent-object edge: ``Sigma_ik^-1/2 (T_i^-1 O_k - z_ik)``; the yaw term is wrapped to ``[-pi/2, pi/2)``
  because a box is symmetric under a half turn and a detector's direction bin may flip between agents;
- prior edge per free agent: ``(xi_i - xi_i^shared) / prior_std`` (yaw wrapped to ``[-pi, pi)``), so an agent
  whose objects are few or inconsistent stays near the pose it shared.

Association (:mod:`.association`): mutual nearest neighbours in the ego frame under the current poses; a
collaborator sharing fewer than ``min_shared_objects`` objects is held at its shared pose. Association and
optimisation are repeated ``rounds`` times, each round associating under the previous round's poses (a box
matched to the wrong neighbour under a noisy pose is usually matched right once the pose is corrected).

Solver: trust-region least squares with a robust loss (default Cauchy, scale 2 whitened units) on every
residual component (scipy's robust losses act per component, not per edge as g2o's kernels do), from the
shared poses and the cluster means, with the analytic Jacobian. CoAlign solves the same graph with g2o's
Levenberg-Marquardt and learned box uncertainty; uncertainty here comes from the caller (see
:mod:`bm2cp.models.robust.local_boxes`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.optimize import least_squares

from bm2cp.geometry.boxes import limit_period
from bm2cp.models.robust.association import associate, select_edges

LOSSES = ("linear", "soft_l1", "huber", "cauchy", "arctan")


@dataclass(frozen=True, kw_only=True)
class PoseGraphConfig:
    """Settings of association and optimisation.

    Attributes:
        match_distance: metres; boxes of two agents further apart (ego frame, shared poses) are never one object.
        loss, loss_scale: scipy robust loss and its scale in whitened units (1 = one standard deviation).
        prior_xy_std, prior_yaw_std: std (m, rad) of the prior of each agent toward its shared pose. 0.25 m and
            0.5 deg (with the boxes' floor ``LocalBoxesConfig.floor_xy_std`` 0.25 m) gave the smallest mean pose
            error over shared-pose noise 0 / 0.2 / 0.4 / 0.6 (m and deg) among priors 0.25-1 m, 0.5-2 deg and
            floors 0.25-1 m, on 40 opv2v-lite validation frames with the 12-epoch BM2CP weights
            (``experiments/pose_prior_probe.py``): a looser prior lets the boxes, about 0.25 m off each, move an
            exactly shared pose as far.
        min_shared_objects: an agent with fewer objects seen by another agent too keeps its shared pose.
        max_evaluations: cap on residual evaluations of the solver (per round).
        rounds: association + optimisation rounds (1 = CoAlign's single pass).
    """

    match_distance: float = 3.0
    loss: str = "cauchy"
    loss_scale: float = 2.0
    prior_xy_std: float = 0.25
    prior_yaw_std: float = math.radians(0.5)
    min_shared_objects: int = 3
    max_evaluations: int = 200
    rounds: int = 2

    def __post_init__(self) -> None:
        if self.loss not in LOSSES:
            raise ValueError(f"pose graph loss must be one of {LOSSES}, got {self.loss!r}")
        for name in ("match_distance", "loss_scale", "prior_xy_std", "prior_yaw_std"):
            if not float(getattr(self, name)) > 0:
                raise ValueError(f"pose graph {name} must be > 0, got {getattr(self, name)}")
        if self.min_shared_objects < 1 or self.max_evaluations < 1 or self.rounds < 1:
            raise ValueError("pose graph min_shared_objects, max_evaluations and rounds must be >= 1")


@dataclass(frozen=True, kw_only=True)
class AgentBoxes:
    """One agent's observations for the graph, in its own LiDAR frame.

    Attributes:
        poses: (K, 3) float64 box ``(x, y, yaw)``.
        variances: (K, 3) float64 ``(var_x, var_y, var_yaw)`` in m^2 and rad^2, all > 0.
    """

    poses: np.ndarray
    variances: np.ndarray

    def __post_init__(self) -> None:
        p, v = np.asarray(self.poses, np.float64), np.asarray(self.variances, np.float64)
        if p.ndim != 2 or p.shape[1] != 3 or v.shape != p.shape:
            raise ValueError(f"AgentBoxes needs (K, 3) poses and variances, got {p.shape} and {v.shape}")
        if not (np.isfinite(p).all() and np.isfinite(v).all() and (v > 0).all()):
            raise ValueError("AgentBoxes poses must be finite and variances finite and > 0")
        object.__setattr__(self, "poses", p)
        object.__setattr__(self, "variances", v)

    @classmethod
    def from_boxes(cls, boxes: np.ndarray, variances: np.ndarray) -> "AgentBoxes":
        """From (K, 7) ``(x, y, z, l, w, h, yaw)`` boxes and their (K, 3) variances."""
        b = np.asarray(boxes, np.float64).reshape(-1, 7)
        return cls(poses=b[:, [0, 1, 6]], variances=np.asarray(variances, np.float64).reshape(-1, 3))

    def __len__(self) -> int:
        return int(self.poses.shape[0])


@dataclass(kw_only=True)
class PoseGraphResult:
    """Output of :func:`solve_pose_graph` for one sample of A agents.

    Attributes:
        to_ego: (A, 4, 4) float64 corrected agent -> ego transforms (x, y, yaw corrected; z, roll, pitch shared).
        shared_objects: (A,) int64 objects of the final graph each agent observes.
        optimized: (A,) bool agents whose pose the graph estimated (never the ego).
        num_objects: object nodes of the final graph.
        cost: final robust cost (0 when nothing was optimised).
    """

    to_ego: np.ndarray
    shared_objects: np.ndarray
    optimized: np.ndarray
    num_objects: int = 0
    cost: float = 0.0


def se2_from_matrix(t: np.ndarray) -> np.ndarray:
    """(A, 4, 4) transforms -> (A, 3) ``(x, y, yaw)`` of their ground-plane projection."""
    t = np.asarray(t, np.float64)
    return np.stack([t[:, 0, 3], t[:, 1, 3], np.arctan2(t[:, 1, 0], t[:, 0, 0])], axis=1)


def matrix_with_se2(t: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """(A, 4, 4) transforms with x, y and yaw replaced by (A, 3) ``xi``, keeping z, roll and pitch.

    The rotation is turned about the target frame's z axis by the yaw change: for ``R = Rz(yaw) Ry Rx`` this
    is exactly ``Rz(yaw') Ry Rx``.
    """
    t = np.asarray(t, np.float64)
    d = xi[:, 2] - np.arctan2(t[:, 1, 0], t[:, 0, 0])
    c, s = np.cos(d), np.sin(d)
    rz = np.zeros((len(t), 3, 3))
    rz[:, 0, 0], rz[:, 0, 1], rz[:, 1, 0], rz[:, 1, 1], rz[:, 2, 2] = c, -s, s, c, 1.0
    out = t.copy()
    out[:, :3, :3] = rz @ t[:, :3, :3]
    out[:, 0, 3], out[:, 1, 3] = xi[:, 0], xi[:, 1]
    return out


def compose(xi: np.ndarray, local: np.ndarray) -> np.ndarray:
    """(N, 3) poses ``local`` given in frames (N, 3) ``xi`` -> the same poses in the frame ``xi`` lives in."""
    c, s = np.cos(xi[:, 2]), np.sin(xi[:, 2])
    x = xi[:, 0] + c * local[:, 0] - s * local[:, 1]
    y = xi[:, 1] + s * local[:, 0] + c * local[:, 1]
    return np.stack([x, y, limit_period(xi[:, 2] + local[:, 2])], axis=1)


def _optimise(shared: np.ndarray, start: np.ndarray, free: np.ndarray, agent: np.ndarray, obj: np.ndarray,
              z: np.ndarray, var: np.ndarray, config: PoseGraphConfig) -> tuple[np.ndarray, float]:
    """Robust least squares over the free agents' poses and the objects; returns (A, 3) poses and the cost.

    ``shared``: (A, 3) shared poses (the priors); ``start``: (A, 3) poses to start from (and at which the held
    agents stay); ``agent``, ``obj``: (E,) edge endpoints, ``obj`` in ``0 .. M-1``; ``z``, ``var``: (E, 3).
    """
    m = int(obj.max()) + 1
    free_idx = np.flatnonzero(free)
    f = len(free_idx)
    col = np.full(len(shared), -1, np.int64)
    col[free_idx] = 3 * np.arange(f)
    w = 1.0 / np.sqrt(var)
    # Objects start at the mean centre and half-turn-invariant mean yaw of their boxes under the start poses.
    seen = compose(start[agent], z)
    cnt = np.bincount(obj, minlength=m).astype(np.float64)
    ox, oy = np.bincount(obj, seen[:, 0], m) / cnt, np.bincount(obj, seen[:, 1], m) / cnt
    oyaw = 0.5 * np.arctan2(np.bincount(obj, np.sin(2 * seen[:, 2]), m), np.bincount(obj, np.cos(2 * seen[:, 2]), m))
    x0 = np.concatenate([start[free_idx].reshape(-1), np.stack([ox, oy, oyaw], 1).reshape(-1)])
    prior_w = np.array([1 / config.prior_xy_std, 1 / config.prior_xy_std, 1 / config.prior_yaw_std])
    edge_free = col[agent] >= 0
    n_e = len(agent)

    def terms(v: np.ndarray):
        poses = start.copy()
        poses[free_idx] = v[: 3 * f].reshape(f, 3)
        p, o = poses[agent], v[3 * f:].reshape(m, 3)[obj]
        dx, dy = o[:, 0] - p[:, 0], o[:, 1] - p[:, 1]
        c, s = np.cos(p[:, 2]), np.sin(p[:, 2])
        return poses, p, o, c, s, c * dx + s * dy, -s * dx + c * dy  # object in the agent's frame: lx, ly

    def residuals(v: np.ndarray) -> np.ndarray:
        poses, p, o, _, _, lx, ly = terms(v)
        half_turn = limit_period(o[:, 2] - p[:, 2] - z[:, 2], period=math.pi)
        r = np.stack([lx - z[:, 0], ly - z[:, 1], half_turn], 1) * w
        d = poses[free_idx] - shared[free_idx]
        d[:, 2] = limit_period(d[:, 2])
        return np.concatenate([r.reshape(-1), (d * prior_w).reshape(-1)])

    def jacobian(v: np.ndarray) -> np.ndarray:
        _, _, _, c, s, lx, ly = terms(v)
        jac = np.zeros((3 * n_e + 3 * f, 3 * f + 3 * m))
        r0 = 3 * np.arange(n_e)
        oc = 3 * f + 3 * obj
        jac[r0, oc], jac[r0, oc + 1] = c * w[:, 0], s * w[:, 0]
        jac[r0 + 1, oc], jac[r0 + 1, oc + 1] = -s * w[:, 1], c * w[:, 1]
        jac[r0 + 2, oc + 2] = w[:, 2]
        r0, ac, c, s, lx, ly, we = (a[edge_free] for a in (r0, col[agent], c, s, lx, ly, w))
        jac[r0, ac], jac[r0, ac + 1], jac[r0, ac + 2] = -c * we[:, 0], -s * we[:, 0], ly * we[:, 0]
        jac[r0 + 1, ac], jac[r0 + 1, ac + 1], jac[r0 + 1, ac + 2] = s * we[:, 1], -c * we[:, 1], -lx * we[:, 1]
        jac[r0 + 2, ac + 2] = -we[:, 2]
        rp = 3 * n_e + np.arange(3 * f)
        jac[rp, np.arange(3 * f)] = np.tile(prior_w, f)
        return jac

    sol = least_squares(residuals, x0, jac=jacobian, method="trf", tr_solver="exact", loss=config.loss,
                        f_scale=config.loss_scale, max_nfev=config.max_evaluations)
    poses = terms(sol.x)[0]
    poses[:, 2] = limit_period(poses[:, 2])
    return poses, float(sol.cost)


def solve_pose_graph(to_ego: np.ndarray, observations: Sequence[AgentBoxes | None], *,
                     config: PoseGraphConfig = PoseGraphConfig()) -> PoseGraphResult:
    """Correct the shared poses of one sample (association and optimisation repeated ``config.rounds`` times,
    each round associating under the previous round's poses; the prior always pulls toward the shared poses).

    Args:
        to_ego: (A, 4, 4) shared agent -> ego transforms (row 0: the ego).
        observations: A entries, each agent's boxes in its own frame, or ``None`` (no LiDAR / no boxes).
        config: association and solver settings.
    """
    to_ego = np.asarray(to_ego, np.float64)
    num_agents = len(to_ego)
    if len(observations) != num_agents:
        raise ValueError(f"{num_agents} poses but {len(observations)} observation sets")
    shared = se2_from_matrix(to_ego)
    result = PoseGraphResult(to_ego=to_ego.copy(), shared_objects=np.zeros(num_agents, np.int64),
                             optimized=np.zeros(num_agents, bool))
    obs = [(a, o) for a, o in enumerate(observations) if o is not None and len(o)]
    if num_agents < 2 or len(obs) < 2:
        return result
    agent = np.concatenate([np.full(len(o), a, np.int64) for a, o in obs])
    local = np.concatenate([o.poses for _, o in obs])
    var = np.concatenate([o.variances for _, o in obs])
    current = shared.copy()
    for _ in range(config.rounds):
        cluster = associate(compose(current[agent], local)[:, :2], agent, max_distance=config.match_distance)
        use, free = select_edges(cluster, agent, num_agents, config.min_shared_objects)
        if not free.any():
            break
        _, obj = np.unique(cluster[use], return_inverse=True)
        start = np.where(free[:, None], current, shared)
        current, cost = _optimise(shared, start, free, agent[use], obj.reshape(-1), local[use], var[use], config)
        result = PoseGraphResult(
            to_ego=matrix_with_se2(to_ego, np.where(free[:, None], current, shared)),
            shared_objects=np.bincount(agent[use], minlength=num_agents).astype(np.int64),
            optimized=free, num_objects=int(obj.max()) + 1, cost=cost,
        )
    return result
