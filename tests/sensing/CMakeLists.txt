# Occupancy maps and sonar (docksim_sensing): analytic ranges, voxel counts, .bt files, errors.
add_executable(docksim_sensing_tests
  test_voxelisation.cpp
  test_ray_casting.cpp
  test_sonar.cpp
  test_sensing_errors.cpp
  test_map_file_frame.cpp
)
# The voxeliser's internal triangle-box test is checked directly.
target_include_directories(docksim_sensing_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src/sensing)
target_compile_definitions(docksim_sensing_tests PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_sensing_tests PRIVATE docksim_sensing GTest::gtest_main)
gtest_discover_tests(docksim_sensing_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Sonar through scenario files and the environment: keys, errors, analytic ranges in the
# observation, seeding, sample-and-hold, collisions with obstacles.
add_executable(docksim_sensing_env_tests
  test_scenario_sensing.cpp
  test_env_sonar.cpp
)
target_include_directories(docksim_sensing_env_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(docksim_sensing_env_tests PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_sensing_env_tests PRIVATE docksim docksim_sensing docksim_scene GTest::gtest_main)  # scene: sonar_rays
gtest_discover_tests(docksim_sensing_env_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
