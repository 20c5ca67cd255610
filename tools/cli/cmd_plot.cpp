/// `theo plot FLIGHT.h5 -o out.png [--panels altitude,velocity,...] [--units si|thesis] [--csv data.csv]`
///
/// Multi-panel PNG of one flight's time histories (a `theo fly -o` file): altitude, relative and
/// inertial speed and flight-path angle, dynamic pressure, angle of attack and q*alpha with the
/// structural limits the flight was checked against (thesis Figs. 7.10, 7.21), thrust and mass;
/// event times from /flight/result as vertical markers. The file is checked here (so a wrong
/// input is exit code 2); tools/plot/plot_flight.py reads it with h5py, takes the limits from the
/// file's limit_* attributes (what the flight was checked against), draws the figure and writes --csv.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/config_error.hpp"
#include "io/hdf5/hdf5_error.hpp"
#include "io/hdf5/hdf5_file.hpp"
#include "io/files/atomic_output.hpp"
#include "io/results/flight_output.hpp"
#include "tools/cli/cli_outputs.hpp"
#include "tools/cli/cli_commands.hpp"
#include "tools/cli/cli_python_plot.hpp"

namespace theo::cli {
namespace {

struct PlotArgs {
  std::string flight;
  std::string png;
  std::string csv;
  std::vector<std::string> panels;
  std::string units = "si";
  bool overwrite = false;
};

struct Panel {
  const char* name;
  std::vector<const char*> datasets;  ///< /flight/<name> columns it plots (besides time_s)
};

const std::vector<Panel>& known_panels() {
  static const std::vector<Panel> panels{
      {"altitude", {"altitude_m"}},
      {"velocity", {"relative_speed_m_s", "inertial_speed_m_s"}},
      {"fpa", {"relative_fpa_rad", "inertial_fpa_rad"}},
      {"q", {"dynamic_pressure_pa"}},
      {"alpha", {"alpha_rad", "altitude_m"}},
      {"qalpha", {"q_alpha_pa_rad"}},
      {"thrust", {"thrust_n"}},
      {"mass", {"mass_kg"}},
  };
  return panels;
}

std::string panel_names() {
  std::string names;
  for (const Panel& p : known_panels()) names += (names.empty() ? "" : ",") + std::string(p.name);
  return names;
}

const Panel& find_panel(const std::string& name) {
  for (const Panel& p : known_panels()) {
    if (name == p.name) return p;
  }
  throw ConfigError("--panels: unknown panel '" + name + "' (choose from " + panel_names() + ")");
}

/// Throws ConfigError unless `path` is a THEO flight file holding every column the panels need.
void check_flight_file(const std::string& path, const std::vector<const Panel*>& panels) {
  if (!std::filesystem::exists(path)) throw ConfigError(path + ": no such file");
  if (!std::filesystem::is_regular_file(path)) throw ConfigError(path + ": not a regular file");
  const hdf5::File f = [&] {
    try {
      return hdf5::File::open(path, hdf5::FileMode::read_only);
    } catch (const hdf5::H5Error& e) {
      throw ConfigError(path + ": not a THEO flight file: cannot open it as HDF5 (" +
                        (e.detail().empty() ? std::string(e.what()) : e.detail()) + ")");
    }
  }();
  const std::string hint = " (write one with `theo fly STUDY.toml -o FILE.h5`)";
  if (!f.has_attribute("creator") || f.attribute<std::string>("creator") != "THEO") {
    throw ConfigError(path + ": not a THEO file (no root attribute creator = \"THEO\")" + hint);
  }
  if (!f.contains("flight")) {
    throw ConfigError(path + ": a THEO file but not a flight file (no /flight group; a sweep "
                      "file?)" + hint);
  }
  std::vector<std::string> needed{"flight/time_s", "flight/result"};
  for (const Panel* p : panels) {
    for (const char* d : p->datasets) needed.push_back(std::string("flight/") + d);
  }
  for (const std::string& n : needed) {
    if (!f.contains(n)) throw ConfigError(path + ": not a complete THEO flight file (no /" + n + ")");
  }
  for (const char* limit : kLimitAttributes) {
    if (!f.has_attribute(limit)) {
      throw ConfigError(path + ": no " + limit + " attribute (the limits the flight was checked against are "
                        "unknown; files written before THEO recorded them: fly the study again)");
    }
  }
}

int run_plot(const PlotArgs& a) {
  if (a.png.empty() && a.csv.empty()) throw ConfigError("nothing to do: give -o OUT.png and/or --csv DATA.csv");
  std::vector<std::string> names = a.panels;
  if (names.empty()) {
    for (const Panel& p : known_panels()) names.emplace_back(p.name);
  }
  std::vector<const Panel*> panels;
  for (const std::string& n : names) {
    const Panel& p = find_panel(n);
    if (std::find(panels.begin(), panels.end(), &p) != panels.end()) {
      throw ConfigError("--panels: panel '" + n + "' given twice");
    }
    panels.push_back(&p);
  }
  check_flight_file(a.flight, panels);
  CommandOutputs outputs(a.overwrite, {a.flight});
  AtomicOutput* png_out = outputs.claim(a.png, "-o");
  AtomicOutput* csv_out = outputs.claim(a.csv, "--csv");

  std::string panel_list;
  for (const Panel* p : panels) panel_list += (panel_list.empty() ? "" : ",") + std::string(p->name);
  std::vector<std::string> arguments{a.flight, "--panels", panel_list, "--units", a.units};
  if (png_out) arguments.insert(arguments.end(), {"--png", png_out->temp_path().string()});
  if (csv_out) arguments.insert(arguments.end(), {"--csv", csv_out->temp_path().string()});
  run_plot_script("plot_flight.py", arguments);
  outputs.commit_all();
  return 0;
}

}  // namespace

void register_plot(CLI::App& app, Action& action) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Plot one flight's time histories (a `theo fly -o` file) as a multi-panel PNG");
  cmd->footer(
      "Panels (default all, in this order): " + panel_names() + ".\n"
      "alpha and qalpha draw the structural limits of the recorded study ([limits] and --set\n"
      "overrides, thesis defaults 800 psf, 6 deg below 100 km, 4800 deg psf); the alpha limit is\n"
      "drawn (and shaded) only where the vehicle is below its ceiling altitude. Vertical lines mark\n"
      "lift-off, the primary pitch event, booster and stage separation and shroud jettison.\n"
      "--units si: q in kPa, q*alpha in kPa deg; thesis: psf and deg psf. Angles are in degrees,\n"
      "altitude in km, thrust in MN and mass in t either way. --csv writes the plotted numbers in\n"
      "those units, limits and events as '#' lines. Runs /usr/bin/python3 tools/plot/plot_flight.py.");
  cmd->add_option("flight", a->flight, "flight file written by `theo fly STUDY.toml -o FILE.h5`")
      ->required();
  cmd->add_option("-o,--output", a->png, "write the figure to this PNG file");
  cmd->add_option("--csv", a->csv, "write the plotted numbers to this CSV file");
  cmd->add_flag("--overwrite", a->overwrite, "replace existing -o / --csv files");
  cmd->add_option("--panels", a->panels, "comma-separated panels, in plot order")->delimiter(',');
  cmd->add_option("--units", a->units, "q and q*alpha units: si (kPa) or thesis (psf)")
      ->capture_default_str()
      ->check(CLI::IsMember({"si", "thesis"}));
  cmd->callback([a, &action] { action = [a] { return run_plot(*a); }; });
}

}  // namespace theo::cli
