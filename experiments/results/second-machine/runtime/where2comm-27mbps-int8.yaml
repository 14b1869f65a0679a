checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: int8
signed: false
channel: {rate_mbps: 27.0, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9172192295855097, '0.5': 0.8481743214945322, '0.7': 0.39531694838557385}
recall: {'0.3': 0.925, '0.5': 0.8691176470588236, '0.7': 0.48970588235294116}
true_positives: {'0.3': 629, '0.5': 591, '0.7': 333}
sort_order: global
num_frames: 40
num_gt: 680
num_detections: 684
communication: {frames: 40, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
wire:
  frames: 40
  messages: 120
  outcomes: {late: 120}
  delivered_fraction: 0.0
  collaborators_used_fraction: 0.0
  mean_bytes_on_wire: 1636862.4
  mean_evaluator_bytes: 6664597.8
  latency_ms_median: 800.941
  latency_ms_p99: 993.45764
  compute_ms_median: 800.941
  wire_ms_median: 0.0
