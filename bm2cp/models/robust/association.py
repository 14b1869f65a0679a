"""Association of the agents' boxes into objects for the pose graph (:mod:`.pose_graph`).

Boxes are compared in one common frame (the ego frame under the current pose estimates). A box is linked to
another agent's box when each is the other's nearest box of that agent within ``max_distance`` (mutual nearest
neighbours, so two parked cars side by side are not chained into one object as a plain distance threshold
would); linked boxes form connected components; a component keeps at most one box per agent (the one nearest
its centroid) and becomes an object when two or more agents remain in it.

Edge selection: a collaborator sharing fewer than ``min_shared`` objects with the others is held at its shared
pose and its edges are dropped, repeatedly, since dropping them can leave other objects seen by one agent only
(CoAlign likewise returns the noisy poses in such hard cases). The ego is never optimised; its edges stay.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components


def associate(xy: np.ndarray, agent: np.ndarray, *, max_distance: float) -> np.ndarray:
    """Cluster boxes of different agents into objects by mutual nearest neighbours (module docstring).

    Args:
        xy: (N, 2) box centres in one common frame; agent: (N,) int agent of each box.
    Returns:
        (N,) int64 object index in ``0 .. M-1``, or -1 for a box no other agent's box was associated with.
    """
    n = len(xy)
    cluster = np.full(n, -1, dtype=np.int64)
    if n < 2:
        return cluster
    agent = np.asarray(agent, np.int64)
    d = np.linalg.norm(xy[:, None, :] - xy[None, :, :], axis=-1)
    d[(agent[:, None] == agent[None, :]) | (d > max_distance)] = np.inf
    agents = np.unique(agent)
    nearest = np.full((n, len(agents)), -1, dtype=np.int64)
    rows = np.arange(n)
    for col, a in enumerate(agents):  # a handful of agents; every box at once
        idx = np.flatnonzero(agent == a)
        j = np.argmin(d[:, idx], axis=1)
        ok = np.isfinite(d[rows, idx[j]])
        nearest[ok, col] = idx[j[ok]]
    col_of = np.searchsorted(agents, agent)
    p, c = np.nonzero(nearest >= 0)
    q = nearest[p, c]
    mutual = nearest[q, col_of[p]] == p
    p, q = p[mutual], q[mutual]
    if len(p) == 0:
        return cluster
    graph = coo_matrix((np.ones(len(p)), (p, q)), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    size = np.bincount(labels)
    centroid = np.stack([np.bincount(labels, xy[:, k]) for k in range(2)], axis=1) / size[:, None]
    dist = np.linalg.norm(xy - centroid[labels], axis=1)
    order = np.lexsort((dist, agent, labels))
    lo, ao = labels[order], agent[order]
    first = np.ones(n, dtype=bool)
    first[1:] = (lo[1:] != lo[:-1]) | (ao[1:] != ao[:-1])
    keep = np.zeros(n, dtype=bool)
    keep[order[first]] = True
    members = np.bincount(labels[keep], minlength=len(size))
    valid = keep & (members[labels] >= 2)
    uniq = np.unique(labels[valid])
    cluster[valid] = np.searchsorted(uniq, labels[valid])
    return cluster


def select_edges(cluster: np.ndarray, agent: np.ndarray, num_agents: int, min_shared: int
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Edges kept and free agents after holding agents with too few shared objects (to a fixed point).

    Args:
        cluster: (N,) object of each box from :func:`associate` (-1: none); agent: (N,) its agent (0 = ego).
        num_agents: A; min_shared: objects a collaborator must share with others to be optimised.
    Returns:
        use (N,) bool boxes that become graph edges, free (A,) bool agents whose pose is optimised.
    """
    free = np.arange(num_agents) > 0
    while True:
        use = (cluster >= 0) & (free[agent] | (agent == 0))
        seen = np.bincount(cluster[use], minlength=max(int(cluster.max(initial=-1)) + 1, 1))
        use &= seen[np.maximum(cluster, 0)] >= 2
        count = np.bincount(agent[use], minlength=num_agents)
        new_free = free & (count >= min_shared)
        if (new_free == free).all():
            return use, free
        free = new_free
