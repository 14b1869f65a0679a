checkpoint: /work/runs/lite12/attention/checkpoints/step-00002880/model.safetensors
model: attention
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: fp32
signed: false
channel: {rate_mbps: 27.0, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9412311969391891, '0.5': 0.8316094059482229, '0.7': 0.372507184163458}
recall: {'0.3': 0.9490254872563718, '0.5': 0.8650674662668666, '0.7': 0.49775112443778113}
true_positives: {'0.3': 633, '0.5': 577, '0.7': 332}
sort_order: global
num_frames: 40
num_gt: 667
num_detections: 707
communication: {frames: 40, mean_elements: 0.0, mean_bytes: 0.0, log2_volume: 0.0, mean_nonzero: 0.0, log2_l0: 0.0, mean_value_elements: 0.0,
  log2_value_elements: 0.0}
wire:
  frames: 40
  messages: 40
  outcomes: {late: 40}
  delivered_fraction: 0.0
  collaborators_used_fraction: 0.0
  mean_bytes_on_wire: 3145884.0
  mean_evaluator_bytes: 3145728.0
  latency_ms_median: 192.75
  latency_ms_p99: 268.9870699999999
  compute_ms_median: 192.75
  wire_ms_median: 0.0
