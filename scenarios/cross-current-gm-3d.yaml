# The 6-DOF docking task (pyramid-3d.yaml) in the slowly varying cross-current of
# cross-current-gm-2d.yaml: speed mean 0.3 m/s (0.15-0.45), direction east +-0.5 rad,
# Gauss-Markov (first-order Ornstein-Uhlenbeck, seeded per episode), horizontal. Not in the paper.
name: cross-current-gm-3d
description: The 6-DOF docking task (pyramid-3d) in a Gauss-Markov cross-current of mean 0.3 m/s
mode: 6dof
seed: 0
time:
  control_step: 0.5
  physics_step: 0.01
  max_steps: 150
water:
  density: 1028.0
current:
  type: gauss_markov         # Ornstein-Uhlenbeck on speed and direction (UUV Simulator's names)
  speed: {mean: 0.3, min: 0.15, max: 0.45, mu: 0.05, noise: 0.02}           # [m/s], [1/s], [m/s/sqrt(s)]
  horizontal_angle: {mean: 1.5708, min: 1.0, max: 2.1, mu: 0.05, noise: 0.05} # [rad] flowing east (across the axis) +-0.5 rad
  vertical_angle: {mean: 0.0, min: 0.0, max: 0.0}                           # [rad] horizontal flow
vehicle: ../assets/vehicles/deepleng.yaml
station:
  pose: {position: [0.0, 0.0, 5.0], yaw: 0.0}   # 5 m deep so that starts 2 m shallower stay submerged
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
task:
  actuated: [surge, lat_rear, lat_front, vert_rear, vert_front]
  workspace: {x: [-9.0, 9.0], y: [-9.0, 9.0], z: [-4.5, 4.5]}   # [m] station frame (z down)
  spawn:
    type: band
    band: [7.0, 8.6]
    yaw_noise: 0.2
    depth: [-2.0, 2.0]     # [m] offset from the station's depth
  reward:
    type: continuous
    w_distance_outside: 30.0
    w_distance_inside: 5.0
    w_thrust: [2.0, 5.0, 5.0, 5.0, 5.0]
    w_y: 1.2
    w_yaw: 1.3
    w_z: 1.2
    w_pitch: 1.3
    goal: 15000.0
    violation: -25000.0
outputs:
  dir: runs/cross-current-gm-3d
