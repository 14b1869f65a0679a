"""Configuration of the synthetic V2X world (dataclasses read from the YAML presets in ``bm2cp/configs/sim``).

Angles in the YAML files are degrees (as in CARLA / OPV2V sensor settings); lengths are metres; times seconds.
Sensor mounting positions are given in the vehicle body frame (x forward, y left, z up, origin on the ground
below the box centre) or, for roadside units, relative to the foot of the RSU pole.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Literal

from bm2cp.config import config_from_dict, load_config, ranged, read_yaml_mapping
from bm2cp.errors import ConfigError


@dataclass
class LidarConfig:
    """A spinning LiDAR: uniform elevation channels (CARLA's model) times uniform azimuth steps.

    The LiDAR is mounted level (no pitch), so GT boxes stay upright in its frame; a roadside unit looks down
    through a negative ``fov_down`` instead. Dropout follows CARLA: a general random drop plus a drop whose
    probability rises linearly from 0 at ``dropoff_intensity_limit`` to ``dropoff_zero_intensity`` at
    intensity 0.

    Mounting: ``mount_x`` / ``mount_y`` in the carrier's body frame; the height is ``roof_clearance`` above the
    carrier's top (a vehicle's roof, i.e. its box height, or an RSU's housing), so every vehicle class sees
    over its own roof. The default 0.42 m is OPV2V's rig: its LiDAR at 1.9 m on CARLA's Lincoln MKZ, whose roof
    is 1.48 m high (KITTI's Velodyne sits 0.2-0.3 m above its Passat's roof, nuScenes' about 0.28 m above its
    Zoe's). A fixed height instead would hide the ground behind the roof of a tall carrier, since the sensor
    drops its own-body returns.
    """

    channels: int = ranged(32, ge=1, le=512)
    fov_up: float = ranged(2.0, ge=-90.0, le=90.0)
    fov_down: float = ranged(-25.0, ge=-90.0, le=90.0)
    azimuth_resolution: float = ranged(0.4, ge=0.05, le=360.0)
    max_range: float = ranged(80.0, gt=0.0, le=1000.0)
    min_range: float = ranged(0.8, ge=0.0, le=1000.0)
    mount_x: float = ranged(0.0, ge=-50.0, le=50.0)
    mount_y: float = ranged(0.0, ge=-50.0, le=50.0)
    roof_clearance: float = ranged(0.42, ge=0.0, le=50.0)
    noise_std: float = ranged(0.02, ge=0.0, le=10.0)
    dropoff_general_rate: float = ranged(0.1, ge=0.0, le=1.0)
    dropoff_intensity_limit: float = ranged(0.2, ge=0.0, le=1.0)
    dropoff_zero_intensity: float = ranged(0.3, ge=0.0, le=1.0)
    atmosphere_attenuation_rate: float = ranged(0.004, ge=0.0, le=1.0)

    def __post_init__(self) -> None:
        if self.channels < 1 or self.azimuth_resolution <= 0 or self.max_range <= self.min_range:
            raise ValueError("lidar needs channels >= 1, azimuth_resolution > 0 and max_range > min_range")
        if self.fov_up <= self.fov_down:
            raise ValueError(f"lidar fov_up {self.fov_up} must exceed fov_down {self.fov_down}")
        if self.roof_clearance < 0:
            raise ValueError(f"lidar roof_clearance {self.roof_clearance} must be >= 0 (above the carrier's top)")


@dataclass
class CameraConfig:
    """A pinhole camera: image size, focal length in pixels (principal point at the image centre), mount pose.

    ``yaw`` / ``pitch`` (degrees, ours: yaw CCW about z, pitch positive = nose down) rotate the camera's viewing
    direction away from the mount frame's x axis. ``above_roof`` (vehicles only): ``z`` is the height above the
    carrier's roof (box top) instead of above the ground, for cameras on the roof rack beside the LiDAR, so they
    stay on the body of every vehicle class (an RSU's cameras are mounted in its LiDAR frame already).
    """

    name: str = "camera0"
    width: int = ranged(800, ge=8, le=8192)
    height: int = ranged(600, ge=8, le=8192)
    focal: float = ranged(335.64, gt=0.0, le=100_000.0)
    x: float = ranged(2.5, ge=-50.0, le=50.0)
    y: float = ranged(0.0, ge=-50.0, le=50.0)
    z: float = ranged(1.0, ge=-50.0, le=50.0)
    yaw: float = ranged(0.0, ge=-360.0, le=360.0)
    pitch: float = ranged(0.0, ge=-90.0, le=90.0)
    above_roof: bool = False

    def __post_init__(self) -> None:
        if self.width < 8 or self.height < 8 or self.focal <= 0:
            raise ValueError(f"camera {self.name}: width/height must be >= 8 and focal > 0")


@dataclass
class WorldConfig:
    """Road network and roadside clutter."""

    layout: Literal["grid", "ring"] = "grid"
    blocks_x: int = ranged(3, ge=1, le=32)
    blocks_y: int = ranged(3, ge=1, le=32)
    block_size_min: float = ranged(70.0, gt=0.0, le=1000.0)
    block_size_max: float = ranged(100.0, gt=0.0, le=1000.0)
    ring_radius: float = ranged(90.0, gt=0.0, le=5000.0)
    lanes_per_direction: int = ranged(2, ge=1, le=8)
    lane_width: float = ranged(3.5, gt=0.0, le=20.0)
    parking_width: float = ranged(2.6, ge=0.0, le=20.0)
    sidewalk_width: float = ranged(4.0, ge=0.0, le=50.0)
    kerb_height: float = ranged(0.15, ge=0.0, le=2.0)
    building_gap_prob: float = ranged(0.15, ge=0.0, le=1.0)
    building_height_min: float = ranged(6.0, ge=0.0, le=1000.0)
    building_height_max: float = ranged(30.0, ge=0.0, le=1000.0)
    wall_prob: float = ranged(0.5, ge=0.0, le=1.0)
    tree_spacing: float = ranged(14.0, ge=1.0, le=1000.0)
    pole_spacing: float = ranged(30.0, ge=1.0, le=1000.0)
    parked_fraction: float = ranged(0.35, ge=0.0, le=1.0)

    def __post_init__(self) -> None:
        if self.block_size_min > self.block_size_max or self.building_height_min > self.building_height_max:
            raise ValueError("world needs block_size_min <= block_size_max and "
                             "building_height_min <= building_height_max")


@dataclass
class TrafficConfig:
    """Moving traffic: density, desired speeds, car-following (IDM) parameters, class mix, signal timing."""

    vehicles_per_100m: float = ranged(2.5, ge=0.0, le=50.0)
    speed_min: float = ranged(7.0, ge=0.0, le=100.0)
    speed_max: float = ranged(13.0, ge=0.0, le=100.0)
    turn_speed: float = ranged(5.5, gt=0.0, le=100.0)
    idm_accel: float = ranged(2.0, gt=0.0, le=20.0)
    idm_decel: float = ranged(3.0, gt=0.0, le=20.0)
    idm_gap: float = ranged(2.5, ge=0.0, le=100.0)
    idm_headway: float = ranged(1.2, ge=0.0, le=100.0)
    class_weights: dict[str, float] = ranged(
        default_factory=lambda: {"car": 0.55, "suv": 0.25, "van": 0.1, "truck": 0.06, "bus": 0.04}, ge=0.0, le=1000.0)
    signal_green: float = ranged(12.0, gt=0.0, le=1000.0)
    signal_all_red: float = ranged(3.0, ge=0.0, le=1000.0)
    warmup_steps: int = ranged(30, ge=0, le=100_000)
    dt: float = ranged(0.1, gt=0.0, le=10.0)

    def __post_init__(self) -> None:
        if self.speed_min > self.speed_max:
            raise ValueError(f"traffic speed_min {self.speed_min} exceeds speed_max {self.speed_max}")


@dataclass
class AgentsConfig:
    """Connected vehicles (CAVs) and roadside units (RSUs).

    ``sparse_lidar_prob``: each CAV carries :attr:`SimConfig.sparse_lidar` instead of :attr:`SimConfig.lidar`
    with this probability, drawn per CAV and scenario (real fleets mix LiDAR models).
    """

    min_cavs: int = ranged(2, ge=1, le=64)
    max_cavs: int = ranged(4, ge=1, le=64)
    max_distance: float = ranged(60.0, gt=0.0, le=1000.0)
    rsu_prob: float = ranged(0.3, ge=0.0, le=1.0)
    rsu_height: float = ranged(5.5, ge=0.0, le=100.0)
    rsu_offset: float = ranged(1.0, ge=-100.0, le=100.0)
    sparse_lidar_prob: float = ranged(0.0, ge=0.0, le=1.0)

    def __post_init__(self) -> None:
        if not 1 <= self.min_cavs <= self.max_cavs:
            raise ValueError("agents need 1 <= min_cavs <= max_cavs")
        if not 0.0 <= self.sparse_lidar_prob <= 1.0:
            raise ValueError(f"agents.sparse_lidar_prob {self.sparse_lidar_prob} must lie in [0, 1]")


@dataclass
class RenderConfig:
    """Camera shading: sun (direction drawn per scenario), ambient light, shadows, haze, sensor noise.

    ``pixel_noise`` (std of Gaussian noise in 8-bit units) is off by default: it doubles the PNG size.
    """

    sun_elevation_min: float = ranged(25.0, ge=0.0, le=90.0)
    sun_elevation_max: float = ranged(65.0, ge=0.0, le=90.0)
    sun_intensity: float = ranged(1.0, ge=0.0, le=100.0)
    ambient: float = ranged(0.38, ge=0.0, le=10.0)
    shadows: bool = True
    haze_distance: float = ranged(700.0, gt=0.0, le=1e6)
    pixel_noise: float = ranged(0.0, ge=0.0, le=255.0)

    def __post_init__(self) -> None:
        if self.sun_elevation_min > self.sun_elevation_max:
            raise ValueError("render needs sun_elevation_min <= sun_elevation_max")


@dataclass
class SimConfig:
    """A whole simulator preset."""

    name: str = "opv2v-lite"
    format: Literal["opv2v", "dair"] = "opv2v"
    world: WorldConfig = field(default_factory=WorldConfig)
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    agents: AgentsConfig = field(default_factory=AgentsConfig)
    lidar: LidarConfig = field(default_factory=LidarConfig)
    sparse_lidar: LidarConfig | None = None
    rsu_lidar: LidarConfig = field(default_factory=lambda: LidarConfig(fov_up=0.0, fov_down=-40.0))
    cameras: list[CameraConfig] = field(default_factory=list)
    rsu_cameras: list[CameraConfig] = field(default_factory=list)
    render: RenderConfig = field(default_factory=RenderConfig)
    frame_stride: int = ranged(1, ge=1, le=1000)
    pcd_encoding: Literal["ascii", "binary"] = "binary"
    write_depth: bool = True

    def __post_init__(self) -> None:
        if self.agents.sparse_lidar_prob > 0 and self.sparse_lidar is None:
            raise ValueError("agents.sparse_lidar_prob > 0 needs a sparse_lidar")
        roof = [c.name for c in self.rsu_cameras if c.above_roof]
        if roof:
            raise ValueError(f"rsu_cameras {roof}: above_roof applies to vehicles (RSU cameras sit in the LiDAR frame)")


def preset_names() -> list[str]:
    """Names of the presets shipped as package data."""
    folder = resources.files("bm2cp") / "configs" / "sim"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_sim_config(name_or_path: str, overrides: list[str] | None = None) -> SimConfig:
    """A preset name (``opv2v-lite``, ...) or a YAML path -> :class:`SimConfig`, with ``KEY=VALUE`` overrides."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return load_config(SimConfig, path, overrides)
    folder = resources.files("bm2cp") / "configs" / "sim"
    entry = folder / f"{name_or_path}.yaml"
    if not entry.is_file():
        raise ConfigError(f"unknown simulator preset {name_or_path!r}; known: {preset_names()}")
    with resources.as_file(entry) as p:
        return config_from_dict(SimConfig, read_yaml_mapping(p), str(p), overrides)
