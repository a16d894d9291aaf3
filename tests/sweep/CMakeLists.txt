# Sweeps (agents/sweep/) and rliable's metrics (agents/rliable_metrics.h).
add_executable(docksim_sweep_tests test_sweep_spec.cpp test_cell_claim.cpp test_rliable_metrics.cpp)
target_compile_definitions(docksim_sweep_tests PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_sweep_tests PRIVATE docksim_sweep GTest::gtest_main)
gtest_discover_tests(docksim_sweep_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
