checkpoint: /work/runs/lite12/where2comm/checkpoints/step-00002880/model.safetensors
model: where2comm
split: test
agents_as_processes: false
collaboration: features/AttentionFusion
codec: int8
signed: false
channel: {rate_mbps: inf, latency_ms: 0.0, jitter_ms: 0.0, loss: 0.0, mtu: 1500, rate_hz: 10.0, deadline_ms: 100.0, compute_ms: 0.0,
  seed: 0}
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.9335374999712219, '0.5': 0.8498962182240368, '0.7': 0.42379502063222096}
recall: {'0.3': 0.9485294117647058, '0.5': 0.8764705882352941, '0.7': 0.5147058823529411}
true_positives: {'0.3': 645, '0.5': 596, '0.7': 350}
sort_order: global
num_frames: 40
num_gt: 680
num_detections: 714
communication: {frames: 40, mean_elements: 1649147.925, mean_bytes: 6664597.8, log2_volume: 20.653289380526722, mean_nonzero: 1078072.475,
  log2_l0: 20.04002273796045, mean_value_elements: 1632146.4, log2_value_elements: 20.63833903906075}
wire:
  frames: 40
  messages: 120
  outcomes: {delivered: 120}
  delivered_fraction: 1.0
  collaborators_used_fraction: 1.0
  mean_bytes_on_wire: 1636862.4
  mean_evaluator_bytes: 6664597.8
  latency_ms_median: 756.7764999999999
  latency_ms_p99: 991.30308
  compute_ms_median: 756.7764999999999
  wire_ms_median: 0.0
