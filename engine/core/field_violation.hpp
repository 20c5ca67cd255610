#pragma once
/// A configuration field outside its allowed range, as the `violation()` of a configuration type
/// (IntegratorOptions, LaunchSite, SuccessTolerances, StructuralLimits, InitialState) reports it:
/// the type states each range once; its `validate()` throws with the field's name, and the study
/// loader maps the field to its own key path instead.
#include <optional>
#include <string>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"

namespace theo {

struct FieldViolation {
  const char* field;       ///< member name, e.g. "max_dynamic_pressure_pa"
  double value;            ///< the member's value (NaN is outside every range)
  const char* constraint;  ///< "in [1e-14, 1e-2]", "> 0", "in (0, 90] deg", ...
};

/// Throws ConfigError "<field> = <value>: must be <constraint>" if `v` holds a violation.
inline void throw_if_violated(const std::optional<FieldViolation>& v) {
  if (v) throw ConfigError(std::string(v->field) + " = " + number_text(v->value) + ": must be " + v->constraint);
}

}  // namespace theo
