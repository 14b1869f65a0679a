"""Typed frames shared by the readers, the writers, the simulator and the cooperative sample builder.

Frames and units (one convention inside the project; datasets are converted at the I/O boundary):
- World and LiDAR frames are right-handed: x forward, y left, z up; metres; radians.
- A pose is a 4x4 float64 sensor -> world matrix.
- Camera axes are OpenCV's: x right, y down, z forward.
- A box is ``(x, y, z, l, w, h, yaw)``: centre, full sizes, yaw counter-clockwise about z.
- A missing sensor is ``None``, never an empty array or a black image.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

#: Object classes written to / read from the datasets. OPV2V knows only vehicles; DAIR-V2X has these four.
VEHICLE_CLASSES = ("Car", "Van", "Truck", "Bus")


@dataclass
class CameraView:
    """One camera of one agent at one timestamp.

    Attributes:
        name: the dataset's camera name (``camera0`` .. ``camera3`` in OPV2V, ``front`` in DAIR).
        image: (H, W, 3) uint8 RGB.
        intrinsic: (3, 3) float64 pinhole matrix in the pixel units of ``image``.
        cam_to_lidar: (4, 4) float64, OpenCV camera frame -> this agent's LiDAR frame.
        depth: optional (H, W) float32 ground-truth depth along the camera z axis in metres (0 = no surface,
            e.g. sky); only the simulator has it.
        distortion: optional distortion coefficients (DAIR ``cam_D``); images are treated as undistorted.
    """

    name: str
    image: np.ndarray
    intrinsic: np.ndarray
    cam_to_lidar: np.ndarray
    depth: np.ndarray | None = None
    distortion: np.ndarray | None = None

    @property
    def height(self) -> int:
        return int(self.image.shape[0])

    @property
    def width(self) -> int:
        return int(self.image.shape[1])


@dataclass
class AgentFrame:
    """What one agent (connected vehicle or roadside unit) senses and knows at one timestamp.

    Attributes:
        agent_id: dataset id (OPV2V CAV folder name as int, negative for roadside units; DAIR 0 vehicle, 1 infra).
        lidar_pose: (4, 4) float64 LiDAR -> world (right-handed).
        points: (N, 4) float32 ``x, y, z, intensity`` in this agent's LiDAR frame, intensity in [0, 1];
            ``None`` when the agent has no LiDAR.
        cameras: list of camera views, ``None`` when the agent has no camera.
        boxes: (M, 7) float64 GT boxes ``(x, y, z, l, w, h, yaw)`` in this agent's LiDAR frame.
        box_ids: (M,) int64 persistent object ids (the same object has the same id for every agent and time).
        box_classes: (M,) object class names from :data:`VEHICLE_CLASSES`.
        is_infrastructure: True for a roadside unit.
        vehicle_pose: optional (4, 4) pose of the agent's vehicle body (OPV2V ``true_ego_pos``).
        speed: agent speed in km/h (OPV2V ``ego_speed``), 0 for roadside units.
    """

    agent_id: int
    lidar_pose: np.ndarray
    points: np.ndarray | None
    cameras: list[CameraView] | None
    boxes: np.ndarray = field(default_factory=lambda: np.zeros((0, 7)))
    box_ids: np.ndarray = field(default_factory=lambda: np.zeros((0,), dtype=np.int64))
    box_classes: list[str] = field(default_factory=list)
    is_infrastructure: bool = False
    vehicle_pose: np.ndarray | None = None
    speed: float = 0.0

    @property
    def has_lidar(self) -> bool:
        return self.points is not None

    @property
    def has_camera(self) -> bool:
        return bool(self.cameras)


@dataclass
class ScenarioFrame:
    """All agents of one scenario at one timestamp.

    Attributes:
        scenario: scenario name (OPV2V folder name; DAIR a cooperative frame key).
        timestamp: frame number (OPV2V six-digit file stem; DAIR vehicle frame id as int).
        agents: agent id -> frame, in dataset order (the first is the default ego).
        split: ``train`` / ``validate`` / ``test``.
    """

    scenario: str
    timestamp: int
    agents: dict[int, AgentFrame]
    split: str = "train"

    @property
    def agent_ids(self) -> list[int]:
        return list(self.agents)

    @property
    def ego(self) -> AgentFrame:
        return next(iter(self.agents.values()))


@dataclass
class DatasetIndex:
    """What a reader found on disk: split -> scenario -> sorted timestamps, and each scenario's agent ids."""

    root: str
    format: str
    timestamps: dict[str, dict[str, list[int]]]
    agents: dict[str, list[int]]

    def frames(self, split: str) -> list[tuple[str, int]]:
        """(scenario, timestamp) pairs of one split, in order."""
        return [(s, t) for s, ts in self.timestamps.get(split, {}).items() for t in ts]
