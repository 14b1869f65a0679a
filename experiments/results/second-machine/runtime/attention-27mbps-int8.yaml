checkpoint: /work/runs/lite12/attention/checkpoints/step-00002880/model.safetensors
model: attention
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: int8
signed: false
channel: {rate_mbps: 27.0, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9232370711153517, '0.5': 0.8157109908345068, '0.7': 0.36538572328974483}
recall: {'0.3': 0.9308823529411765, '0.5': 0.8485294117647059, '0.7': 0.48823529411764705}
true_positives: {'0.3': 633, '0.5': 577, '0.7': 332}
sort_order: global
num_frames: 40
num_gt: 680
num_detections: 707
communication: {frames: 40, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
wire:
  frames: 40
  messages: 120
  outcomes: {late: 120}
  delivered_fraction: 0.0
  collaborators_used_fraction: 0.0
  mean_bytes_on_wire: 2360916.0
  mean_evaluator_bytes: 9437184.0
  latency_ms_median: 264.392
  latency_ms_p99: 373.33380999999997
  compute_ms_median: 264.392
  wire_ms_median: 0.0
