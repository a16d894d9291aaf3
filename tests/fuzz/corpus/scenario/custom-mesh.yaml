# A user's own station: the funnel as a binary STL, placed off the origin and turned to face
# east-south-east, 6 m deep. Everything in the task is relative to the station frame, so the
# same controller and agents work unchanged. Replace `file` (and units/scale/y_up) with your mesh.
name: custom-mesh
description: The funnel station from an STL file, at (20, -10, 6) m facing yaw 110 deg
mode: planar
seed: 7
time: {control_step: 0.5, physics_step: 0.01, max_steps: 150}
vehicle: ../assets/vehicles/deepleng.yaml
station:
  pose: {position: [20.0, -10.0, 6.0], yaw_deg: 110.0}   # docking direction (station +x) points 110 deg from north
  mesh:
    file: ../assets/stations/funnel_station.stl
    units: m               # m | cm | mm: unit of the numbers in the file
    scale: 1.0             # extra factor after the unit conversion
    y_up: false            # true for Y-up exports (glTF, many tools)
    pose: {position: [0, 0, 0], yaw: 0.0}                 # mesh frame in the station frame
  docking:
    goal: [0.0, 0.0, 0.0]
    region: {length: 3.5, half_angle_y: 0.4}
    # Docked = the nose in the bore: the capture volume is the funnel's 1.8 m tube, 10 mm inside
    # its 0.17 m inner wall, in the station frame (with your own mesh, give your bore or garage;
    # `docksim validate` refuses a volume that cuts a wall or leaves the mesh).
    capture_volume: {shape: cylinder, radius: 0.16, x_range: [-1.8, 0.0]}
    success: {type: capture, yaw_tolerance: 0.3, hold_steps: 1}
task:
  actuated: [surge, lat_rear, lat_front]
  workspace: {x: [-12.0, 10.0], y: [-10.0, 10.0]}
  spawn: {type: uniform_ring, ring: [7.0, 9.0], yaw_noise: 0.3}
  reward: {type: continuous, w_thrust: [2.0, 5.0, 5.0]}
outputs:
  dir: runs/custom-mesh
