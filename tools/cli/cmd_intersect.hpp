#pragma once
/// `theo intersect`: intersection curves and candidate solutions on a sweep file (thesis 6.1.3).
/// Options parsed by tools/cli/options_intersect.cpp; the action lives in the file-commands module
/// (tools/cli/file_commands.hpp) with HDF5.
#include <string>
#include <vector>

#include "tools/cli/plane_options.hpp"

#include "tools/cli/cli_tolerance_options.hpp"

namespace theo::cli {

struct IntersectOptions {
  PlaneAxes plane;  ///< the file and the plane of two of its axes
  std::string group_by;
  ToleranceOverrides tolerances;
  std::string csv_path, candidates_path, plot_path;
  bool overwrite = false;
};

int run_intersect(const IntersectOptions& options);

}  // namespace theo::cli
