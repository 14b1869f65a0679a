# Settings every lite-<method>-dair experiment shares: the lite (CPU) scale on the synthetic DAIR-V2X-C-like
# data (`bm2cp simulate --preset dair-lite --out data/dair-lite`: one vehicle + one roadside unit, one front
# camera each). Each experiment file names its method (`model.name`) and `base: base/lite-dair.yaml`; its
# own keys replace these. Same model scale, grid and schedule as base/lite.yaml, so the two lite tables differ
# only in the data.
base: lite.yaml
data:
  name: dair-lite
  cooperative:
    comm_range: 100.0      # DAIR-V2X-C's (base/full-dair.yaml); the simulator places the RSU within 50 m
    max_agents: 2          # one vehicle + one roadside unit
  # The 480x270 dair-lite images are resized to 256x144, which keeps their aspect (fx = fy = 253.3), and lose
  # their top 16 rows (above the horizon of both cameras: the vehicle's is pitched 2 deg down, the RSU's 14).
  image_size: [128, 256]
  resize_size: [144, 256]
model:
  params:
    head:
      anchor_size: [4.5, 2.0, 1.56]   # the field's DAIR-V2X anchor (base/full-dair.yaml): more vans, trucks, buses
