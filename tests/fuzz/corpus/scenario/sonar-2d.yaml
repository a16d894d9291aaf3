# The paper's planar docking task with sonar: a 32-beam forward fan sees the funnel station, a
# pile and a moored box, and its normalised ranges are appended to the observation
# (task.observe_sonar). The station, obstacles and a flat seabed at 6 m are voxelised once into an
# OctoMap occupancy map (0.05 m); the obstacles and the seabed are also collision bodies.
name: sonar-2d
description: DeepLeng planar docking with a 32-beam forward-looking fan sonar in its observation
mode: planar
seed: 0
time:
  control_step: 0.5
  physics_step: 0.01
  max_steps: 150
water:
  density: 1028.0
current:
  type: none
vehicle: ../assets/vehicles/deepleng.yaml
station:
  pose: {position: [0.0, 0.0, 2.0], yaw: 0.0}
  mesh:
    file: ../assets/stations/funnel_station.obj
  collisions: true
  docking:
    goal: [0.0, 0.0, 0.0]
    region: {length: 3.5, half_angle_y: 0.4, half_angle_z: 0.3}
    # Docked = the nose in the bore (the capture volume: the funnel's 1.8 m tube, 10 mm inside
    # its 0.17 m inner wall) with the heading within 0.3 rad. The station has
    # walls, so the paper's open-water box (|y| <= 1 m) would also count a nose lying beside the tube.
    capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}
    success: {type: capture, yaw_tolerance: 0.3, hold_steps: 1}
map:
  resolution: 0.05           # [m] voxel edge
  seabed: {depth: 6.0}       # [m] flat seabed, world z (NED, down)
  obstacles:                 # world frame (NED); bounds default to the workspace + 2 m
    - cylinder: {center: [-2.5, -8.0, 3.5], radius: 0.3, height: 5.0}         # a pile, z 1..6 m
    - box: {center: [5.0, 0.0, 4.0], half_extents: [0.5, 1.5, 2.0], yaw_deg: 20}  # behind the station
sensors:
  - name: fan
    type: multibeam_fan      # horizontal fan in the body x-y plane
    pose: {position: [1.2, 0.0, 0.0]}   # [m] near the nose, level
    beams: 32
    fov_deg: 120
    max_range: 15.0          # [m]
    range_noise_std: 0.05    # [m] Gaussian, seeded from the episode's seed
    update_rate_hz: 2.0      # one scan per 0.5 s control step
task:
  actuated: [surge, lat_rear, lat_front]
  workspace: {x: [-9.0, 9.0], y: [-9.0, 9.0]}
  spawn:
    type: band
    band: [7.0, 8.6]
    yaw_noise: 0.2
  observe_sonar: true        # observation: the paper's 9 values + fan_beam00..fan_beam31 in [0, 1]
  reward:
    type: continuous
    w_thrust: [2.0, 5.0, 5.0]
outputs:
  dir: runs/sonar-2d
