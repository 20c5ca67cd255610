#pragma once
/// `theo surface`: burnout surfaces over two axes of a sweep file (thesis 6.1.2). Options parsed by
/// tools/cli/options_surface.cpp; the action lives in the file-commands module
/// (tools/cli/file_commands.hpp) with HDF5.
#include <string>
#include <vector>

#include "tools/cli/plane_options.hpp"

namespace theo::cli {

struct SurfaceOptions {
  PlaneAxes plane;  ///< the file and the plane of two of its axes
  std::string csv_path, plot_path;
  bool overwrite = false;
};

int run_surface(const SurfaceOptions& options);

}  // namespace theo::cli
