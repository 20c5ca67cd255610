#pragma once
/// `theo plot`: one flight's time histories as a multi-panel PNG: a flight file's, an optimization
/// file's best design (/best) or a sweep file's /top case (--top NAME). Options parsed by
/// tools/cli/options_plot.cpp; the action lives in the file-commands module
/// (tools/cli/file_commands.hpp) with HDF5.
#include <string>
#include <vector>

namespace theo::cli {

struct PlotArgs {
  std::string flight;  ///< the file: a flight, optimization or sweep file
  std::string top;     ///< --top NAME: the /top case of a sweep file
  std::string png;
  std::string csv;
  std::vector<std::string> panels;
  std::string units = "si";
  bool overwrite = false;
};

/// A panel of the figure: its name and the /flight columns it plots (besides time_s).
struct PlotPanel {
  const char* name;
  std::vector<const char*> datasets;
};
/// Every panel, in plot order.
const std::vector<PlotPanel>& plot_panels();
/// "altitude,velocity,...": the panels' names in order, for help and messages.
std::string plot_panel_names();

int run_plot(const PlotArgs& args);

}  // namespace theo::cli
