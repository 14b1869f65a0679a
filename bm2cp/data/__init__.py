"""Data layer: typed frames, dataset readers/writers (OPV2V, DAIR-V2X-C), cooperative samples, preprocessing."""
