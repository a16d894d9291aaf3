# Google Benchmark programs. Results are committed under bench/results/<machine>/ as CSV;
# bench/run.sh runs them and prints the ratios against the in-run baselines.
find_package(benchmark REQUIRED)

if(TARGET docksim_reference)
  add_executable(docksim_bench_engine engine_bench.cpp)
  target_compile_definitions(docksim_bench_engine PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(docksim_bench_engine PRIVATE docksim docksim_reference benchmark::benchmark)
endif()

# Sensing: rays/s of a 64-beam sonar scan and the cost per environment step with and without it.
add_executable(docksim_bench_sensing sensing_bench.cpp)
target_compile_definitions(docksim_bench_sensing PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_bench_sensing PRIVATE docksim docksim_sensing benchmark::benchmark)

add_executable(docksim_bench_env env_bench.cpp)
target_compile_definitions(docksim_bench_env PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_bench_env PRIVATE docksim docksim_control benchmark::benchmark)

add_executable(docksim_bench_memory memory_bench.cpp)
target_compile_definitions(docksim_bench_memory PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_bench_memory PRIVATE docksim benchmark::benchmark)

# Renderer: one 1280x720 snapshot with context creation, and per frame of a 100-frame sequence.
add_executable(docksim_bench_render render_bench.cpp)
target_compile_definitions(docksim_bench_render PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_bench_render PRIVATE docksim_scene benchmark::benchmark)

# Episode videos on one core: a 150-step episode to MP4 at 1280x720 (and chase, and a small GIF).
add_executable(docksim_bench_video video_bench.cpp)
target_compile_definitions(docksim_bench_video PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_bench_video PRIVATE docksim_scene benchmark::benchmark)

# RL: TD3/SAC update cost, a PPO rollout + update, a 1e4-step TD3 training run.
add_executable(docksim_bench_rl rl_bench.cpp)
target_compile_definitions(docksim_bench_rl PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_bench_rl PRIVATE docksim_rl benchmark::benchmark)

# MuJoCo peer: the same DeepLeng in MuJoCo 2.2.2 (Debian libmujoco-dev), side by side with
# docksim's environment in one run. Built when MuJoCo is found at configure time.
find_package(mujoco QUIET)
if(mujoco_FOUND)
  add_executable(docksim_bench_mujoco mujoco_peer_bench.cpp)
  target_compile_definitions(docksim_bench_mujoco PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(docksim_bench_mujoco PRIVATE docksim mujoco::mujoco fmt::fmt benchmark::benchmark)
else()
  message(STATUS "MuJoCo not found (Debian: libmujoco-dev): bench/docksim_bench_mujoco is not built")
endif()

# Soak: 1e6 random-action steps planar and 6-DOF in a 0.45 m/s cross-current, every state checked
# (not a Google Benchmark program; its figure: bench/results/<machine>/soak.csv).
add_executable(docksim_soak soak.cpp)
target_compile_definitions(docksim_soak PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_soak PRIVATE docksim)
