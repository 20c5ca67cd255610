#pragma once
/// `theo optimize`: the study's [optimize] table run by tools/run/optimize_study.hpp, its runs, the
/// optimum and its margins printed. Options parsed by tools/cli/options_optimize.cpp; the action
/// lives in the file-commands module (tools/cli/file_commands.hpp) with HDF5 and NLopt.
#include "tools/run/optimize_study.hpp"
#include "tools/run/task_ranks.hpp"

namespace theo::cli {

/// Runs `request` (on `ranks` when given, MPI) and prints the result; the exit code.
int run_optimize_command(run::OptimizeRequest request, run::TaskRanks* ranks);

}  // namespace theo::cli
