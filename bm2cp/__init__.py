"""bm2cp: collaborative LiDAR-camera 3D detection (BM2CP, CoRL 2023) with baselines and a synthetic V2X world."""

__version__ = "0.1.0"
