/// Options of `theo optimize` (tools/cli/cmd_optimize.hpp); the action is a file command
/// (tools/cli/file_commands.hpp). Help defaults come from the constants.
#include <memory>

#include "engine/core/number_text.hpp"
#include "tools/cli/cli_commands.hpp"
#include "tools/cli/file_commands.hpp"

namespace theo::cli {

void register_optimize(CLI::App& app, Action& action, run::TaskRanks* ranks) {
  auto a = std::make_shared<run::OptimizeRequest>();
  CLI::App* cmd = app.add_subcommand("optimize", "Find the lightest design that reaches the target within the limits ([optimize])");
  cmd->add_option("study", a->study, "study file (TOML) with an [optimize] table")->required();
  cmd->add_option("-o,--output", a->output, "results file (HDF5)")->required();
  cmd->add_option("--seeds", a->seeds_file, "sweep results file: start from its best cases")->check(CLI::ExistingFile);
  cmd->add_option("--top", a->top, "seeds per integer combination (default: optimize.seeds)")->check(CLI::Range(1, 10000));
  cmd->add_flag("--study-seed", a->study_seed, "start from the study's own values only (skip any seed sweep)");
  cmd->add_option("--threads", a->threads, "worker threads (per MPI rank; default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option_function<double>(
         "--spread-min-ms", [a](double ms) { a->spread_min_s = ms * 1e-3; },
         "under MPI: spread a gradient's flights over idle ranks only if the part given away would take at least "
         "this long (default " + number_text(run::kDefaultMinSpread_s * 1e3) + "; 0: always)")
      ->check(CLI::Range(0.0, 1.0e6));
  cmd->add_option_function<std::uint64_t>(
      "--seed", [a](std::uint64_t seed) { a->seed = seed; },
      "random streams of the global search (default: optimize.seed); the same seed gives the same file on any "
      "thread or rank count");
  cmd->add_flag("--overwrite", a->overwrite, "replace an existing results file");
  cmd->add_option("--set", a->sets, "override a study value: key.path=value (repeatable)");
  cmd->callback([a, &action, ranks] { action = [a, ranks] { return file_commands().optimize(*a, ranks); }; });
}

}  // namespace theo::cli
