# The paper's planar task in a slowly varying ocean current (not in the paper).
# DeepLeng at the station's depth (2 m), roll = pitch = 0; surge, rear and front lateral
# thrusters; 0.5 s control steps, 150-step episodes; R_continuous with the final-code weights.
name: currents-gauss-markov
description: The paper's planar task in a Gauss-Markov current (mean 0.2 m/s from the east-north-east, slowly varying)
mode: planar
seed: 0
time:
  control_step: 0.5        # [s] the paper's agent step
  physics_step: 0.01       # [s] Bullet substep (50 per control step)
  max_steps: 150           # the paper's evaluation episodes
water:
  density: 1028.0          # [kg/m^3]
current:
  type: gauss_markov       # Ornstein-Uhlenbeck on speed and both angles, UUV Simulator's names
  speed: {mean: 0.2, min: 0.0, max: 0.4, mu: 0.05, noise: 0.02}             # [m/s], [1/s], [m/s/sqrt(s)]
  horizontal_angle: {mean: -2.7, min: -3.2, max: -2.2, mu: 0.05, noise: 0.05} # [rad] direction it flows to, from north towards east
  vertical_angle: {mean: 0.0, min: 0.0, max: 0.0}                            # [rad] horizontal flow
vehicle: ../assets/vehicles/deepleng.yaml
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
outputs:
  dir: runs/currents-gauss-markov
