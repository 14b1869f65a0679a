"""Bird's-eye-view pictures of one evaluated frame: LiDAR points of every agent (ego frame), GT boxes (green),
detections (red, with scores), collaborator positions, the evaluation range.

Points are moved into the ego frame with the *shared* transforms ``to_ego`` (what the model fused, so pose
noise shows as misaligned points), boxes are already in the ego frame. x (forward) is drawn to the right and y
(left) upwards, so the picture is the ego's view from above.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Sequence

import numpy as np

from bm2cp.data.io.files import named_os_error
from bm2cp.data.sample import CooperativeSample
from bm2cp.eval.frames import FrameResult
from bm2cp.geometry.boxes import boxes_to_bev_corners
from bm2cp.geometry.poses import transform_points

_AGENT_COLOURS = ("#404040", "#1f77b4", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2")


def _draw_boxes(ax, boxes: np.ndarray, colour: str, scores: np.ndarray | None = None) -> None:
    if len(boxes) == 0:
        return
    corners = boxes_to_bev_corners(np.asarray(boxes, dtype=np.float64))  # (N, 4, 2)
    closed = np.concatenate([corners, corners[:, :1]], axis=1)
    # One call per box set: a NaN row separates the polygons.
    sep = np.full((len(closed), 1, 2), np.nan)
    path = np.concatenate([closed, sep], axis=1).reshape(-1, 2)
    ax.plot(path[:, 0], path[:, 1], color=colour, linewidth=1.0)
    front = (corners[:, 0] + corners[:, 3]) / 2  # corners 0 and 3 are front-left / front-right
    centres = np.asarray(boxes)[:, :2]
    # Heading tick from the centre to the middle of the front edge.
    seg = np.stack([centres, front, np.full_like(centres, np.nan)], axis=1).reshape(-1, 2)
    ax.plot(seg[:, 0], seg[:, 1], color=colour, linewidth=0.8)
    if scores is not None:
        for (x, y), s in zip(centres, scores):
            ax.text(x, y, f"{s:.2f}", color=colour, fontsize=5, ha="center", va="center")


def plot_frame(path: str | Path, frame: FrameResult, sample: CooperativeSample | None, *,
               pc_range: Sequence[float], score_threshold: float = 0.0, title: str | None = None) -> None:
    """Write one PNG of ``frame`` (with the points of ``sample`` when given)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    x0, y0, _, x1, y1, _ = (float(v) for v in pc_range)
    aspect = (y1 - y0) / (x1 - x0)
    fig, ax = plt.subplots(figsize=(10, max(2.5, 10 * aspect)), dpi=120)
    try:
        if sample is not None:
            for k, agent in enumerate(sample.agents):
                colour = _AGENT_COLOURS[k % len(_AGENT_COLOURS)]
                T = np.asarray(sample.to_ego[k], dtype=np.float64)
                if agent.points is not None and len(agent.points):
                    pts = transform_points(np.asarray(agent.points[:, :3], dtype=np.float64), T)
                    ax.scatter(pts[:, 0], pts[:, 1], s=0.2, c=colour, alpha=0.5, linewidths=0)
                ax.plot([T[0, 3]], [T[1, 3]], marker="^" if k == 0 else "o", color=colour, markersize=6)
        keep = frame.scores >= score_threshold
        _draw_boxes(ax, frame.gt_boxes, "#2ca02c")
        _draw_boxes(ax, frame.boxes[keep], "#d62728", frame.scores[keep])
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], color="#999999", linewidth=0.6, linestyle="--")
        ax.set_xlim(x0 - 2, x1 + 2)
        ax.set_ylim(y0 - 2, y1 + 2)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m, forward)")
        ax.set_ylabel("y (m, left)")
        ax.set_title(title or f"{frame.scenario} {frame.timestamp:06d}  ego {frame.ego_id}  "
                     f"GT {len(frame.gt_boxes)} (green)  detections {int(keep.sum())} (red)", fontsize=8)
        _save_atomically(fig, Path(path))
    finally:
        plt.close(fig)


def _save_atomically(fig, out: Path) -> None:
    """Write the PNG under a temporary name unique to this call (``mkstemp`` in the target folder, so two
    processes drawing the same picture never share one) and rename it into place."""
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(dir=out.parent, prefix=f".{out.stem}.", suffix=".tmp.png")
    os.close(fd)
    tmp = Path(name)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's file is private (0600); a picture gets the usual mode
        fig.savefig(tmp, format="png", bbox_inches="tight")
        os.replace(tmp, out)
    except BaseException as exc:
        tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise named_os_error(exc, out) from None
        raise
