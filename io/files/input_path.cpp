#include "io/files/input_path.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "engine/core/config_error.hpp"

namespace theo {

std::string unreadable_reason(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) return "does not exist";
  if (std::filesystem::is_directory(st)) return "is a directory";
  if (!std::filesystem::is_regular_file(st)) return "is not a regular file";
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::string("cannot be read: ") + std::strerror(errno);
  return "";
}

void require_readable_file(const std::filesystem::path& path, const std::string& context) {
  const std::string why = unreadable_reason(path);
  if (!why.empty()) throw ConfigError((context.empty() ? "" : context + ": ") + path.string() + ": " + why);
}

}  // namespace theo
