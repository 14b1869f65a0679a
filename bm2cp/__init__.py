"""bm2cp: collaborative LiDAR-camera 3D detection (BM2CP, CoRL 2023) with baselines and a synthetic V2X world.

The Python API is :mod:`bm2cp.api` (``from bm2cp import api``): load packaged or trained weights, build a
model from an experiment, train, evaluate, simulate. Methods and parts of other packages plug in through
:mod:`bm2cp.plugins` and :mod:`bm2cp.models.registry`; the packaged weights and their record are in
:mod:`bm2cp.pretrained`.
"""

__version__ = "0.1.0"
