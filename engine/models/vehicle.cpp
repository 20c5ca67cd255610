#include "engine/models/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/number_text.hpp"
#include "engine/core/units.hpp"

namespace theo {

double inert_mass_from_fraction_kg(double inert_fraction, double propellant_mass_kg) {
  return inert_fraction * propellant_mass_kg / (1.0 - inert_fraction);
}

void CoreStage::set_propellant_mass(double propellant_kg) {
  propellant_mass_kg = propellant_kg;
  if (inert_fraction) inert_mass_kg = inert_mass_from_fraction_kg(*inert_fraction, propellant_kg);
}

std::optional<FieldViolation> ThrottleEvent::violation() const {
  switch (trigger) {
    case ThrottleTrigger::Time:
      if (auto v = range_violation("start_s", start_s, kStart)) return v;
      if (auto v = range_violation("duration_s", duration_s, kDuration)) return v;
      break;
    case ThrottleTrigger::Mach:
      if (auto v = range_violation("start_mach", start_mach, kMach)) return v;
      if (auto v = range_violation("end_mach", end_mach, kMach)) return v;
      if (!(end_mach > start_mach)) {
        return FieldViolation{"end_mach", end_mach, "> start_mach (" + number_text(start_mach) + "): the window ends above its start"};
      }
      break;
    case ThrottleTrigger::DynamicPressure:
      if (auto v = range_violation("above_dynamic_pressure_pa", above_dynamic_pressure_pa, kDynamicPressure)) return v;
      break;
  }
  return range_violation("level", level, kLevel);
}

std::optional<FieldViolation> CoreStage::violation() const {
  if (auto v = engines.violation()) return v;
  if (auto v = range_violation("propellant_mass_kg", propellant_mass_kg, kPropellantMass)) return v;
  if (inert_fraction) {
    if (auto v = range_violation("inert_fraction", *inert_fraction, kInertFraction)) return v;
  }
  if (auto v = range_violation("inert_mass_kg", inert_mass_kg, kInertMass)) return v;
  for (std::size_t k = 0; k < throttle_events.size(); ++k) {
    const std::string name = "throttle_events[" + std::to_string(k) + "]";
    if (auto v = throttle_events[k].violation()) return prefixed(name, std::move(v));
    if (const ThrottleEvent& e = throttle_events[k]; e.state_triggered() != state_throttled()) {
      const bool mach = e.trigger == ThrottleTrigger::Mach;
      const std::string key = !e.state_triggered() ? "start_s" : mach ? "start_mach" : "above_dynamic_pressure_pa";
      return FieldViolation{name + "." + key, !e.state_triggered() ? e.start_s : mach ? e.start_mach : e.above_dynamic_pressure_pa,
                            std::string("absent: throttle_events[0] is ") +
                                (state_throttled() ? "state-triggered" : "a time window") +
                                ", and a stage's throttle events are all time windows (start_s, duration_s) or all "
                                "state-triggered (Mach or dynamic-pressure windows)"};
    }
    if (k > 0 && !state_throttled() && throttle_events[k].start_s < throttle_events[k - 1].end_s()) {
      return FieldViolation{name + ".start_s", throttle_events[k].start_s,
                            ">= the end of throttle_events[" + std::to_string(k - 1) + "] (ends at " +
                                number_text(throttle_events[k - 1].end_s()) + " s): throttle events may not overlap"};
    }
  }
  return std::nullopt;
}

double CoreStage::burn_time_s(double ignition_s) const {
  if (state_throttled()) return std::numeric_limits<double>::quiet_NaN();
  const double nominal_kg_s = engines.mass_flow_kg_s();
  if (throttle_events.empty()) return propellant_mass_kg / nominal_kg_s;
  // Through the events in time order: at the throttle until the next event starts, at its level
  // while it holds; the burn ends inside the interval where the propellant runs out.
  double t = ignition_s, left_kg = propellant_mass_kg;
  const auto burn = [&](double until_s, double flow_kg_s) {
    const double span_s = std::max(0.0, until_s - t);
    if (left_kg <= flow_kg_s * span_s) return true;
    left_kg -= flow_kg_s * span_s;
    t = std::max(t, until_s);
    return false;
  };
  for (const ThrottleEvent& e : throttle_events) {
    if (burn(e.start_s, nominal_kg_s)) return t + left_kg / nominal_kg_s - ignition_s;
    const double level_kg_s = engines_at(e.level).mass_flow_kg_s();
    if (burn(e.end_s(), level_kg_s)) return t + left_kg / level_kg_s - ignition_s;
  }
  return t + left_kg / nominal_kg_s - ignition_s;
}

std::optional<FieldViolation> Vehicle::violation() const {
  if (boosters) {
    if (auto v = prefixed("boosters", boosters->violation())) return v;
  }
  if (stage1) {
    if (auto v = prefixed("stage1", stage1->violation())) return v;
  }
  if (stage2) {
    if (auto v = prefixed("stage2", stage2->violation())) return v;
    if (stage1 && stage1->state_throttled() && !stage2->throttle_events.empty() && !stage2->state_throttled()) {
      return FieldViolation{"stage2.throttle_events[0].start_s", stage2->throttle_events[0].start_s,
                            "a Mach or dynamic-pressure window: stage 2 ignites at stage 1's burnout, which stage 1's "
                            "state-triggered throttle events make known only in flight, so a time window on stage 2 "
                            "cannot be placed in its burn"};
    }
  }
  if (auto v = range_violation("payload_mass_kg", payload_mass_kg, kPayloadMass)) return v;
  if (auto v = range_violation("shroud_mass_kg", shroud_mass_kg, kShroudMass)) return v;
  if (auto v = range_violation("core_diameter_m", core_diameter_m, kCoreDiameter)) return v;
  if (!(final_stage_inert_mass_kg() + payload_mass_kg > 0)) {
    return FieldViolation{"payload_mass_kg", payload_mass_kg,
                          "> 0 when the last stage's inert mass is 0 (the vehicle would burn out with no mass left)"};
  }
  return std::nullopt;
}

double Vehicle::glow_kg() const {
  double m = payload_mass_kg + shroud_mass_kg;
  if (boosters) m += boosters->loaded_mass_kg();
  for (const auto* s : {&stage1, &stage2}) {
    if (*s) m += (*s)->propellant_mass_kg + (*s)->inert_mass_kg;
  }
  return m;
}

double Vehicle::core_reference_area_m2() const {
  return 0.25 * units::kPi * core_diameter_m * core_diameter_m;
}

double Vehicle::booster_reference_area_m2() const {
  if (!boosters) return 0.0;
  const double d = boosters->motor.diameter_m;
  return boosters->count * 0.25 * units::kPi * d * d;
}

double Vehicle::stage2_ignition_s() const {
  if (!stage2 || (stage1 && stage1->state_throttled())) return std::numeric_limits<double>::quiet_NaN();
  if (stage1) return stage1->burn_time_s();
  return boosters ? boosters->burn_time_s() : 0.0;
}

double Vehicle::final_burnout_s() const {
  if (!burnouts_known()) return std::numeric_limits<double>::quiet_NaN();
  double t = 0.0;
  if (boosters) t = std::max(t, boosters->burn_time_s());
  if (stage1) t = std::max(t, stage1->burn_time_s());
  if (stage2) {
    const double ignition_s = stage2_ignition_s();
    t = std::max(t, ignition_s + stage2->burn_time_s(ignition_s));
  }
  return t;
}

double Vehicle::final_stage_inert_mass_kg() const {
  if (stage2) return stage2->inert_mass_kg;
  if (stage1) return stage1->inert_mass_kg;
  return boosters ? boosters->count * boosters->motor.inert_mass_kg : 0.0;
}

}  // namespace theo
