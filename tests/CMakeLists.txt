find_package(GTest REQUIRED)
include(GoogleTest)

# Independent reference integrator (shares only the vehicle data with the Bullet path).
add_library(docksim_reference STATIC
  support/reference_fossen.cpp
)
target_include_directories(docksim_reference PUBLIC support)
target_link_libraries(docksim_reference PUBLIC docksim)

add_executable(docksim_tests
  test_vehicle.cpp
  test_hydrodynamics.cpp
  test_thrusters.cpp
  test_current.cpp
  test_simulator_analytic.cpp
  test_energy.cpp
  test_hull_placement.cpp
  test_reference_agreement.cpp
  test_determinism.cpp
  test_scenario.cpp
  test_station_contacts.cpp
  test_reward.cpp
  test_success.cpp
  test_free_motion.cpp
  test_env.cpp
  test_vec_env.cpp
  test_thread_pool.cpp
  test_atomic_file.cpp
  test_output_dir.cpp
  test_rate_window.cpp
  test_thrust_energy.cpp
  test_coefficients.cpp
  test_start_scale.cpp
)
target_compile_definitions(docksim_tests PRIVATE
  DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DOCKSIM_CLI="$<TARGET_FILE:docksim_cli>")
target_include_directories(docksim_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src  # internals under test
  ${PROJECT_SOURCE_DIR}/tools/docksim)  # the CLI's pure helpers (rate_window.h)
target_link_libraries(docksim_tests PRIVATE docksim docksim_reference docksim_control nlohmann_json::nlohmann_json
  fmt::fmt GTest::gtest_main)  # fmt: test_scenario.cpp formats its expected messages
add_dependencies(docksim_tests docksim_cli)
gtest_discover_tests(docksim_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Closed-loop runs of hundreds of episodes (about a minute in a release build): label "slow",
# not run under the sanitizers.
add_executable(docksim_slow_tests test_baseline.cpp)
target_compile_definitions(docksim_slow_tests PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_slow_tests PRIVATE docksim docksim_control GTest::gtest_main)
gtest_discover_tests(docksim_slow_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 600)

# CLI tests: the docksim binary run as a user runs it.
add_test(NAME cli_tests
  COMMAND ${CMAKE_COMMAND} -E env DOCKSIM=$<TARGET_FILE:docksim_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_tests PROPERTIES LABELS cli)
add_test(NAME cli_render_tests
  COMMAND ${CMAKE_COMMAND} -E env DOCKSIM=$<TARGET_FILE:docksim_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_render_cli.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_render_tests PROPERTIES LABELS cli)
add_test(NAME outputs_cli_tests
  COMMAND ${CMAKE_COMMAND} -E env DOCKSIM=$<TARGET_FILE:docksim_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_outputs_cli.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(outputs_cli_tests PROPERTIES LABELS cli)
add_test(NAME map_cli_tests
  COMMAND ${CMAKE_COMMAND} -E env DOCKSIM=$<TARGET_FILE:docksim_cli>
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_map_cli.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(map_cli_tests PROPERTIES LABELS cli)
# docksim_cli_test(NAME SCRIPT [ARGS...]): tests/cli/SCRIPT REPO_ROOT ARGS... with DOCKSIM set, label cli.
function(docksim_cli_test name script)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env DOCKSIM=$<TARGET_FILE:docksim_cli>
            bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script} ${PROJECT_SOURCE_DIR} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS cli)
endfunction()
docksim_cli_test(report_timeseries_tests test_report_timeseries.sh)
# cmake --install into a temporary prefix, moved, run from another directory (needs the whole
# build: the CLI and, when DOCKSIM_PYTHON, the extension).
docksim_cli_test(install_tests test_install.sh ${CMAKE_BINARY_DIR} ${DOCKSIM_PYTHON})

# Golden hashes hold for the -O3 -march=native release flavour only (see test_determinism.cpp).
if(DOCKSIM_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_definitions(docksim_tests PRIVATE DOCKSIM_GOLDEN_FLAVOUR=1)
endif()
add_subdirectory(mesh)
add_subdirectory(render)
add_subdirectory(sensing)
add_subdirectory(agents)
add_subdirectory(sweep)

# ThreadSanitizer (cmake --preset tsan; .ci/run): the tests of the code that runs on threads —
# the thread pool, the vector environment on 1–3 threads (docking environments stepped side by
# side), training on two threads (TD3's and SAC's twin critics, PPO's environments) — in one
# program, so the preset builds the engine and agents once more and nothing else. Label tsan.
if(DOCKSIM_TSAN_TESTS)
  add_executable(docksim_tsan_tests test_thread_pool.cpp test_vec_env.cpp agents/test_rl_resume.cpp)
  target_compile_definitions(docksim_tsan_tests PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(docksim_tsan_tests PRIVATE docksim docksim_rl GTest::gtest_main)
  gtest_discover_tests(docksim_tsan_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "ThreadPool.*:VecEnv.*:RlThreads.*"
                       PROPERTIES LABELS tsan TIMEOUT 900)
endif()
