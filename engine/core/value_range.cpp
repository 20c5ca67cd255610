#include "engine/core/value_range.hpp"

#include "engine/core/number_text.hpp"

namespace theo {

std::string ValueRange::text() const {
  // Bounds shown to 12 significant digits: an angle range kept in rad reads 90, not 90.00000000000001.
  const auto shown = [&](double bound) { return number_text(rounded_to_digits(bound * display_per_si, 12)); };
  const bool has_lower = std::isfinite(lower), has_upper = std::isfinite(upper);
  const std::string kind = integer ? "an integer " : "";
  std::string t;
  if (has_lower && has_upper) {
    t = kind + "in " + (lower_open ? "(" : "[") + shown(lower) + ", " + shown(upper) + (upper_open ? ")" : "]");
  } else if (has_lower) {
    t = kind + (lower_open ? "> " : ">= ") + shown(lower);
  } else if (has_upper) {
    t = kind + (upper_open ? "< " : "<= ") + shown(upper);
  } else {
    return std::string(integer ? "an integer" : "finite") + note;
  }
  return t + display_unit + note;
}

}  // namespace theo
