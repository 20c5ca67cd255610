#include "engine/integrators/integrator_options.hpp"

namespace theo {

std::optional<FieldViolation> IntegratorOptions::violation() const {
  if (auto v = range_violation("relative_tolerance", relative_tolerance, kRelativeTolerance)) return v;
  if (relative_tolerance_after_boosters) {
    if (auto v = range_violation("relative_tolerance_after_boosters", *relative_tolerance_after_boosters,
                                 kRelativeTolerance)) {
      return v;
    }
  }
  if (auto v = range_violation("position_tolerance_m", position_tolerance_m, kAbsoluteTolerance)) return v;
  if (auto v = range_violation("velocity_tolerance_m_s", velocity_tolerance_m_s, kAbsoluteTolerance)) return v;
  if (auto v = range_violation("mass_tolerance_kg", mass_tolerance_kg, kAbsoluteTolerance)) return v;
  if (auto v = range_violation("fixed_step_s", fixed_step_s, kFixedStep)) return v;
  if (auto v = range_violation("max_step_s", max_step_s, kStep)) return v;
  if (auto v = range_violation("initial_step_s", initial_step_s, kStep)) return v;
  return range_violation("max_steps", max_steps, kMaxSteps);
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
