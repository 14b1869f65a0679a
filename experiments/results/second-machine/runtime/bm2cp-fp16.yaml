checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: fp16
signed: false
channel: {rate_mbps: inf, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9525928879945829, '0.5': 0.839692097856915, '0.7': 0.4025381538368279}
recall: {'0.3': 0.9676470588235294, '0.5': 0.8779411764705882, '0.7': 0.49264705882352944}
true_positives: {'0.3': 658, '0.5': 597, '0.7': 335}
sort_order: global
num_frames: 40
num_gt: 680
num_detections: 719
communication: {frames: 40, mean_elements: 369931.75, mean_bytes: 1499221.85, log2_volume: 18.496899601883914, mean_nonzero: 190388.8,
  log2_l0: 17.538589086172387, mean_value_elements: 356971.2, log2_value_elements: 18.445448158514104}
wire:
  frames: 40
  messages: 600
  outcomes: {delivered: 600}
  delivered_fraction: 1.0
  collaborators_used_fraction: 1.0
  mean_bytes_on_wire: 726525.475
  mean_evaluator_bytes: 1499221.85
  latency_ms_median: 703.2545
  latency_ms_p99: 919.34816
  compute_ms_median: 703.2545
  wire_ms_median: 0.0
