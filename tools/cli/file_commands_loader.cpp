/// `theo`'s file commands: loaded from the module libtheo_files.so on first use
/// (tools/cli/program_modules.hpp), so commands without results files never load HDF5.
#include "tools/cli/file_commands.hpp"
#include "tools/cli/program_modules.hpp"

namespace theo::cli {

namespace {
const FileCommands* g_commands = nullptr;
}  // namespace

const FileCommands& file_commands() {
  if (!g_commands) {
    const auto entry = reinterpret_cast<const FileCommands* (*)()>(module_symbol("libtheo_files.so", "theo_file_commands"));
    g_commands = entry();
  }
  return *g_commands;
}

bool file_commands_loaded() { return g_commands != nullptr; }

}  // namespace theo::cli
