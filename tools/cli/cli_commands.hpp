#pragma once
/// Each `theo` subcommand registers itself on the CLI11 app; `main` lists them in one place.
/// A command's callback returns the process exit code: 0 done, 2 bad input, 1 internal error.
#include <CLI/CLI.hpp>
#include <functional>

namespace theo::run {
class TaskRanks;
}  // namespace theo::run

namespace theo::cli {

/// Where a subcommand stores its action; main runs the selected one.
using Action = std::function<int()>;

void register_atmosphere(CLI::App& app, Action& action);
void register_budget(CLI::App& app, Action& action);
void register_stage(CLI::App& app, Action& action);
void register_fly(CLI::App& app, Action& action);
void register_surface(CLI::App& app, Action& action);
void register_intersect(CLI::App& app, Action& action);
void register_plot(CLI::App& app, Action& action);
void register_reference(CLI::App& app, Action& action);
/// `ranks`: the MPI ranks of this run (tools/mpi/), or null when the sweep runs in this process alone.
void register_sweep(CLI::App& app, Action& action, run::TaskRanks* ranks = nullptr);
/// `ranks`: the MPI ranks of this run (tools/mpi/), or null when the optimization runs in this process alone.
void register_optimize(CLI::App& app, Action& action, run::TaskRanks* ranks = nullptr);

}  // namespace theo::cli
