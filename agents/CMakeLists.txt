# Learning and control.
add_subdirectory(nn)            # Eigen neural-network core: docksim_nn

# Controllers (the interface, the classical LOS + PID baseline) and episode rollouts.
add_library(docksim_control baseline/los_pid.cpp baseline/current_observer.cpp rollout.cpp episode_json.cpp)
target_include_directories(docksim_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(docksim_control PUBLIC docksim nlohmann_json::nlohmann_json)

# Deep RL: TD3, SAC, PPO, their buffers, the training loop, policy files (numpy-readable .npz).
find_package(ZLIB REQUIRED)
add_library(docksim_rl
  agent.cpp
  algorithms.cpp
  archive.cpp
  config.cpp
  data_parallel.cpp
  eval_stats.cpp
  npz.cpp
  obs_normalizer.cpp
  policy_controller.cpp
  policy_file.cpp
  policy_scenario.cpp
  ppo.cpp
  n_step.cpp
  replay_buffer.cpp
  rliable_metrics.cpp
  rollout_buffer.cpp
  sac.cpp
  sha256.cpp
  td3.cpp
  toy_env.cpp
  trainer.cpp
  training_run.cpp
)
target_include_directories(docksim_rl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(docksim_rl
  PUBLIC docksim docksim_nn docksim_control nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt yaml-cpp ZLIB::ZLIB)

# Sweeps (sweep/): sweep files, cell claims, aggregation over a sweep directory.
add_library(docksim_sweep sweep/sweep_spec.cpp sweep/cell_claim.cpp sweep/sweep_status.cpp
  sweep/sweep_aggregate.cpp sweep/sweep_outputs.cpp sweep/sweep_tables.cpp sweep/sweep_compare.cpp)
target_include_directories(docksim_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(docksim_sweep PUBLIC docksim_rl PRIVATE fmt::fmt yaml-cpp)

# MPI (mpi/): the one module that includes <mpi.h> (DOCKSIM_MPI, top-level CMakeLists.txt).
if(DOCKSIM_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(docksim_mpi mpi/mpi_world.cpp)
  target_include_directories(docksim_mpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(docksim_mpi PUBLIC docksim_flags PRIVATE MPI::MPI_CXX fmt::fmt)
endif()
