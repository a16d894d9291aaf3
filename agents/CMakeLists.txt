# Learning and control.
add_subdirectory(nn)            # Eigen neural-network core: docksim_nn
