# BM2CP: LiDAR + camera, biased modal fusion, cooperative depth, preference-map communication, attention.
# Paper scale (BM2CP Sec. 4.1 and OpenCOOD's PointPillars setting) on DAIR-V2X-C (one vehicle + one roadside unit).
# data.root defaults to data/DAIR-V2X-C under the working
# directory; elsewhere: `bm2cp train full-bm2cp-dair data.root=/path/to/DAIR-V2X-C`. Multi-GPU:
# `torchrun --nproc_per_node=N -m bm2cp.cli train full-bm2cp-dair` (optim.batch_size is per GPU).
base: base/full-dair.yaml
name: full-bm2cp-dair
model:
  name: bm2cp
  params:
    camera: {num_bins: 98, d_max: 100.0}
