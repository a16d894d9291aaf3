# paper-2d-shaped (the planar task with docksim's docking-axis shaping) with domain randomisation
# of the water and the vehicle, drawn per episode: a constant current of 0-0.4 m/s in any
# direction, and the vehicle's added mass and damping scaled by factors uniform in [0.8, 1.2]
# (scenarios/README.md "coefficients"). For training policies that hold up in currents and on a
# vehicle whose coefficients are off (issue 12's robustness table). Otherwise paper-2d-shaped.yaml.
name: paper-2d-shaped-dr
description: paper-2d-shaped with domain randomisation per episode (a constant current of 0-0.4 m/s in any direction; added mass and damping x 0.8-1.2)
mode: planar
seed: 0
time:
  control_step: 0.5        # [s] the paper's agent step
  physics_step: 0.01       # [s] Bullet substep (50 per control step)
  max_steps: 150           # the paper's evaluation episodes
water:
  density: 1028.0          # [kg/m^3]
current:                   # a random constant current per episode (as paper-2d-current-dr.yaml)
  type: gauss_markov
  speed: {mean: 0.2, min: 0.0, max: 0.4, initial: uniform}                       # [m/s]
  horizontal_angle: {mean: 0.0, min: -3.14159265, max: 3.14159265, initial: uniform}  # [rad] from north
  vertical_angle: {mean: 0.0}                                                     # horizontal flow
vehicle: ../assets/vehicles/deepleng.yaml
coefficients: {added_mass: [0.8, 1.2], damping: [0.8, 1.2]}   # per episode, uniform (scenarios/README.md)
station:
  pose: {position: [0.0, 0.0, 2.0], yaw: 0.0}   # station frame: at the origin, 2 m deep, opening facing -x
  mesh:
    file: ../assets/stations/funnel_station.obj  # origin = nose goal, 1.8 m inside the 0.34 m bore
    units: m
  collisions: true
  docking:
    goal: [0.0, 0.0, 0.0]                          # nose at the station origin, heading +x
    region: {length: 3.5, half_angle_y: 0.4, half_angle_z: 0.3}
    # Docked = the nose in the bore (the capture volume: the funnel's 1.8 m tube, 10 mm inside
    # its 0.17 m inner wall) with the heading within 0.3 rad. The station has
    # walls, so the paper's open-water box (|y| <= 1 m) would also count a nose lying beside the tube.
    capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}
    success: {type: capture, yaw_tolerance: 0.3, hold_steps: 1}
task:
  actuated: [surge, lat_rear, lat_front]           # the paper's 3 actions
  workspace: {x: [-9.0, 9.0], y: [-9.0, 9.0]}      # [m] nose, station frame
  spawn:
    type: band
    band: [7.0, 8.6]       # [m] |x| and |y| each, four quadrants
    yaw_noise: 0.2         # [rad] std around pointing at the station
  terminate_on_collision: false
  reward:
    type: continuous
    w_distance_outside: 30.0
    w_distance_inside: 5.0
    w_thrust: [2.0, 5.0, 5.0]
    w_y: 1.2
    w_yaw: 1.3
    goal: 15000.0
    violation: -25000.0
    shaping: {type: docking_axis, weight: 1000.0, gamma: 0.99}   # gamma: the agents' discount factor
outputs:
  dir: runs/paper-2d-shaped-dr
