checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
split: test
agents_as_processes: true
collaboration: features/AttentionFusion
codec: fp32
signed: false
channel: {rate_mbps: 27.0, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9375774220001499, '0.5': 0.8188479967697646, '0.7': 0.3859587729611358}
recall: {'0.3': 0.9455882352941176, '0.5': 0.8558823529411764, '0.7': 0.475}
true_positives: {'0.3': 643, '0.5': 582, '0.7': 323}
sort_order: global
num_frames: 40
num_gt: 680
num_detections: 693
communication: {frames: 40, mean_elements: 369931.75, mean_bytes: 1499221.85, log2_volume: 18.496899601883914, mean_nonzero: 14062.425,
  log2_l0: 13.779557781485055, mean_value_elements: 27645.6, log2_value_elements: 14.754762262783132}
wire:
  frames: 40
  messages: 600
  outcomes: {delivered: 417, late: 183}
  delivered_fraction: 0.695
  collaborators_used_fraction: 0.125
  mean_bytes_on_wire: 1440467.875
  mean_evaluator_bytes: 1499221.85
  latency_ms_median: 693.1025
  latency_ms_p99: 910.5636000000001
  compute_ms_median: 663.21
  wire_ms_median: 0.0
