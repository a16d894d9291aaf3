# docksim_core: the ground floor every other library stands on — errors and input limits, the
# YAML reader, CSV and atomic files, output directories, random numbers, the thread pool,
# kinematics and meshes (assimp, linked privately: only mesh_loader.cpp includes it). It needs no
# other docksim library, so no two libraries need each other (the asan preset builds them all as
# shared libraries with -Wl,--no-undefined to prove it).
add_library(docksim_core
  src/io/error.cpp
  src/io/input_limits.cpp
  src/io/yaml_reader.cpp
  src/io/csv_io.cpp
  src/io/output_dir.cpp
  src/util/random.cpp
  src/util/thread_pool.cpp
  src/math/kinematics.cpp
  src/mesh/mesh_loader.cpp
  src/mesh/ply_header.cpp
)
target_include_directories(docksim_core PUBLIC include PRIVATE src)
target_link_libraries(docksim_core
  PUBLIC Eigen3::Eigen docksim_flags
  PRIVATE assimp::assimp yaml-cpp fmt::fmt)
find_package(Threads REQUIRED)
target_link_libraries(docksim_core PUBLIC Threads::Threads)

# libdocksim: everything physical. Bullet is linked privately: its types never reach the
# public headers in include/docksim.
add_library(docksim
  src/vehicle/actions_csv.cpp
  src/sim/trajectory_io.cpp
  src/vehicle/vehicle.cpp
  src/vehicle/vehicle_yaml.cpp
  src/hydrodynamics/hydrodynamics.cpp
  src/thrusters/thrusters.cpp
  src/currents/current.cpp
  src/model/model.cpp
  src/model/state.cpp
  src/sim/body_acceleration.cpp
  src/sim/simulator.cpp
  src/physics/physics_world.cpp
  src/physics/free_motion.cpp
  src/physics/capsule_triangle.cpp
  src/station/station.cpp
  src/station/station_geometry.cpp
  src/station/segment_triangle.cpp
  src/scenario/scenario_yaml.cpp
  src/scenario/scenario_checks.cpp
  src/scenario/capture_checks.cpp
  src/scenario/map_yaml.cpp
  src/scenario/map_geometry.cpp
  src/scenario/scenario_map.cpp
  src/scenario/scenario_overrides.cpp
  src/scenario/scenario_diff.cpp
  src/vehicle/sensor_yaml.cpp
  src/task/reward.cpp
  src/task/spawn.cpp
  src/task/hull_placement.cpp
  src/task/free_surface.cpp
  src/task/docking_model.cpp
  src/task/env.cpp
  src/task/contact_quality.cpp
  src/task/success_tracker.cpp
  src/task/env_sensors.cpp
  src/task/vec_env.cpp
)
target_include_directories(docksim PUBLIC include PRIVATE src)
# Bit-identical to Bullet's own step only without floating-point contraction (free_motion.h).
set_source_files_properties(src/physics/free_motion.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(docksim
  PUBLIC docksim_core
  PRIVATE PkgConfig::BULLET yaml-cpp fmt::fmt)

# Modules with their own libraries (each wraps one third-party library).
add_subdirectory(src/render)    # OSMesa off-screen renderer: docksim_render
add_subdirectory(src/sensing)   # OctoMap occupancy maps and sonar: docksim_sensing
add_subdirectory(src/video)     # MP4 (FFmpeg) and GIF (giflib) writers: docksim_video
add_subdirectory(src/scene)     # figures of scenarios and runs, snapshots, figure videos: docksim_scene
# The environment's sonar observation and the scenario's map use docksim_sensing (OctoMap stays
# inside it), which stands on docksim_core alone.
target_link_libraries(docksim PRIVATE docksim_sensing)
