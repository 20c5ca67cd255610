/// Options of `theo surface` (tools/cli/cmd_surface.hpp); the action is a file command
/// (tools/cli/file_commands.hpp).
#include <memory>

#include "tools/cli/cli_commands.hpp"
#include "tools/cli/file_commands.hpp"

namespace theo::cli {

void register_surface(CLI::App& app, Action& action) {
  auto o = std::make_shared<SurfaceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "surface", "Burnout altitude, inertial speed and FPA over a plane of two sweep axes, with target "
                 "planes (thesis 6.1.2, Figs. 6.1-6.3)");
  cmd->footer(
      "Axes are named by their study key (e.g. pitch.primary.rate_deg_s) or a unique dotted suffix\n"
      "(rate_deg_s). Every other axis must be fixed with --fix AXIS=VALUE to one of its values\n"
      "(an axis with one value needs none). Failed cases (status != 0), non-finite results and\n"
      "grid nodes without a row are listed and excluded; --plot draws burnout nodes only.\n"
      "--plot runs /usr/bin/python3 tools/plot/plot_surface.py.");
  add_plane_options(*cmd, o->plane);
  cmd->add_option("--csv", o->csv_path, "Write the plane as CSV (long format) to this file");
  cmd->add_option("--plot", o->plot_path, "Render the three surfaces as PNG to this file");
  cmd->add_flag("--overwrite", o->overwrite, "replace existing --csv / --plot files");
  cmd->callback([o, &action] { action = [o] { return file_commands().surface(*o); }; });
}

}  // namespace theo::cli
