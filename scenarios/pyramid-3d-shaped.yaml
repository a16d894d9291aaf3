# pyramid-3d (the 6-DOF docking pyramid, R_continuous with z and pitch terms) plus docksim's
# potential-based shaping toward the docking axis (scenarios/README.md "Shaping": in 6 DOF the
# angle off the axis uses rho = |(y, z)|), as paper-2d-shaped.yaml does for the planar task; an
# ablation of issue 12. Otherwise pyramid-3d.yaml.
name: pyramid-3d-shaped
description: DeepLeng 6-DOF docking, R_continuous with z and pitch terms + docking-axis shaping (weight 1000 per rad)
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
    shaping: {type: docking_axis, weight: 1000.0, gamma: 0.99}   # gamma: the agents' discount factor
outputs:
  dir: runs/pyramid-3d-shaped
