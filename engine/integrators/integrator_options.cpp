#include "engine/integrators/integrator_options.hpp"

namespace theo {

std::optional<FieldViolation> IntegratorOptions::violation() const {
  const auto positive = [](double v) { return v > 0 && v < 1e300; };  // also rejects NaN and inf
  // Both relative tolerances share one range.
  const auto relative = [](double v) { return v >= 1e-14 && v <= 1e-2; };
  constexpr const char* kRelativeRange = "in [1e-14, 1e-2]";
  if (!relative(relative_tolerance)) return FieldViolation{"relative_tolerance", relative_tolerance, kRelativeRange};
  if (relative_tolerance_after_boosters && !relative(*relative_tolerance_after_boosters)) {
    return FieldViolation{"relative_tolerance_after_boosters", *relative_tolerance_after_boosters, kRelativeRange};
  }
  if (!positive(position_tolerance_m)) return FieldViolation{"position_tolerance_m", position_tolerance_m, "> 0"};
  if (!positive(velocity_tolerance_m_s)) {
    return FieldViolation{"velocity_tolerance_m_s", velocity_tolerance_m_s, "> 0"};
  }
  if (!positive(mass_tolerance_kg)) return FieldViolation{"mass_tolerance_kg", mass_tolerance_kg, "> 0"};
  if (!(fixed_step_s > 0 && fixed_step_s <= 10)) return FieldViolation{"fixed_step_s", fixed_step_s, "in (0, 10]"};
  if (!positive(max_step_s)) return FieldViolation{"max_step_s", max_step_s, "> 0"};
  if (!positive(initial_step_s)) return FieldViolation{"initial_step_s", initial_step_s, "> 0"};
  if (!(max_steps >= 1)) return FieldViolation{"max_steps", double(max_steps), ">= 1"};
  return std::nullopt;
}

void IntegratorOptions::validate() const { throw_if_violated(violation()); }

IntegratorOptions IntegratorOptions::converged_reference() const {
  IntegratorOptions o = *this;
  o.method = IntegratorMethod::DormandPrince45;
  o.relative_tolerance = kReferenceRelativeTolerance;
  o.relative_tolerance_after_boosters.reset();
  o.max_step_s = kReferenceMaxStep_s;
  o.low_order_forced_steps = false;
  return o;
}

}  // namespace theo
