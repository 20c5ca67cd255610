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
#include "tools/cli/cmd_plot.hpp"

namespace theo::cli {
namespace {

const PlotPanel& find_panel(const std::string& name) {
  for (const PlotPanel& p : plot_panels()) {
    if (name == p.name) return p;
  }
  throw ConfigError("--panels: unknown panel '" + name + "' (choose from " + plot_panel_names() + ")");
}



/// Throws ConfigError unless `path` is a THEO flight file holding every column the panels need.
void check_flight_file(const std::string& path, const std::vector<const PlotPanel*>& panels) {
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
  for (const PlotPanel* p : panels) {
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

}  // namespace

int run_plot(const PlotArgs& a) {
  if (a.png.empty() && a.csv.empty()) throw ConfigError("nothing to do: give -o OUT.png and/or --csv DATA.csv");
  std::vector<std::string> names = a.panels;
  if (names.empty()) {
    for (const PlotPanel& p : plot_panels()) names.emplace_back(p.name);
  }
  std::vector<const PlotPanel*> panels;
  for (const std::string& n : names) {
    const PlotPanel& p = find_panel(n);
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
  for (const PlotPanel* p : panels) panel_list += (panel_list.empty() ? "" : ",") + std::string(p->name);
  std::vector<std::string> arguments{a.flight, "--panels", panel_list, "--units", a.units};
  if (png_out) arguments.insert(arguments.end(), {"--png", png_out->temp_path().string()});
  if (csv_out) arguments.insert(arguments.end(), {"--csv", csv_out->temp_path().string()});
  run_plot_script("plot_flight.py", arguments);
  outputs.commit_all();
  return 0;
}

}  // namespace theo::cli
