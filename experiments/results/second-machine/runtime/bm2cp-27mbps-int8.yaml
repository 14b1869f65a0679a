checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: int8
signed: false
channel: {rate_mbps: 27.0, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9527015371262868, '0.5': 0.8397580769233027, '0.7': 0.4044594866482177}
recall: {'0.3': 0.9676470588235294, '0.5': 0.8779411764705882, '0.7': 0.49411764705882355}
true_positives: {'0.3': 658, '0.5': 597, '0.7': 336}
sort_order: global
num_frames: 40
num_gt: 680
num_detections: 719
communication: {frames: 40, mean_elements: 369931.75, mean_bytes: 1499221.85, log2_volume: 18.496899601883914, mean_nonzero: 188220.575,
  log2_l0: 17.522064816785992, mean_value_elements: 356971.2, log2_value_elements: 18.445448158514104}
wire:
  frames: 40
  messages: 600
  outcomes: {delivered: 600}
  delivered_fraction: 1.0
  collaborators_used_fraction: 1.0
  mean_bytes_on_wire: 370706.275
  mean_evaluator_bytes: 1499221.85
  latency_ms_median: 1300.6665
  latency_ms_p99: 1527.59306
  compute_ms_median: 1252.843
  wire_ms_median: 45.3485
