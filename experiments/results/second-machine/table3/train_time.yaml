bm2cp:
  hours: 1.484
  processes: 1
  steps: 1440
  source: tensorboard
bm2cp_modal_equal:
  hours: 0.996
  processes: 1
  steps: 1440
  source: tensorboard
bm2cp_modal_none:
  hours: 1.037
  processes: 1
  steps: 1440
  source: tensorboard
bm2cp_depth_none:
  hours: 1.107
  processes: 2
  steps: 1440
  source: tensorboard
bm2cp_depth_ego:
  hours: 0.996
  processes: 1
  steps: 1440
  source: tensorboard
bm2cp_collab_max:
  hours: 1.016
  processes: 2
  steps: 1440
  source: metrics.jsonl+tensorboard
bm2cp_collab_concat:
  hours: 1.002
  processes: 2
  steps: 1440
  source: tensorboard
