#pragma once
/// Small text-output helpers shared by the `theo` commands: aligned tables and JSON strings. Numbers
/// are written by engine/core/number_text.hpp (the one formatter).
#include <ostream>
#include <string>
#include <vector>

namespace theo::cli {

/// JSON string literal with escapes.
std::string json_string(const std::string& s);

/// Column-aligned text table; the first row is the header.
class Table {
 public:
  template <class... Cells>
  void row(const Cells&... cells) {
    rows_.push_back({std::string(cells)...});
  }
  void print(std::ostream& os) const;

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace theo::cli
