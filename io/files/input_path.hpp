#pragma once
/// One wording for input files that cannot be read, so every loader tells "does not exist" from
/// "is a directory" (study files and their bases, catalogs, CSV tables, results files).
#include <filesystem>
#include <string>

namespace theo {

/// Empty if `path` is a readable regular file, else why not: "does not exist", "is a directory",
/// "is not a regular file", "cannot be read: <reason>".
std::string unreadable_reason(const std::filesystem::path& path);

/// Throws ConfigError "<context>: <path>: <reason>" unless `path` is a readable regular file.
void require_readable_file(const std::filesystem::path& path, const std::string& context);

}  // namespace theo
