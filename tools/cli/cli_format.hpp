#pragma once
/// Small text-output helpers shared by the `theo` commands: aligned tables, fixed-point numbers
/// (NaN printed as "-"), JSON scalars (NaN/inf as null).
#include <ostream>
#include <string>
#include <vector>

namespace theo::cli {

/// `v` with `digits` decimals, or "-" when not finite.
std::string fixed(double v, int digits);
/// JSON number (17 significant digits) or null.
std::string json_number(double v);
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
