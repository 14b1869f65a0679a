# OPV2V-like world at CPU scale: 32-beam LiDAR sized to the lite BEV range [-51.2, -25.6, -3, 51.2, 25.6, 1],
# the OPV2V 4-camera rig at 256x192 (focal scaled so the ~100 degree field of view is kept). The lite models
# read 128x256 images (data.image_size), so rendering more pixels than 256x192 would only be thrown away by the
# resize, while the camera rays are 95 % of the simulation cost.
name: opv2v-lite
format: opv2v
world: {layout: grid, blocks_x: 3, blocks_y: 3, block_size_min: 70.0, block_size_max: 95.0}
traffic: {vehicles_per_100m: 2.2}
agents: {min_cavs: 2, max_cavs: 4, max_distance: 50.0, rsu_prob: 0.0}
lidar: {channels: 32, fov_up: 2.0, fov_down: -25.0, azimuth_resolution: 0.4, max_range: 72.0,
        mount_x: -0.5, mount_z: 1.9, noise_std: 0.02}
rsu_lidar: {channels: 32, fov_up: 0.0, fov_down: -40.0, azimuth_resolution: 0.4, max_range: 72.0, mount_z: 0.0}
cameras:
  - {name: camera0, width: 256, height: 192, focal: 107.40, x: 2.5, y: 0.0, z: 1.0, yaw: 0.0}
  - {name: camera1, width: 256, height: 192, focal: 107.40, x: 0.0, y: -0.3, z: 1.8, yaw: -100.0}
  - {name: camera2, width: 256, height: 192, focal: 107.40, x: 0.0, y: 0.3, z: 1.8, yaw: 100.0}
  - {name: camera3, width: 256, height: 192, focal: 107.40, x: -2.0, y: 0.0, z: 1.5, yaw: 180.0}
rsu_cameras:
  - {name: camera0, width: 256, height: 192, focal: 107.40, x: 0.0, y: 0.0, z: 0.0, yaw: 0.0, pitch: 15.0}
