#pragma once
/// The modules `theo` loads only when a command needs them (dlopen), so that commands needing
/// neither start without their libraries: libtheo_files.so (results files: HDF5, NLopt,
/// tools/cli/file_commands.hpp) and libtheo_mpi.so (the ranks of a run under mpirun or srun,
/// tools/mpi/). Where a module is, in this order: beside the executable (the build tree, where
/// CMake puts them next to `theo`), then <executable's directory>/THEO_MODULE_DIR_FROM_BIN (an
/// installed `theo`: ../lib/theo beside bin/, where `cmake --install` puts them).
#include <filesystem>
#include <string>

namespace theo::cli {

/// The directory of the running executable (/proc/self/exe), or "" if it cannot be read.
std::filesystem::path executable_directory();

/// The address of `symbol` in module `file_name`, loaded (once) from where the rule above finds
/// it. Throws std::runtime_error (exit 1: an installation problem) naming every place it looked
/// and the loader's reason.
void* module_symbol(const std::string& file_name, const char* symbol);

}  // namespace theo::cli
