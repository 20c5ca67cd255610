#include "tools/cli/program_modules.hpp"

#include <dlfcn.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace theo::cli {

namespace fs = std::filesystem;

fs::path executable_directory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

void* module_symbol(const std::string& file_name, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> loaded;
  const std::lock_guard lock(mutex);
  void*& handle = loaded[file_name];
  std::string looked;
  if (!handle) {
    const fs::path dir = executable_directory();
    for (const fs::path& candidate : {dir / file_name, (dir / THEO_MODULE_DIR_FROM_BIN / file_name).lexically_normal()}) {
      handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle) break;
      const char* why = dlerror();
      looked += "\n  " + candidate.string() + ": " + (why ? why : "not loadable");
    }
  }
  if (!handle) {
    loaded.erase(file_name);
    throw std::runtime_error("module " + file_name + " not found or not loadable (a broken installation: reinstall "
                             "with `cmake --install BUILD --prefix PREFIX`); looked at:" + looked);
  }
  void* address = dlsym(handle, symbol);
  if (!address) throw std::runtime_error("module " + file_name + " has no " + symbol + " (a mismatched installation)");
  return address;
}

}  // namespace theo::cli
