add_executable(docksim_cli
  docksim/main.cpp
  docksim/cmd_simulate.cpp
)
set_target_properties(docksim_cli PROPERTIES OUTPUT_NAME docksim)
target_link_libraries(docksim_cli PRIVATE docksim CLI11::CLI11 spdlog::spdlog fmt::fmt)
