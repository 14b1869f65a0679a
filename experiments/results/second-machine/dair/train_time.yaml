no_fusion:
  hours: 0.235
  processes: 1
  steps: 2880
  source: metrics.jsonl
early:
  hours: 0.256
  processes: 1
  steps: 2880
  source: metrics.jsonl
