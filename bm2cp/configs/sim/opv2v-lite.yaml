# OPV2V-like world at CPU scale: 32-beam LiDAR sized to the lite BEV range [-51.2, -25.6, -3, 51.2, 25.6, 1],
# the OPV2V 4-camera rig at 256x192 (focal scaled so the ~100 degree field of view is kept). The lite models
# read 128x256 images (data.image_size), so rendering more pixels than 256x192 would only be thrown away by the
# resize, while the camera rays are 95 % of the simulation cost.
# Sensors ride on the carrier: the LiDAR sits roof_clearance (LidarConfig default, OPV2V's 0.42 m) above
# each vehicle's roof; the side and rear cameras are on the roof rack (above_roof: OPV2V's 1.8 m / 1.5 m on
# CARLA's 1.48 m Lincoln MKZ, i.e. 0.32 m / 0.02 m above the roof), the front camera on the bumper.
name: opv2v-lite
format: opv2v
world: {layout: grid, blocks_x: 3, blocks_y: 3, block_size_min: 70.0, block_size_max: 95.0}
traffic: {vehicles_per_100m: 2.2}
# 80 % of the CAVs (drawn per CAV and scenario, recorded in data_protocol.yaml) carry a 16-beam LiDAR of the
# Velodyne VLP-16 class (16 channels 2 deg apart over +-15 deg; a common sensor on real research vehicles)
# instead of the 32-beam one. With 32 beams on every car the ego LiDAR put >= 5 points on 97-98 % of the GT boxes
# its cameras see, so the camera could hardly add anything; with the 16-beam sensor cars beyond ~35 m get fewer
# than 5 points, as on real sparse rigs. Measured with python -m bm2cp.sim.camera_value (seed 99, 12 validate
# scenarios x 2 frames): 12.3 % of the camera-seen GT boxes have < 5 ego LiDAR points (2.1 % with 32 beams
# only); a 16-beam ego alone gives about 13 %, hence the high share. BEV grid, cameras and pixels unchanged.
agents: {min_cavs: 2, max_cavs: 4, max_distance: 50.0, rsu_prob: 0.0, sparse_lidar_prob: 0.8}
lidar: {channels: 32, fov_up: 2.0, fov_down: -25.0, azimuth_resolution: 0.4, max_range: 72.0,
        mount_x: -0.5, noise_std: 0.02}
sparse_lidar: {channels: 16, fov_up: 15.0, fov_down: -15.0, azimuth_resolution: 0.4, max_range: 72.0,
               mount_x: -0.5, noise_std: 0.03}
rsu_lidar: {channels: 32, fov_up: 0.0, fov_down: -40.0, azimuth_resolution: 0.4, max_range: 72.0}
cameras:
  - {name: camera0, width: 256, height: 192, focal: 107.40, x: 2.5, y: 0.0, z: 1.0, yaw: 0.0}
  - {name: camera1, width: 256, height: 192, focal: 107.40, x: 0.0, y: -0.3, z: 0.32, above_roof: true, yaw: -100.0}
  - {name: camera2, width: 256, height: 192, focal: 107.40, x: 0.0, y: 0.3, z: 0.32, above_roof: true, yaw: 100.0}
  - {name: camera3, width: 256, height: 192, focal: 107.40, x: -2.0, y: 0.0, z: 0.02, above_roof: true, yaw: 180.0}
rsu_cameras:
  - {name: camera0, width: 256, height: 192, focal: 107.40, x: 0.0, y: 0.0, z: 0.0, yaw: 0.0, pitch: 15.0}
