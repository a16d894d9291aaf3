# Learning and control.
add_subdirectory(nn)            # Eigen neural-network core: docksim_nn

# Controllers (the interface, the classical LOS + PID baseline) and episode rollouts.
add_library(docksim_control STATIC baseline/los_pid.cpp rollout.cpp)
target_include_directories(docksim_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksim_control PUBLIC docksim)
