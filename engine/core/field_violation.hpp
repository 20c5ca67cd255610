#pragma once
/// A configuration field outside its allowed range, as the `violation()` of a configuration type
/// reports it: the type states each range once (a ValueRange, or a rule across its fields); its
/// `validate()` throws with the field's path, and the study loader maps the path to the study key
/// that gave the value (io/study/study.cpp), naming the file and the value as written.
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/value_range.hpp"

namespace theo {

struct FieldViolation {
  std::string field;       ///< path of the member from the reporting type, e.g. "stage1.throttle"
  double value;            ///< the member's value (NaN is outside every range)
  std::string constraint;  ///< "in [1e-14, 1e-2]", "> 0", "in (0, 90] deg", ...
};

/// The violation of `range` by `field` = `value` (out of line: the rare case).
FieldViolation out_of_range(std::string_view field, double value, const ValueRange& range);

/// A violation of `range` by `field` = `value`, or none. Inline: every flight checks its
/// configuration (FlightConfig::violation), a few dozen ranges, and passes.
inline std::optional<FieldViolation> range_violation(std::string_view field, double value, const ValueRange& range) {
  if (range.admits(value)) [[likely]] return std::nullopt;
  return out_of_range(field, value, range);
}

/// `v` with its field path prefixed by `prefix` ("vehicle" + "stage1.throttle" gives
/// "vehicle.stage1.throttle").
FieldViolation prefixed(std::string_view prefix, FieldViolation v);
inline std::optional<FieldViolation> prefixed(std::string_view prefix, std::optional<FieldViolation> v) {
  if (!v) [[likely]] return v;
  return prefixed(prefix, std::move(*v));
}

/// `key` as one segment of a field path: in double quotes when it holds dots (a design key such as
/// "vehicle.stage1.propellant_mass_kg" naming a variable), as TOML writes such a key.
std::string quoted_key(std::string_view key);

/// Throws ConfigError "<field> = <value>: must be <constraint>" if `v` holds a violation.
void throw_if_violated(const std::optional<FieldViolation>& v);

}  // namespace theo
