# The paper's planar task as its simulation scored it: paper-2d without the station's walls
# (collisions: false; the funnel is still drawn) and with the paper's open-water success box
# (shared/paper/facts.md "Success": nose in the docking triangle with -1 <= x <= 0, |y| <= 1 m,
# |yaw| <= 0.3 rad). Everything else is paper-2d's. No walls means no nose beside the tube: the
# box here is the paper's own measure, not a claim that the vehicle is in a bore. Used for the
# "wall-less" cells of issue 12's experiment (docs/results.md).
name: paper-2d-wallless
description: DeepLeng planar docking as the paper scored it (no station walls, the paper's box)
mode: planar
seed: 0
time:
  control_step: 0.5        # [s] the paper's agent step
  physics_step: 0.01       # [s] Bullet substep (50 per control step)
  max_steps: 150           # the paper's evaluation episodes
water:
  density: 1028.0          # [kg/m^3]
current:
  type: none
vehicle: ../assets/vehicles/deepleng.yaml
station:
  pose: {position: [0.0, 0.0, 2.0], yaw: 0.0}   # station frame: at the origin, 2 m deep, opening facing -x
  mesh:
    file: ../assets/stations/funnel_station.obj  # origin = nose goal, 1.8 m inside the 0.34 m bore
    units: m
  collisions: false       # the station is drawn but nothing collides with it
  docking:
    goal: [0.0, 0.0, 0.0]                          # nose at the station origin, heading +x
    region: {length: 3.5, half_angle_y: 0.4, half_angle_z: 0.3}
    # The paper's box: inside the region, -1 <= x - goal_x <= 0, |y| <= 1 m, |yaw| <= 0.3 rad.
    success: {type: paper_box, x_range: [-1.0, 0.0], y_tolerance: 1.0, yaw_tolerance: 0.3, hold_steps: 1}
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
  dir: runs/paper-2d-wallless
