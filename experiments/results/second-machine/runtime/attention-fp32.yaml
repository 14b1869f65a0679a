checkpoint: /work/runs/lite12/attention/checkpoints/step-00002880/model.safetensors
model: attention
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: fp32
signed: false
channel: {rate_mbps: inf, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9562972255102995, '0.5': 0.8359188824532688, '0.7': 0.3794843308618268}
recall: {'0.3': 0.9661764705882353, '0.5': 0.8779411764705882, '0.7': 0.5205882352941177}
true_positives: {'0.3': 657, '0.5': 597, '0.7': 354}
sort_order: global
num_frames: 40
num_gt: 680
num_detections: 698
communication: {frames: 40, mean_elements: 2359296.0, mean_bytes: 9437184.0, log2_volume: 21.169925001442312, mean_nonzero: 1560247.35,
  log2_l0: 20.573343330674934, mean_value_elements: 2359296.0, log2_value_elements: 21.169925001442312}
wire:
  frames: 40
  messages: 120
  outcomes: {delivered: 120}
  delivered_fraction: 1.0
  collaborators_used_fraction: 1.0
  mean_bytes_on_wire: 9437652.0
  mean_evaluator_bytes: 9437184.0
  latency_ms_median: 362.397
  latency_ms_p99: 560.25069
  compute_ms_median: 362.397
  wire_ms_median: 0.0
