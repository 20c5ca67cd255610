#include "engine/guidance/guidance_config.hpp"

namespace theo {

std::string_view to_string(GuidanceMode m) {
  switch (m) {
    case GuidanceMode::OpenLoop: return "open_loop";
    case GuidanceMode::Upfg: return "upfg";
  }
  return "?";
}

std::string_view to_string(GuidanceStart s) {
  switch (s) {
    case GuidanceStart::BoosterSeparation: return "booster_separation";
    case GuidanceStart::StageSeparation: return "stage_separation";
    case GuidanceStart::ShroudJettison: return "shroud_jettison";
    case GuidanceStart::Time: return "time";
  }
  return "?";
}

std::optional<FieldViolation> GuidanceConfig::violation() const {
  if (start == GuidanceStart::Time) {
    if (auto v = range_violation("start_s", start_s, kStart)) return v;
  }
  if (auto v = range_violation("cycle_s", cycle_s, kCycle)) return v;
  if (auto v = range_violation("terminal_s", terminal_s, kTerminal)) return v;
  if (inclination_rad) return range_violation("inclination_rad", *inclination_rad, kInclination);
  return std::nullopt;
}

}  // namespace theo
