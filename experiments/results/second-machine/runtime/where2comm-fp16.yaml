checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: fp16
signed: false
channel: {rate_mbps: inf, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.933545943420447, '0.5': 0.845423580967811, '0.7': 0.42694296129337506}
recall: {'0.3': 0.9485294117647058, '0.5': 0.8720588235294118, '0.7': 0.5176470588235295}
true_positives: {'0.3': 645, '0.5': 593, '0.7': 352}
sort_order: global
num_frames: 40
num_gt: 680
num_detections: 714
communication: {frames: 40, mean_elements: 1649147.925, mean_bytes: 6664597.8, log2_volume: 20.653289380526722, mean_nonzero: 1087688.15,
  log2_l0: 20.052833551520727, mean_value_elements: 1632146.4, log2_value_elements: 20.63833903906075}
wire:
  frames: 40
  messages: 120
  outcomes: {delivered: 120}
  delivered_fraction: 1.0
  collaborators_used_fraction: 1.0
  mean_bytes_on_wire: 3267856.8
  mean_evaluator_bytes: 6664597.8
  latency_ms_median: 727.0855
  latency_ms_p99: 983.0754099999999
  compute_ms_median: 727.0855
  wire_ms_median: 0.0
