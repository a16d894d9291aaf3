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
)
target_link_libraries(docksim_nn_tests PRIVATE docksim_nn GTest::gtest_main)
gtest_discover_tests(docksim_nn_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
