"""Camera branch of BM2CP: image encoder with depth and image heads, depth bins, frustum lifting and BEV splat."""
