/// `theo`: launch-vehicle ascent trajectories and design sweeps. See README.md.
#include <CLI/CLI.hpp>
#include <iostream>

#include "engine/core/config_error.hpp"
#include "io/hdf5_error.hpp"
#include "tools/cli_commands.hpp"
#include "theo/version.hpp"

int main(int argc, char** argv) {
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
