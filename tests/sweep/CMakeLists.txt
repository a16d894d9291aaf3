# Sweeps (agents/sweep/), rliable's metrics (agents/rliable_metrics.h), data-parallel PPO over
# MPI (agents/mpi/), and docksim sweep on its three executors. Labels: unit, cli, mpi (mpirun -n 2
# on this machine). With DOCKSIM_REQUIRE_CLUSTER_TESTS=1 in the environment a missing mpirun
# fails the mpi tests instead of skipping them.
add_executable(docksim_sweep_tests test_sweep_spec.cpp test_cell_claim.cpp test_rliable_metrics.cpp)
target_compile_definitions(docksim_sweep_tests PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_sweep_tests PRIVATE docksim_sweep GTest::gtest_main)
gtest_discover_tests(docksim_sweep_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

set(sweep_env DOCKSIM=$<TARGET_FILE:docksim_cli> DOCKSIM_PYTHON=/usr/bin/python3)
add_test(NAME sweep_cli_tests
  COMMAND ${CMAKE_COMMAND} -E env ${sweep_env} bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_cli.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_cli_tests PROPERTIES LABELS cli TIMEOUT 900)

# ---- mpi: OpenMPI on localhost (as root: OpenMPI's two variables allow it) -------------------
set(mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)
if(DOCKSIM_MPI AND MPIEXEC_EXECUTABLE)
  add_executable(docksim_mpi_tests test_mpi_ppo.cpp)
  target_link_libraries(docksim_mpi_tests PRIVATE docksim_rl docksim_mpi GTest::gtest)
  add_test(NAME mpi_ppo_tests
    COMMAND ${CMAKE_COMMAND} -E env ${mpi_env} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2
            $<TARGET_FILE:docksim_mpi_tests>)
  add_test(NAME mpi_sweep_tests
    COMMAND ${CMAKE_COMMAND} -E env ${sweep_env} ${mpi_env} MPIRUN=${MPIEXEC_EXECUTABLE}
            bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_mpi.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(mpi_ppo_tests mpi_sweep_tests PROPERTIES LABELS mpi TIMEOUT 900)
else()
  add_test(NAME mpi_tests COMMAND bash -c "echo 'skipped: docksim was built without MPI (install openmpi-bin and \
libopenmpi-dev, then configure again: DOCKSIM_MPI turns on)'; [ -z \"$DOCKSIM_REQUIRE_CLUSTER_TESTS\" ] && exit 77; exit 1")
  set_tests_properties(mpi_tests PROPERTIES LABELS mpi SKIP_RETURN_CODE 77)
endif()
