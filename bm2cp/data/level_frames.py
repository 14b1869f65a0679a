"""Roadside units re-expressed at the ego LiDAR's height: a change of frame along z only.

Why: a pillar grid's z range (``[-3, 1)`` m in the field's PointPillars configurations) is relative to a
vehicle LiDAR about 1.7-2 m above the road. A roadside LiDAR stands on a pole: DAIR-V2X-C's infrastructure
"virtual LiDAR" frame has levelled axes and, as users of the dataset report, the sensor's origin, above the
road (on dair-lite the road lies 6.1 m below it), so an intermediate-fusion or late-fusion model that voxelises
each agent in its own frame would keep only the points 3-7 m above the road from it. Early fusion moves the points into the ego
frame first and never had the problem.

The frame ``L`` of an infrastructure agent ``k`` has the axes of its LiDAR frame and its origin ``dz`` below
the LiDAR, where ``dz`` puts ``L``'s origin at the ego LiDAR's height: with ``T = to_ego[k]`` (k -> ego),
``dz = T[2, 3] / T[2, 2]`` (exact when the frames are levelled, as DAIR's virtual LiDAR is). Everything of the
agent moves together, so nothing changes meaning: points and boxes gain ``dz`` in z, ``cam_to_lidar`` becomes
``Z(dz) @ cam_to_lidar``, the pose ``pose @ Z(-dz)`` and the transforms ``to_ego @ Z(-dz)`` (``Z(h)``: a
translation by ``h`` along z). A point's ego-frame position, a camera's projection and the GT are unchanged.

Vehicles keep their own frames: their LiDARs stand as high above their own road as the ego's does, which the
ego's height would not say on a slope. The shift uses only the shared poses' z, which localization noise
(x, y, yaw) does not touch.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from bm2cp.data.types import AgentFrame


def z_shift(dz: float) -> np.ndarray:
    """(4, 4) float64 translation by ``dz`` metres along z."""
    m = np.eye(4)
    m[2, 3] = dz
    return m


def ego_height_offset(to_ego: np.ndarray) -> float:
    """``dz`` (m) that puts an agent's frame origin at the ego LiDAR's height, from its (4, 4) agent -> ego
    transform; raises ValueError for a frame tilted 90 degrees or more from the ego's."""
    t = np.asarray(to_ego, np.float64)
    if not t[2, 2] > 1e-6:
        raise ValueError(f"agent frame's z axis is not upward in the ego frame (R[2, 2] = {t[2, 2]:.3g})")
    return float(t[2, 3] / t[2, 2])


def shift_agent_frame(agent: AgentFrame, dz: float) -> AgentFrame:
    """The same agent in the frame whose origin is ``dz`` m below its LiDAR (axes unchanged): points' and
    boxes' z + ``dz``, ``cam_to_lidar`` and ``lidar_pose`` re-expressed; the input is not modified."""
    if dz == 0.0:
        return agent
    points = None
    if agent.points is not None:
        points = agent.points.copy()
        points[:, 2] += np.float32(dz)
    boxes = np.array(agent.boxes, dtype=np.float64, copy=True)
    if len(boxes):
        boxes[:, 2] += dz
    cameras = None
    if agent.cameras is not None:
        up = z_shift(dz)
        cameras = [dataclasses.replace(c, cam_to_lidar=up @ c.cam_to_lidar) for c in agent.cameras]
    return dataclasses.replace(agent, points=points, boxes=boxes, cameras=cameras,
                               lidar_pose=agent.lidar_pose @ z_shift(-dz))
