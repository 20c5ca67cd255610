#include "tools/cli/cli_python_plot.hpp"
#include "tools/cli/program_modules.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>
#include <utility>

extern char** environ;

namespace theo::cli {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

namespace fs = std::filesystem;

/// Where the plot scripts are (the order of tools/cli/cli_python_plot.hpp) and, for messages, how
/// that place was chosen.
std::pair<fs::path, std::string> plot_directory() {
  if (const char* source = std::getenv("THEO_SOURCE_DIR"); source && *source) {
    return {fs::path(source) / "tools" / "plot", "$THEO_SOURCE_DIR"};
  }
  const fs::path exe_dir = executable_directory();
  std::error_code ec;
  if (exe_dir.empty() || fs::equivalent(exe_dir, THEO_BUILD_DIR, ec)) {
    return {fs::path(THEO_SOURCE_TREE) / "tools" / "plot", "the source tree of this build"};
  }
  return {(exe_dir / THEO_PLOT_DIR_FROM_BIN).lexically_normal(), "the installation of " + (exe_dir / "theo").string()};
}

}  // namespace

fs::path plot_script_path(const std::string& script_name) {
  const auto [directory, origin] = plot_directory();
  const fs::path path = directory / script_name;
  if (!fs::is_regular_file(path)) {
    throw std::runtime_error("plot script " + path.string() + " not found (looked in " + origin +
                             "; install theo with `cmake --install BUILD --prefix PREFIX`, which puts "
                             "its scripts in PREFIX/share/theo/plot, or set THEO_SOURCE_DIR to a THEO source tree)");
  }
  return path;
}

void run_plot_script(const std::string& script_name, const std::vector<std::string>& arguments) {
  std::vector<std::string> words{kPython, plot_script_path(script_name).string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error(std::string("cannot start ") + kPython);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("plot script " + script_name + " failed (" + kPython + ")");
  }
}

}  // namespace theo::cli
