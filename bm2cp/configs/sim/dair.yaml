# DAIR-V2X-C sensor settings: one vehicle (64-beam LiDAR, front camera 1920x1080) and one roadside unit at an
# intersection (elevated LiDAR looking down, camera 1920x1080 pitched down); f = 1900 px (~54 deg).
# Sensors ride on the carrier: the LiDAR sits roof_clearance (LidarConfig default, OPV2V's 0.42 m) above
# each vehicle's roof; the front camera sits 0.12 m above the roof (above_roof; 1.6 m on a 1.48 m car).
name: dair
format: dair
world: {layout: grid, blocks_x: 4, blocks_y: 4, block_size_min: 70.0, block_size_max: 110.0}
# Denser traffic with more vans, trucks and buses than the OPV2V presets, as in DAIR-V2X-C intersections.
traffic: {vehicles_per_100m: 3.5, class_weights: {car: 0.45, suv: 0.22, van: 0.15, truck: 0.1, bus: 0.08}}
agents: {min_cavs: 1, max_cavs: 1, max_distance: 60.0, rsu_prob: 1.0}
lidar: {channels: 64, fov_up: 7.0, fov_down: -16.0, azimuth_resolution: 0.3545, max_range: 120.0,
        mount_x: 0.0, noise_std: 0.02}
rsu_lidar: {channels: 64, fov_up: 0.0, fov_down: -40.0, azimuth_resolution: 0.3545, max_range: 120.0}
cameras:
  - {name: front, width: 1920, height: 1080, focal: 1900.0, x: 1.5, y: 0.0, z: 0.12, above_roof: true,
     yaw: 0.0, pitch: 2.0}
rsu_cameras:
  - {name: front, width: 1920, height: 1080, focal: 1900.0, x: 0.0, y: 0.0, z: 0.0, yaw: 0.0, pitch: 14.0}
