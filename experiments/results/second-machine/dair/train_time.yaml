attention:
  hours: 0.551
  processes: 1
  steps: 2880
  source: metrics.jsonl
bm2cp:
  hours: 0.698
  processes: 1
  steps: 2880
  source: metrics.jsonl
cobevt:
  hours: 1.171
  processes: 1
  steps: 2880
  source: metrics.jsonl
concat:
  hours: 0.725
  processes: 1
  steps: 2880
  source: metrics.jsonl
disconet:
  hours: 0.681
  processes: 1
  steps: 2880
  source: metrics.jsonl
early:
  hours: 0.256
  processes: 1
  steps: 2880
  source: metrics.jsonl
max:
  hours: 0.376
  processes: 1
  steps: 2880
  source: metrics.jsonl
no_fusion:
  hours: 0.235
  processes: 1
  steps: 2880
  source: metrics.jsonl
v2vnet:
  hours: 1.632
  processes: 1
  steps: 2880
  source: metrics.jsonl
v2xvit:
  hours: 1.403
  processes: 1
  steps: 2880
  source: metrics.jsonl
when2com:
  hours: 0.719
  processes: 1
  steps: 2880
  source: metrics.jsonl
where2comm:
  hours: 0.634
  processes: 1
  steps: 2880
  source: metrics.jsonl
