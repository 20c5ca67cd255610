/// `theo reference`: every section and key a study file takes, with units, admissible values and
/// defaults, as markdown (io/study/study_schema.hpp); docs/study_reference.md is its output.
#include <iostream>

#include "io/study/study_schema.hpp"
#include "tools/cli/cli_commands.hpp"

namespace theo::cli {

void register_reference(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand("reference", "Print every study-file section and key (units, values, defaults) "
                                                  "as markdown (docs/study_reference.md)");
  cmd->callback([&action] {
    action = [] {
      std::cout << study_reference_markdown();
      return std::cout ? 0 : 1;
    };
  });
}

}  // namespace theo::cli
