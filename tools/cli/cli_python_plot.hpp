#pragma once
/// Runs a plotting script of tools/plot/ under Debian's Python (/usr/bin/python3, which has
/// numpy/matplotlib). Where the scripts are, in this order:
///   1. $THEO_SOURCE_DIR/tools/plot when that variable is set (a source tree named explicitly);
///   2. for a `theo` running from the build tree it was built in: that source tree's tools/plot
///      (THEO_SOURCE_TREE from CMake; __FILE__ is no help: ccache's CCACHE_BASEDIR makes it
///      relative to the build directory);
///   3. otherwise (an installed `theo`, `cmake --install`): <executable's directory>/
///      THEO_PLOT_DIR_FROM_BIN, i.e. ../share/theo/plot beside bin/, where the install puts them.
/// An installed `theo` never falls back to a source tree: its own scripts match its version.
#include <filesystem>
#include <string>
#include <vector>

namespace theo::cli {

/// Path of `script_name` in the plot script directory; throws std::runtime_error (exit 1, an
/// installation problem) naming the path when the file does not exist.
std::filesystem::path plot_script_path(const std::string& script_name);

/// Runs /usr/bin/python3 <script> <arguments...> without a shell and waits. Throws
/// std::runtime_error (exit code 1, an installation problem) when Python cannot be started or the
/// script fails; the script's own stderr reaches the user directly.
void run_plot_script(const std::string& script_name, const std::vector<std::string>& arguments);

}  // namespace theo::cli
