"""comm_cells with the sender's side-pass decode normalised by batch statistics (as in training)."""
import sys, torch
sys.argv = ["comm_cells", "/work/runs/dair48v2/bm2cp-ms-dair", "data.root=/work/data/dair-lite-48", "--split", "validate", "--frames", "40"]
sys.path.insert(0, "experiments")
from bm2cp.models.multiscale import MultiScaleFeatureFusion
orig = MultiScaleFeatureFusion.transmit
def transmit(self, detector, batch, **kw):
    bns = [m for m in detector.backbone.deblocks.modules() if isinstance(m, torch.nn.BatchNorm2d)]
    saved = [(m.training, m.momentum) for m in bns]
    for m in bns: m.train(); m.momentum = 0.0
    try: return orig(self, detector, batch, **kw)
    finally:
        for m, (t, mo) in zip(bns, saved): m.train(t); m.momentum = mo
if len(sys.argv) and "--batch-stats" in sys.orig_argv: MultiScaleFeatureFusion.transmit = transmit
import comm_cells
sys.exit(comm_cells.main(sys.argv[1:]))
