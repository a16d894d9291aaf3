# Eigen neural-network core for the agents (float32 training, double for gradient checks).
# Users include "docksim/agents/nn/mlp.h" etc. (headers in agents/include/docksim/agents/nn/); only Eigen is needed.
add_library(docksim_nn
  activations.cpp
  adam.cpp
  allocator.cpp
  critic.cpp
  gaussian_policy.cpp
  grad_clip.cpp
  init.cpp
  linear.cpp
  losses.cpp
  mlp.cpp
  polyak.cpp
  random.cpp
  serialize.cpp
  split.cpp
  tanh_gaussian_policy.cpp
  tensor.cpp
)
target_include_directories(docksim_nn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(docksim_nn PUBLIC Eigen3::Eigen docksim_flags)
