# Google Benchmark programs. Results are committed under bench/results/<machine>/ as CSV;
# bench/run.sh runs them and prints the ratios against the in-run baselines.
find_package(benchmark REQUIRED)

if(TARGET docksim_reference)
  add_executable(docksim_bench_engine engine_bench.cpp)
  target_compile_definitions(docksim_bench_engine PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(docksim_bench_engine PRIVATE docksim docksim_reference benchmark::benchmark)
endif()

add_executable(docksim_bench_env env_bench.cpp)
target_compile_definitions(docksim_bench_env PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_bench_env PRIVATE docksim benchmark::benchmark)
