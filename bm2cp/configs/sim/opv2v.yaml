# The OPV2V sensor settings: 64-beam LiDAR (upper/lower FOV 2/-25 deg, 1.3 M points/s at 20 Hz rotation ->
# 0.354 deg azimuth steps, 120 m range, 2 cm noise), four 800x600 cameras with f = 335.64 (~100 deg).
# Sensors ride on the carrier: the LiDAR sits roof_clearance (LidarConfig default, OPV2V's 0.42 m) above
# each vehicle's roof; the side and rear cameras are on the roof rack (above_roof: OPV2V's 1.8 m / 1.5 m on
# CARLA's 1.48 m Lincoln MKZ, i.e. 0.32 m / 0.02 m above the roof), the front camera on the bumper.
name: opv2v
format: opv2v
world: {layout: grid, blocks_x: 4, blocks_y: 4, block_size_min: 70.0, block_size_max: 110.0}
traffic: {vehicles_per_100m: 2.5}
agents: {min_cavs: 2, max_cavs: 5, max_distance: 60.0, rsu_prob: 0.0}
lidar: {channels: 64, fov_up: 2.0, fov_down: -25.0, azimuth_resolution: 0.3545, max_range: 120.0,
        mount_x: -0.5, noise_std: 0.02}
rsu_lidar: {channels: 64, fov_up: 0.0, fov_down: -40.0, azimuth_resolution: 0.3545, max_range: 120.0}
cameras:
  - {name: camera0, width: 800, height: 600, focal: 335.64, x: 2.5, y: 0.0, z: 1.0, yaw: 0.0}
  - {name: camera1, width: 800, height: 600, focal: 335.64, x: 0.0, y: -0.3, z: 0.32, above_roof: true, yaw: -100.0}
  - {name: camera2, width: 800, height: 600, focal: 335.64, x: 0.0, y: 0.3, z: 0.32, above_roof: true, yaw: 100.0}
  - {name: camera3, width: 800, height: 600, focal: 335.64, x: -2.0, y: 0.0, z: 0.02, above_roof: true, yaw: 180.0}
rsu_cameras:
  - {name: camera0, width: 800, height: 600, focal: 335.64, x: 0.0, y: 0.0, z: 0.0, yaw: 0.0, pitch: 15.0}
