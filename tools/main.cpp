/// `theo`: launch-vehicle ascent trajectories and design sweeps. See README.md.
#include <CLI/CLI.hpp>
#include <iostream>

#include "engine/core/config_error.hpp"
#include "io/hdf5_error.hpp"
#include "io/hdf5_library.hpp"
#include "tools/cli_commands.hpp"
#include "theo/version.hpp"

namespace {

/// Runs the selected command: its exit code, 2 for bad input, 1 for an internal error.
int run(const theo::cli::Action& action) {
  try {
    return action ? action() : 2;
  } catch (const theo::ConfigError& e) {
    std::cerr << "theo: error: " << e.what() << "\n";
    return 2;
  } catch (const theo::io::H5Error& e) {
    std::cerr << "theo: error: " << e.what() << "\n";  // unwritable path, disk full, not our file
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "theo: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  theo::io::defer_hdf5_termination();  // see io/hdf5_library.hpp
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
  theo::cli::register_sweep(app, action);
  theo::cli::register_optimize(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // bad command line = bad input
  }
  const int rc = run(action);  // every HDF5 handle of the command is closed when it returns
  theo::io::terminate_hdf5();
  return rc;
}
