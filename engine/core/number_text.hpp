#pragma once
/// The one number-to-text helper: the shortest text that reads back as the same double
/// ("10300", "0.06", "1e+30", "0.1" rather than "0.10000000000000001"), so every message names a
/// value exactly as the program holds it.
#include <charconv>
#include <string>

namespace theo {

inline std::string number_text(double value) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

}  // namespace theo
