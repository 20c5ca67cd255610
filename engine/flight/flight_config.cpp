#include "engine/flight/flight_config.hpp"

#include "engine/core/number_text.hpp"

namespace theo {

std::optional<FieldViolation> FlightConfig::violation() const {
  if (auto v = prefixed("wind", wind.violation())) return v;
  if (!wind_profiles.empty() && wind_profile_index >= wind_profiles.size()) {
    return FieldViolation{"wind.profile", double(wind_profile_index),
                          "an index of [wind] profiles (0 .. " + std::to_string(wind_profiles.size() - 1) + ")"};
  }
  if (auto v = prefixed("vehicle", vehicle.violation())) return v;
  if (initial_state) {
    if (auto v = prefixed("initial_state", initial_state->violation())) return v;
  } else {
    if (auto v = prefixed("launch_site", site.violation())) return v;
    if (auto v = prefixed("pitch", pitch.violation())) return v;
  }
  if (auto v = prefixed("atmosphere", atmosphere.violation())) return v;
  if (auto v = prefixed("aerodynamics", aerodynamics.violation())) return v;
  if (auto v = prefixed("target", target.violation())) return v;
  if (auto v = prefixed("tolerances", tolerances.violation())) return v;
  if (auto v = prefixed("limits", limits.violation())) return v;
  if (auto v = prefixed("integrator", integrator.violation())) return v;
  if (auto v = prefixed("shroud", shroud.violation())) return v;
  if (auto v = range_violation("max_flight_time_s", max_flight_time_s, kMaxFlightTime)) return v;
  if (integrator.relative_tolerance_after_boosters && !vehicle.boosters) {
    return FieldViolation{"integrator.relative_tolerance_after_boosters", *integrator.relative_tolerance_after_boosters,
                          "unset: the vehicle has no boosters to separate"};
  }
  if (guidance.closed_loop()) return guidance_violation();
  return std::nullopt;
}

std::optional<FieldViolation> FlightConfig::guidance_violation() const {
  if (auto v = prefixed("guidance", guidance.violation())) return v;
  const auto refused = [&](std::string why) {
    return FieldViolation{"guidance.start", double(static_cast<int>(guidance.start)), std::move(why)};
  };
  const bool core = vehicle.stage1 || vehicle.stage2;
  switch (guidance.start) {
    case GuidanceStart::BoosterSeparation:
      if (!vehicle.boosters || !core) return refused("another start: the vehicle separates no boosters (boosters and a core stage needed)");
      break;
    case GuidanceStart::StageSeparation:
      if (!vehicle.stage1 || !vehicle.stage2) return refused("another start: the vehicle has no stage 1 to separate from a stage 2");
      break;
    case GuidanceStart::ShroudJettison:
      if (!(vehicle.shroud_mass_kg > 0.0)) return refused("another start: the vehicle has no shroud to jettison");
      break;
    case GuidanceStart::Time:
      if (!initial_state && !(guidance.start_s >= pitch.primary.end_s())) {
        return FieldViolation{"guidance.start_s", guidance.start_s,
                              ">= the primary pitch event's end (" + number_text(pitch.primary.end_s()) +
                                  " s): the law steers the upper stage, not the rise"};
      }
      break;
  }
  if (!core && !vehicle.boosters) return refused("open_loop: an unpowered body has nothing to guide");
  return std::nullopt;
}

void FlightConfig::validate() const { throw_if_violated(violation()); }

}  // namespace theo
