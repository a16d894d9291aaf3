# Sweeps (agents/sweep/), rliable's metrics (agents/include/docksim/agents/rliable_metrics.h), data-parallel PPO over
# MPI (agents/mpi/), and docksim sweep on its three executors. Labels: unit, cli, mpi (mpirun -n 2
# on this machine), slurm (a one-node Slurm cluster started by the test fixture).
# With DOCKSIM_REQUIRE_CLUSTER_TESTS=1 in the environment (.ci/run) a missing mpirun or Slurm
# fails the mpi and slurm tests instead of skipping them.
add_executable(docksim_sweep_tests test_sweep_spec.cpp test_cell_claim.cpp test_rliable_metrics.cpp
  test_sweep_compare.cpp)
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

# ---- slurm: slurmctld + slurmd + munged on this machine, started and stopped by the fixture -------
set(slurm_dir ${CMAKE_CURRENT_BINARY_DIR}/slurm-cluster)
add_test(NAME slurm_cluster_start COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster.sh start ${slurm_dir})
add_test(NAME slurm_sweep_tests
  COMMAND ${CMAKE_COMMAND} -E env ${sweep_env}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_slurm.sh ${PROJECT_SOURCE_DIR} ${slurm_dir})
add_test(NAME slurm_cluster_stop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster.sh stop ${slurm_dir})
set_tests_properties(slurm_cluster_start PROPERTIES LABELS slurm FIXTURES_SETUP slurm SKIP_RETURN_CODE 77 TIMEOUT 120)
set_tests_properties(slurm_sweep_tests PROPERTIES LABELS slurm FIXTURES_REQUIRED slurm SKIP_RETURN_CODE 77 TIMEOUT 900)
set_tests_properties(slurm_cluster_stop PROPERTIES LABELS slurm FIXTURES_CLEANUP slurm TIMEOUT 120)
