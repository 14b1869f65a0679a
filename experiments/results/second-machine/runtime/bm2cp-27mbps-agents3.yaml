checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: fp32
signed: false
channel: {rate_mbps: 27.0, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9389536823886211, '0.5': 0.8200098695675033, '0.7': 0.38548152557549187}
recall: {'0.3': 0.946980854197349, '0.5': 0.8571428571428571, '0.7': 0.47569955817378495}
true_positives: {'0.3': 643, '0.5': 582, '0.7': 323}
sort_order: global
num_frames: 40
num_gt: 679
num_detections: 693
communication: {frames: 40, mean_elements: 29147.2, mean_bytes: 118348.625, log2_volume: 14.83106967840795, mean_nonzero: 14061.3,
  log2_l0: 13.77944236064931, mean_value_elements: 27643.2, log2_value_elements: 14.754637012529905}
wire:
  frames: 40
  messages: 320
  outcomes: {delivered: 217, late: 103}
  delivered_fraction: 0.678125
  collaborators_used_fraction: 0.1875
  mean_bytes_on_wire: 936483.75
  mean_evaluator_bytes: 975041.05
  latency_ms_median: 845.773
  latency_ms_p99: 1824.7773799999998
  compute_ms_median: 804.5464999999999
  wire_ms_median: 62.351
