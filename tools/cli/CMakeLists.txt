# tools/cli/: the `theo` command-line program (CLI11). Its commands live in a library so tests can
# call them; main.cpp wires them to the application layer and, under an MPI launcher, the MPI ranks.
add_library(theo_cli_lib STATIC
  cli_format.cpp cli_outputs.cpp cli_progress.cpp cli_python_plot.cpp cli_sweep_plane.cpp
  cli_tolerance_options.cpp cmd_atmosphere.cpp cmd_budget.cpp cmd_fly.cpp cmd_intersect.cpp cmd_optimize.cpp
  cmd_plot.cpp cmd_stage.cpp cmd_surface.cpp cmd_sweep.cpp)
target_include_directories(theo_cli_lib PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(theo_cli_lib PUBLIC theo_run theo_analysis CLI11::CLI11)
add_dependencies(theo_cli_lib theo_version)
# Plot scripts: found in this source tree by a theo of this build, else installed beside it.
set_source_files_properties(cli_python_plot.cpp PROPERTIES COMPILE_DEFINITIONS
  "THEO_SOURCE_TREE=\"${PROJECT_SOURCE_DIR}\";THEO_BUILD_DIR=\"${CMAKE_BINARY_DIR}\";THEO_PLOT_DIR_FROM_BIN=\"${THEO_PLOT_DIR_FROM_BIN}\"")
