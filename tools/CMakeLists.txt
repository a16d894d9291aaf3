add_executable(docksim_cli
  docksim/main.cpp
  docksim/cmd_simulate.cpp
  docksim/cmd_run.cpp
  docksim/cmd_validate.cpp
  docksim/cmd_train.cpp
  docksim/cmd_eval.cpp
  docksim/cmd_map.cpp
  docksim/cmd_render.cpp
  docksim/cmd_report.cpp
  docksim/report_timeseries.cpp
  docksim/report_learning.cpp
  docksim/report_python.cpp
  docksim/data_dir.cpp
  docksim/run_writer.cpp
  docksim/controllers.cpp
  docksim/cmd_sweep.cpp
  docksim/cmd_compare.cpp
  docksim/sweep_cell.cpp
  docksim/sweep_pool.cpp
  docksim/sweep_slurm.cpp
  docksim/subprocess.cpp
  docksim/mpi_support.cpp
  docksim/interrupt.cpp
  docksim/option_checks.cpp
)
set_target_properties(docksim_cli PROPERTIES OUTPUT_NAME docksim)
target_link_libraries(docksim_cli PRIVATE docksim docksim_sensing docksim_control docksim_rl docksim_scene CLI11::CLI11 spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(docksim_cli PRIVATE DOCKSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(docksim_cli PRIVATE docksim_sweep)
if(DOCKSIM_MPI)
  target_link_libraries(docksim_cli PRIVATE docksim_mpi)
  target_compile_definitions(docksim_cli PRIVATE DOCKSIM_HAVE_MPI=1)
endif()

# The binary in <prefix>/bin, the scripts it runs (report, sweep) in <prefix>/share/docksim/tools.
install(TARGETS docksim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS plot_learning_curves.py plot_timeseries.py plot_sweep.py
        DESTINATION ${DOCKSIM_INSTALL_DATADIR}/tools)
