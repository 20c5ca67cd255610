/// Options of `theo plot` (tools/cli/cmd_plot.hpp); the action is a file command
/// (tools/cli/file_commands.hpp).
#include <memory>

#include "tools/cli/cli_commands.hpp"
#include "tools/cli/file_commands.hpp"

namespace theo::cli {

void register_plot(CLI::App& app, Action& action) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Plot one flight's time histories (a `theo fly -o` file, an optimization's best design, a sweep's "
              "/top case) as a multi-panel PNG");
  cmd->footer(
      "Panels (default all, in this order): " + plot_panel_names() + ".\n"
      "alpha and qalpha draw the structural limits of the recorded study ([limits] and --set\n"
      "overrides, thesis defaults 800 psf, 6 deg below 100 km, 4800 deg psf); the alpha limit is\n"
      "drawn (and shaded) only where the vehicle is below its ceiling altitude. Vertical lines mark\n"
      "lift-off, the primary pitch event, booster and stage separation and shroud jettison.\n"
      "--units si: q in kPa, q*alpha in kPa deg; thesis: psf and deg psf. Angles are in degrees,\n"
      "altitude in km, thrust in MN and mass in t either way. --csv writes the plotted numbers in\n"
      "those units, limits and events as '#' lines. Runs /usr/bin/python3 tools/plot/plot_flight.py.");
  cmd->add_option("flight", a->flight,
                  "flight file (`theo fly STUDY.toml -o FILE.h5`), or an optimization file (its best design's "
                  "flight), or a sweep file with --top")
      ->required();
  cmd->add_option("--top", a->top, "a sweep file's /top case to plot: best_miss (smallest normalized miss) or "
                                   "min_glow (lightest successful within limits)");
  cmd->add_option("-o,--output", a->png, "write the figure to this PNG file");
  cmd->add_option("--csv", a->csv, "write the plotted numbers to this CSV file");
  cmd->add_flag("--overwrite", a->overwrite, "replace existing -o / --csv files");
  cmd->add_option("--panels", a->panels, "comma-separated panels, in plot order")->delimiter(',');
  cmd->add_option("--units", a->units, "q and q*alpha units: si (kPa) or thesis (psf)")
      ->capture_default_str()
      ->check(CLI::IsMember({"si", "thesis"}));
  cmd->callback([a, &action] { action = [a] { return file_commands().plot(*a); }; });
}

}  // namespace theo::cli
