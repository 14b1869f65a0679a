checkpoint: /work/runs/lite12/bm2cp/checkpoints/step-00002880/model.safetensors
model: bm2cp
checkpoint_epoch: 12
checkpoint_step: 2880
dataset: /work/data/opv2v-lite
split: test
collaboration: features/AttentionFusion
noise_xy_std: 0.0
noise_yaw_std_deg: 0.0
sensors: ego=both,nearby=camera
max_agents: 5
max_cameras: null
comm_range: 70.0
pose_correction: false
iou_thresholds: [0.3, 0.5, 0.7]
ap: {'0.3': 0.8282643172417976, '0.5': 0.72877327372428, '0.7': 0.3512527632523772}
recall: {'0.3': 0.8564496562879094, '0.5': 0.7735543873837445, '0.7': 0.4694702790133441}
true_positives: {'0.3': 2118, '0.5': 1913, '0.7': 1161}
sort_order: global
num_frames: 160
num_gt: 2473
num_detections: 2585
communication: {frames: 160, mean_elements: 2974.38125, mean_bytes: 12934.43125, log2_volume: 11.538373865553476, mean_nonzero: 521.2125,
  log2_l0: 9.025727873588222, mean_value_elements: 971.4, log2_value_elements: 9.92392167613636}
