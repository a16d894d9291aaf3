# The 6-DOF "docking pyramid" task with sonar: a forward-looking sonar (a vertical fan pitched
# down), a horizontal fan and an altimeter over a flat seabed at 12 m, with two rocks and a pile.
# task.observe_sonar appends all 49 normalised ranges to the 17-value 6-DOF observation.
name: sonar-3d
description: DeepLeng 6-DOF docking with forward-looking sonar, fan and altimeter over a seabed
mode: 6dof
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
  pose: {position: [0.0, 0.0, 5.0], yaw: 0.0}
  mesh:
    file: ../assets/stations/funnel_station.obj
  collisions: true
  docking:
    goal: [0.0, 0.0, 0.0]
    region: {length: 3.5, half_angle_y: 0.4, half_angle_z: 0.3}
    # Docked = the nose in the bore (the capture volume: the funnel's 1.8 m tube, 10 mm inside
    # its 0.17 m inner wall) with the heading within 0.3 rad and the pitch within 0.3 rad. The station has
    # walls, so the paper's open-water box (|y| <= 1 m) would also count a nose lying beside the tube.
    capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}
    success: {type: capture, yaw_tolerance: 0.3, pitch_tolerance: 0.3, hold_steps: 1}
map:
  resolution: 0.05
  seabed: {depth: 12.0}      # [m] world z; the workspace reaches 9.5 m
  obstacles:                 # world frame (NED)
    - box: {center: [-6.0, -6.0, 11.0], half_extents: [1.0, 0.7, 1.0], yaw_deg: 35}   # rocks on the seabed
    - box: {center: [5.0, 4.5, 11.2], half_extents: [0.8, 1.2, 0.8]}
    - cylinder: {center: [-2.5, 8.0, 8.0], radius: 0.3, height: 8.0}                  # a pile, z 4..12 m
sensors:
  - name: fls
    type: forward_looking    # vertical fan in the body x-z plane
    pose: {position: [1.2, 0.0, 0.0], pitch_deg: -20}   # tilted 20 deg down
    beams: 32
    fov_deg: 60
    max_range: 20.0
    range_noise_std: 0.05
    update_rate_hz: 2.0
  - name: fan
    type: multibeam_fan
    pose: {position: [1.2, 0.0, 0.0]}
    beams: 16
    fov_deg: 120
    max_range: 15.0
    range_noise_std: 0.05
    update_rate_hz: 2.0
  - name: altimeter
    type: altimeter          # one beam straight down the body z axis
    pose: {position: [0.0, 0.0, 0.14]}
    max_range: 30.0
    range_noise_std: 0.02
    update_rate_hz: 1.0      # held for two 0.5 s steps
task:
  actuated: [surge, lat_rear, lat_front, vert_rear, vert_front]
  workspace: {x: [-9.0, 9.0], y: [-9.0, 9.0], z: [-4.5, 4.5]}
  spawn:
    type: band
    band: [7.0, 8.6]
    yaw_noise: 0.2
    depth: [-2.0, 2.0]
  observe_sonar: true
  reward:
    type: continuous
    w_thrust: [2.0, 5.0, 5.0, 5.0, 5.0]
outputs:
  dir: runs/sonar-3d
