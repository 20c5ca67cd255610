#include "tools/cli/cli_outputs.hpp"

#include "engine/core/config_error.hpp"

namespace theo::cli {

CommandOutputs::CommandOutputs(bool overwrite, std::vector<std::filesystem::path> inputs)
    : rule_{overwrite, std::move(inputs), "output"} {}

AtomicOutput* CommandOutputs::claim(const std::string& path, const std::string& option) {
  if (path.empty()) return nullptr;
  const std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
  for (const auto& c : claimed_) {
    if (c == absolute) throw ConfigError(option + " '" + path + "': names a file another option already writes");
  }
  OutputRule rule = rule_;
  rule.option = option;
  outputs_.push_back(std::make_unique<AtomicOutput>(path, std::move(rule)));
  claimed_.push_back(absolute);
  return outputs_.back().get();
}

void CommandOutputs::commit_all() {
  for (auto& o : outputs_) o->commit();
}

ScratchFile::~ScratchFile() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace theo::cli
