#pragma once
/// The payload shroud's jettison rule (thesis §3.2.4): the shroud is dropped when the
/// free-molecular heating indicator q_dot = k q V (thesis Eq. 3.5) falls to a threshold after its
/// peak. Immutable configuration.
#include <optional>

#include "engine/core/field_violation.hpp"
#include "engine/core/units.hpp"

namespace theo {

struct ShroudJettison {
  /// Jettison when the heating indicator falls to this after its peak [W/m^2] (thesis §3.2.4:
  /// 0.1 BTU/ft^2/s, Isakowitz et al. 2004).
  double jettison_heating_w_m2 = 0.1 * units::kWattPerM2PerBtuPerFt2S;
  /// k of the indicator q_dot = k q V [-] (thesis Eq. 3.5: 2).
  double heating_k_factor = 2.0;

  static constexpr ValueRange kJettisonHeating = ranges::kPositive.displayed_in(1.0 / units::kWattPerM2PerBtuPerFt2S,
                                                                                " BTU/ft^2/s");
  static constexpr ValueRange kHeatingKFactor = ranges::kPositive;
  /// The first field outside its range (jettison_heating_w_m2, heating_k_factor), or none.
  std::optional<FieldViolation> violation() const {
    if (auto v = range_violation("jettison_heating_w_m2", jettison_heating_w_m2, kJettisonHeating)) return v;
    return range_violation("heating_k_factor", heating_k_factor, kHeatingKFactor);
  }
};

}  // namespace theo
