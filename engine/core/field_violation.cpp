#include "engine/core/field_violation.hpp"

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"

namespace theo {

FieldViolation out_of_range(std::string_view field, double value, const ValueRange& range) {
  return FieldViolation{std::string(field), value, range.text()};
}

FieldViolation prefixed(std::string_view prefix, FieldViolation v) {
  v.field = std::string(prefix) + "." + v.field;
  return v;
}

std::string quoted_key(std::string_view key) {
  if (key.find('.') == std::string_view::npos) return std::string(key);
  std::string quoted;
  quoted.reserve(key.size() + 2);
  quoted.append(1, '"').append(key).append(1, '"');
  return quoted;
}

void throw_if_violated(const std::optional<FieldViolation>& v) {
  if (v) throw ConfigError(v->field + " = " + number_text(v->value) + ": must be " + v->constraint);
}

}  // namespace theo
