"""Pictures of one cooperative frame: BEV of every agent's points with GT boxes, camera images with projected
GT boxes, and depth images.

Inputs are :class:`~bm2cp.data.types.ScenarioFrame` objects (from any reader or the simulator). GT boxes of all
agents are merged by id and drawn in the ego's LiDAR frame (BEV) or projected into each camera through its
``cam_to_lidar`` and intrinsic. Outputs are (H, W, 3) uint8 RGB arrays.
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

from bm2cp.data.types import AgentFrame, ScenarioFrame
from bm2cp.geometry.boxes import boxes_to_bev_corners, boxes_to_corners, transform_boxes
from bm2cp.geometry.poses import relative_transform, transform_points

_AGENT_COLORS = np.array([[0.9, 0.2, 0.15], [0.15, 0.45, 0.95], [0.1, 0.7, 0.3], [0.85, 0.6, 0.05],
                          [0.6, 0.25, 0.8], [0.1, 0.75, 0.8]])
# Edges of the 8-corner box (0-3 bottom, 4-7 top; bm2cp.geometry.boxes order); the front face is 0-3-7-4.
_EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7), (0, 7),
          (3, 4)]


def merged_boxes(frame: ScenarioFrame, target: AgentFrame) -> tuple[np.ndarray, np.ndarray]:
    """All agents' GT boxes merged by id (first agent listing an id wins), in ``target``'s LiDAR frame."""
    boxes, ids, seen = [], [], set()
    for agent in frame.agents.values():
        if len(agent.boxes) == 0:
            continue
        t = relative_transform(agent.lidar_pose, target.lidar_pose)
        world = transform_boxes(agent.boxes, t)
        for b, i in zip(world, np.asarray(agent.box_ids).tolist()):
            if i not in seen:
                seen.add(i)
                boxes.append(b)
                ids.append(i)
    return (np.array(boxes).reshape(-1, 7), np.array(ids, dtype=np.int64))


def bev_image(frame: ScenarioFrame, *, half_range: float = 60.0, size: int = 1000) -> np.ndarray:
    """Top view centred on the ego: points coloured by agent, GT boxes (white, heading tick), agents' positions."""
    ego = frame.ego
    scale = size / (2 * half_range)
    img = np.full((size, size, 3), 18, np.uint8)

    def to_px(xy: np.ndarray) -> np.ndarray:  # x forward = up, y left = left
        return np.stack([size / 2 - xy[:, 1] * scale, size / 2 - xy[:, 0] * scale], axis=1)

    for k, agent in enumerate(frame.agents.values()):
        if agent.points is None or len(agent.points) == 0:
            continue
        pts = transform_points(agent.points, relative_transform(agent.lidar_pose, ego.lidar_pose))
        px = np.round(to_px(pts[:, :2])).astype(np.int64)
        ok = (px[:, 0] >= 0) & (px[:, 0] < size) & (px[:, 1] >= 0) & (px[:, 1] < size) & (pts[:, 2] > -2.5)
        col = (_AGENT_COLORS[k % len(_AGENT_COLORS)] * (150 + 105 * np.clip(pts[ok, 3:4] * 3, 0, 1))).astype(np.uint8)
        img[px[ok, 1], px[ok, 0]] = col
    pil = Image.fromarray(img)
    draw = ImageDraw.Draw(pil)
    boxes, ids = merged_boxes(frame, ego)
    for corners, b, i in zip(boxes_to_bev_corners(boxes), boxes, ids):
        poly = [tuple(p) for p in to_px(corners)]
        draw.polygon(poly, outline=(255, 255, 255))
        front = to_px(np.array([b[:2], (corners[0] + corners[3]) / 2]))
        draw.line([tuple(front[0]), tuple(front[1])], fill=(255, 255, 0))
    for k, agent in enumerate(frame.agents.values()):
        p = to_px(relative_transform(agent.lidar_pose, ego.lidar_pose)[None, :2, 3])[0]
        c = tuple(int(v) for v in _AGENT_COLORS[k % len(_AGENT_COLORS)] * 255)
        draw.ellipse([p[0] - 6, p[1] - 6, p[0] + 6, p[1] + 6], outline=c, width=3)
        draw.text((p[0] + 8, p[1] - 8), str(agent.agent_id), fill=c)
    for r in range(10, int(half_range) + 1, 10):  # range rings every 10 m
        draw.ellipse([size / 2 - r * scale, size / 2 - r * scale, size / 2 + r * scale, size / 2 + r * scale],
                     outline=(60, 60, 60))
    return np.asarray(pil)


def project_boxes(image: np.ndarray, boxes_lidar: np.ndarray, cam_to_lidar: np.ndarray, intrinsic: np.ndarray,
                  color=(0, 255, 0)) -> np.ndarray:
    """Draw wireframes of boxes (LiDAR frame) on a copy of ``image``; edges are clipped to the camera front."""
    pil = Image.fromarray(np.ascontiguousarray(image))
    draw = ImageDraw.Draw(pil)
    if len(boxes_lidar):
        corners = boxes_to_corners(boxes_lidar).reshape(-1, 3)
        cam = transform_points(corners, np.linalg.inv(cam_to_lidar)).reshape(-1, 8, 3)
        near = 0.5  # clip edges at 0.5 m in front of the camera so boxes beside the car stay sane
        for c in cam:
            if (c[:, 2] < near).all():
                continue
            for a, b in _EDGES:
                p, q = c[a], c[b]
                if p[2] < near and q[2] < near:
                    continue
                if p[2] < near or q[2] < near:
                    s = (near - p[2]) / (q[2] - p[2])
                    cut = p + (q - p) * s
                    p, q = (cut, q) if p[2] < near else (p, cut)
                uv = np.stack([p, q]) @ np.asarray(intrinsic, dtype=np.float64).T
                uv = uv[:, :2] / uv[:, 2:3]
                draw.line([tuple(uv[0]), tuple(uv[1])], fill=color, width=2)
    return np.asarray(pil)


def camera_mosaic(frame: ScenarioFrame, agent: AgentFrame) -> np.ndarray | None:
    """The agent's camera images side by side (2 per row) with the merged GT boxes projected."""
    if not agent.cameras:
        return None
    boxes, _ = merged_boxes(frame, agent)
    tiles = [project_boxes(c.image, boxes, c.cam_to_lidar, c.intrinsic) for c in agent.cameras]
    return _mosaic(tiles)


def depth_colormap(depth: np.ndarray, max_depth: float = 80.0) -> np.ndarray:
    """(H, W) metres -> (H, W, 3) uint8, near = yellow, far = purple, no depth = black."""
    import matplotlib

    t = np.clip(depth / max_depth, 0, 1)
    rgb = (matplotlib.colormaps["plasma_r"](t)[..., :3] * 255).astype(np.uint8)
    rgb[depth <= 0] = 0
    return rgb


def depth_mosaic(agent: AgentFrame) -> np.ndarray | None:
    if not agent.cameras or all(c.depth is None for c in agent.cameras):
        return None
    return _mosaic([depth_colormap(c.depth) for c in agent.cameras if c.depth is not None])


def _mosaic(tiles: list[np.ndarray]) -> np.ndarray:
    h, w = max(t.shape[0] for t in tiles), max(t.shape[1] for t in tiles)
    cols = min(2, len(tiles))
    rows = (len(tiles) + cols - 1) // cols
    out = np.zeros((rows * h, cols * w, 3), np.uint8)
    for k, t in enumerate(tiles):
        r, c = divmod(k, cols)
        out[r * h:r * h + t.shape[0], c * w:c * w + t.shape[1]] = t
    return out
