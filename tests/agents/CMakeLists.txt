# Unit tests of the agents' Eigen nn core (agents/nn): every gradient against finite
# differences, initialisers, optimiser, policies, losses, serialisation, allocation.
add_executable(docksim_nn_tests
  test_nn_alloc.cpp
  test_nn_gaussian.cpp
  test_nn_init.cpp
  test_nn_layers.cpp
  test_nn_losses_offpolicy.cpp
  test_nn_losses_ppo.cpp
  test_nn_optim.cpp
  test_nn_serialize.cpp
  test_nn_split.cpp
)
target_link_libraries(docksim_nn_tests PRIVATE docksim_nn GTest::gtest_main)
gtest_discover_tests(docksim_nn_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The RL algorithms, buffers, trainer, policy files and CLI (agents/*.cpp, docksim train/eval).
# Learning tests train on the toy point-reach task with small networks (seconds in Release).
add_executable(docksim_rl_tests
  test_algorithms.cpp
  test_policy_file.cpp
  test_rl_components.cpp
  test_rl_learning.cpp
  test_rl_n_step.cpp
  test_rl_resume.cpp
  test_shipped_policy.cpp
)
target_compile_definitions(docksim_rl_tests PRIVATE
  DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DOCKSIM_CLI="$<TARGET_FILE:docksim_cli>")
target_link_libraries(docksim_rl_tests PRIVATE docksim_rl GTest::gtest_main)
add_dependencies(docksim_rl_tests docksim_cli)
gtest_discover_tests(docksim_rl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# docksim train / eval / run --controller through the binary.
add_executable(docksim_rl_cli_tests test_rl_cli.cpp test_true_docks.cpp)
target_compile_definitions(docksim_rl_cli_tests PRIVATE
  DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DOCKSIM_CLI="$<TARGET_FILE:docksim_cli>")
target_link_libraries(docksim_rl_cli_tests PRIVATE docksim_rl nlohmann_json::nlohmann_json fmt::fmt GTest::gtest_main)
add_dependencies(docksim_rl_cli_tests docksim_cli)
gtest_discover_tests(docksim_rl_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
