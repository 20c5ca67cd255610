/// `theo`: launch-vehicle ascent trajectories and design sweeps. See README.md.
#include <CLI/CLI.hpp>
#include <iostream>

#include "engine/core/config_error.hpp"
#include "io/hdf5/hdf5_error.hpp"
#include "io/hdf5/hdf5_library.hpp"
#include "tools/cli/cli_commands.hpp"
#include "theo/version.hpp"
#if THEO_WITH_MPI
#include "tools/mpi/mpi_session.hpp"
#include "tools/mpi/mpi_task_ranks.hpp"
#endif

int main(int argc, char** argv) {
  theo::hdf5::defer_hdf5_termination();  // see io/hdf5/hdf5_library.hpp
#if THEO_WITH_MPI
  // Under mpirun/srun: MPI for the whole process (before parsing: MPI_Init may edit argv).
  theo::mpi::Session mpi(argc, argv);
  theo::mpi::MpiTaskRanks mpi_tasks(mpi);
  theo::run::TaskRanks* tasks = mpi.size() > 1 ? &mpi_tasks : nullptr;
#else
  theo::run::TaskRanks* tasks = nullptr;
#endif
  CLI::App app{"THEO: launch-vehicle ascent trajectories and design-space sweeps"};
  app.require_subcommand(1);
  app.set_version_flag("--version", theo::kEngineVersion);
  theo::cli::Action action;
  theo::cli::register_atmosphere(app, action);
  theo::cli::register_budget(app, action);
  theo::cli::register_stage(app, action);
  theo::cli::register_fly(app, action);
  theo::cli::register_surface(app, action);
  theo::cli::register_intersect(app, action);
  theo::cli::register_plot(app, action);
  theo::cli::register_sweep(app, action, tasks);
  theo::cli::register_optimize(app, action, tasks);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // bad command line = bad input
  }
  std::string error;  // "error: ..." or "internal error: ..."
  int rc = 2;
  try {
    rc = action ? action() : 2;
  } catch (const theo::ConfigError& e) {
    error = std::string("error: ") + e.what();
  } catch (const theo::hdf5::H5Error& e) {
    error = std::string("error: ") + e.what();  // unwritable path, disk full, not our file
  } catch (const std::exception& e) {
    error = std::string("internal error: ") + e.what();
    rc = 1;
  }
  // Every HDF5 handle of the command is closed here (RAII), on every path.
  theo::hdf5::terminate_hdf5();
  if (error.empty()) return rc;
#if THEO_WITH_MPI
  // A failure on one rank must not leave the others waiting; rank 0 reports for all.
  if (tasks && (app.got_subcommand("sweep") || app.got_subcommand("optimize")) && !mpi_tasks.settle_failure(error)) {
    return rc;
  }
#endif
  std::cerr << "theo: " << error << "\n";
  return rc;
}
