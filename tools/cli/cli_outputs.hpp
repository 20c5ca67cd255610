#pragma once
/// The output files of a command, by the rule of io/files/atomic_output.hpp: each one named on the
/// command line is checked and locked when the command starts (before any long work), written
/// beside its target and committed at the end. A plot script's input CSV that the user did not
/// ask for is a scratch file beside the plot, removed whatever happens.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/files/atomic_output.hpp"

namespace theo::cli {

class CommandOutputs {
 public:
  /// `overwrite`: --overwrite given; `inputs`: the files the command reads.
  CommandOutputs(bool overwrite, std::vector<std::filesystem::path> inputs);
  /// Claims `path` for `option` ("--csv"); nullptr when `path` is empty (not asked for). Throws
  /// ConfigError by the rule (exists without --overwrite, an input, a directory, locked, ...).
  AtomicOutput* claim(const std::string& path, const std::string& option);
  /// Commits every claimed output that was written.
  void commit_all();

 private:
  OutputRule rule_;
  std::vector<std::unique_ptr<AtomicOutput>> outputs_;
  std::vector<std::filesystem::path> claimed_;
};

/// A file path removed when this goes out of scope (a plot script's input nobody asked to keep).
class ScratchFile {
 public:
  explicit ScratchFile(std::filesystem::path path) : path_(std::move(path)) {}
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace theo::cli
