# A fuzz seed: assets/vehicles/deepleng.yaml with added_mass, linear_damping, forward_speed_damping, quadratic_damping times 1.2 (formerly written by tools/robustness.py).
# DeepLeng AUV (DFKI), as modelled in the authors' UUV Simulator "fossen" plugin.
# Source of every number: ../../../shared/paper/facts.md (from the paper authors' public code).
#
# docksim convention (see README.md beside this file): SNAME body frame (x forward,
# y starboard, z down) about the body origin; added mass and damping are POSITIVE (they sit on
# the left-hand side of Fossen's equation). The URDF gave the CG at z = -0.025 m and the CB at
# z = +0.025 m in its z-up frame; here they are converted to z down.
#
# One deliberate change from the original: the forward-speed damping term uses |u| instead of
# UUV Simulator's signed u. With the signed term the surge damping 15.51 + 15.51 u + 7.81 |u|
# turns negative below u = -2 m/s and full reverse thrust (58.95 N) exceeds the largest reverse
# damping force (about 7.8 N near u = -1 m/s): the vehicle accelerates backwards without bound.
# With |u| reverse motion is damped like forward motion (top speed 1.292 m/s either way).
name: deepleng
description: DeepLeng AUV, 3.0 m x 0.28 m torpedo hull, 5 thrusters
convention: docksim
mass: 74.0                          # [kg]
inertia: {ixx: 1.1368, iyy: 87.0, izz: 87.0}   # about the CG, body axes [kg m^2]
center_of_gravity: [0.0, 0.0, 0.025]           # [m] 2.5 cm below the origin
center_of_buoyancy: [0.0, 0.0, -0.025]         # [m] 2.5 cm above the origin
volume: 0.074                       # [m^3]
neutrally_buoyant: true             # buoyancy = weight (UUV Simulator's flag; rho g V would be 746 N vs 726 N)
added_mass: [8.88, 221.664, 221.664, 0.084, 55.416, 55.416]        # diagonal [kg, kg, kg, kg m^2 x3]
linear_damping: [18.612, 25.776, 25.776, 12, 38.4, 38.4]      # diagonal D_l
forward_speed_damping: [18.612, 25.776, 25.776, 12, 38.4, 38.4]  # diagonal D_u, times |u| (see above)
forward_speed_term: absolute
quadratic_damping: [9.372, 935.28, 935.28, 18, 2424, 2424]   # diagonal D_q, times |nu_i|
hull: {length: 3.0, diameter: 0.28, center: [-0.15, 0.0, 0.0]}  # nose tip at x = +1.35 m
nose: [1.35, 0.0, 0.0]              # [m] the point the docking task tracks
# Thrusters: thrust = 0.00262 n |n| [N] with n in rpm, |n| <= 150 rpm (58.95 N), clamp 60 N.
# A positive command pushes along `direction`.
thrusters:
  - {name: surge,      position: [-1.49, 0, 0],  direction: [1, 0, 0], max_rpm: 150, thrust_coefficient: 0.00262, max_thrust: 60, dynamics: {type: zero_order}}
  - {name: lat_rear,   position: [-0.857, 0, 0], direction: [0, 1, 0], max_rpm: 150, thrust_coefficient: 0.00262, max_thrust: 60, dynamics: {type: zero_order}}
  - {name: lat_front,  position: [0.998, 0, 0],  direction: [0, 1, 0], max_rpm: 150, thrust_coefficient: 0.00262, max_thrust: 60, dynamics: {type: zero_order}}
  - {name: vert_rear,  position: [-0.703, 0, 0], direction: [0, 0, 1], max_rpm: 150, thrust_coefficient: 0.00262, max_thrust: 60, dynamics: {type: zero_order}}
  - {name: vert_front, position: [0.815, 0, 0],  direction: [0, 0, 1], max_rpm: 150, thrust_coefficient: 0.00262, max_thrust: 60, dynamics: {type: zero_order}}
