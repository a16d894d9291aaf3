# The paper's planar docking task (Patil et al.), numbers from shared/paper/facts.md.
# DeepLeng at the station's depth (2 m), roll = pitch = 0; surge, rear and front lateral
# thrusters; 0.5 s control steps, 150-step episodes; R_anderlini (as reconstructed; see scenarios/README.md).
name: paper-2d-anderlini
description: The paper's planar task with the comparison reward R_anderlini (as reconstructed)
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
    type: anderlini        # Anderlini et al. 2019 as reconstructed from the paper authors' code (fixed weights)
outputs:
  dir: runs/paper-2d-anderlini
