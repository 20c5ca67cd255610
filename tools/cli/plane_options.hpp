#pragma once
/// The options `theo surface` and `theo intersect` share: a sweep results file and the plane of two
/// of its axes, every other axis fixed (tools/cli/cli_sweep_plane.hpp reads them).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace theo::cli {

struct PlaneAxes {
  std::string file;                ///< sweep results file
  std::string x, y;                ///< the free axes, by key or unique dotted suffix
  std::vector<std::string> fixes;  ///< AXIS=VALUE for each other axis
};

/// Adds `file`, --x, --y and --fix to `cmd`, storing into `into` (which must outlive the parse).
inline void add_plane_options(CLI::App& cmd, PlaneAxes& into) {
  cmd.add_option("file", into.file, "Sweep results file (theo sweep -o)")->required();
  cmd.add_option("--x", into.x, "Axis along x")->required();
  cmd.add_option("--y", into.y, "Axis along y")->required();
  cmd.add_option("--fix", into.fixes, "AXIS=VALUE for each other axis, comma separated")->delimiter(',');
}

}  // namespace theo::cli
