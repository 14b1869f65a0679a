"""BM2CP-robust: training-free correction of the shared relative poses (paper, Appendix "Robust BM2CP").

- :mod:`.local_boxes`: each agent's own boxes (own LiDAR frame) from the trained detector, with an uncertainty
  from the cluster of pre-NMS candidates each box suppressed.
- :mod:`.pose_graph`: CoAlign-style SE(2) agent-object pose graph (association, robust least squares).
- :mod:`.corrected`: per sample, local detection -> graph -> corrected ``to_ego`` in the batch, and the
  :class:`PoseCorrectedDetector` wrapper ``bm2cp eval --pose-correction`` uses.
"""

from bm2cp.models.robust.corrected import (
    CorrectedBatch,
    PoseCorrectedDetector,
    PoseCorrectionConfig,
    correct_batch,
    pose_corrected,
)
from bm2cp.models.robust.local_boxes import LocalBoxes, LocalBoxesConfig, detect_local
from bm2cp.models.robust.pose_graph import AgentBoxes, PoseGraphConfig, PoseGraphResult, solve_pose_graph

__all__ = [
    "AgentBoxes",
    "CorrectedBatch",
    "LocalBoxes",
    "LocalBoxesConfig",
    "PoseCorrectedDetector",
    "PoseCorrectionConfig",
    "PoseGraphConfig",
    "PoseGraphResult",
    "correct_batch",
    "detect_local",
    "pose_corrected",
    "solve_pose_graph",
]
