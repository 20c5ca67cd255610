/// Options of `theo intersect` (tools/cli/cmd_intersect.hpp); the action is a file command
/// (tools/cli/file_commands.hpp).
#include <memory>

#include "tools/cli/cli_commands.hpp"
#include "tools/cli/cli_tolerance_options.hpp"
#include "tools/cli/file_commands.hpp"

namespace theo::cli {

void register_intersect(CLI::App& app, Action& action) {
  auto o = std::make_shared<IntersectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "intersect", "Intersection curves of the burnout surfaces with their target planes and candidate "
                   "solutions, grouped by a third axis (thesis 6.1.3, Figs. 6.4, 7.4)");
  cmd->footer(
      "Per group: a total-degree-4 polynomial fitted near each quantity's target crossing (the\n"
      "nodes within `ring` grid steps of a grid edge where value - target changes sign; ring grows\n"
      "until >= 30 points), its zero set traced in the fitted data cells only (never across missing\n"
      "cases), and candidates = local minima of the normalized miss of the three fits where all\n"
      "three are within tolerance. Targets come from the file (target_altitude_m,\n"
      "target_speed_m_s, FPA 0); tolerances from the recorded study unless overridden.\n"
      "--plot runs /usr/bin/python3 tools/plot/plot_intersections.py.");
  add_plane_options(*cmd, o->plane);
  cmd->add_option("--group-by", o->group_by, "Axis whose values give one group of curves each");
  add_tolerance_options(*cmd, o->tolerances);
  cmd->add_option("--csv", o->csv_path, "Write the curves as CSV (group,quantity,curve,x,y)");
  cmd->add_option("--candidates", o->candidates_path, "Write the candidate solutions as CSV");
  cmd->add_option("--plot", o->plot_path, "Render all groups' curves and candidates as PNG");
  cmd->add_flag("--overwrite", o->overwrite, "replace existing --csv / --candidates / --plot files");
  cmd->callback([o, &action] { action = [o] { return file_commands().intersect(*o); }; });
}

}  // namespace theo::cli
