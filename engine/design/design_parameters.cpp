#include "engine/design/design_parameters.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <stdexcept>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
#include "engine/core/units.hpp"

namespace theo {

namespace {

constexpr double kUnbounded = 1e300;
/// The largest admissible throttle setting [1] (study loader and sweeps alike).
constexpr double kMaxThrottle = 1.2;

PitchEvent& event(FlightConfig& c, const DesignParameter& p) {
  return p.index < 0 ? c.pitch.primary : c.pitch.secondary[static_cast<std::size_t>(p.index)];
}
const PitchEvent& event(const FlightConfig& c, const DesignParameter& p) {
  return p.index < 0 ? c.pitch.primary : c.pitch.secondary[static_cast<std::size_t>(p.index)];
}
CoreStage& stage(FlightConfig& c, const DesignParameter& p) {
  return p.index == 1 ? *c.vehicle.stage1 : *c.vehicle.stage2;
}
const CoreStage& stage(const FlightConfig& c, const DesignParameter& p) {
  return p.index == 1 ? *c.vehicle.stage1 : *c.vehicle.stage2;
}

DesignParameter make(std::string key, std::string units, bool integer, double lower, bool lower_open,
                     double upper, bool upper_open, int index,
                     double (*read)(const FlightConfig&, const DesignParameter&),
                     void (*write)(FlightConfig&, const DesignParameter&, double)) {
  DesignParameter p;
  p.key = std::move(key);
  p.units = std::move(units);
  p.integer = integer;
  p.lower = lower;
  p.lower_open = lower_open;
  p.upper = upper;
  p.upper_open = upper_open;
  p.index = index;
  p.read = read;
  p.write = write;
  return p;
}

/// Secondary pitch event index of `text` (decimal digits), range-checked against `shape`'s events
/// (no range check without a shape).
std::size_t event_index(const std::string& text, const FlightConfig* shape,
                        const std::function<void(const std::string&)>& fail) {
  std::size_t i = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), i);
  const std::size_t count = shape ? shape->pitch.secondary.size() : std::numeric_limits<std::size_t>::max();
  if (res.ec != std::errc() || res.ptr != text.data() + text.size() || i >= count) {
    fail("secondary pitch event index " + text + " is out of range: the study has " +
         std::to_string(count) + " secondary pitch events (indices 0.." +
         (count == 0 ? std::string("none") : std::to_string(count - 1)) + ")");
  }
  return i;
}

}  // namespace

bool DesignParameter::admits(double v) const {
  if (!std::isfinite(v)) return false;
  if (integer && v != std::floor(v)) return false;
  if (lower_open ? !(v > lower) : !(v >= lower)) return false;
  if (upper_open ? !(v < upper) : !(v <= upper)) return false;
  return true;
}

std::string DesignParameter::constraint() const {
  const std::string kind = integer ? "an integer " : "";
  const bool has_lower = lower > -kUnbounded, has_upper = upper < kUnbounded;
  if (has_lower && has_upper) {
    return kind + "in " + (lower_open ? "(" : "[") + number_text(lower) + ", " + number_text(upper) +
           (upper_open ? ")" : "]");
  }
  if (has_lower) return kind + (lower_open ? "> " : ">= ") + number_text(lower);
  if (has_upper) return kind + (upper_open ? "< " : "<= ") + number_text(upper);
  return integer ? "an integer" : "finite";
}

bool is_pitch_program_key(const std::string& canonical_key) { return canonical_key.starts_with("pitch."); }

std::string canonical_design_key(const std::string& key) {
  static const std::map<std::string, std::string> aliases = {
      {"pitch_start_s", "pitch.primary.start_s"},
      {"pitch_length_s", "pitch.primary.duration_s"},
      {"pitch_rate_deg_s", "pitch.primary.rate_deg_s"},
      {"stage1_propellant_kg", "vehicle.stage1.propellant_mass_kg"},
      {"stage2_propellant_kg", "vehicle.stage2.propellant_mass_kg"},
  };
  const auto alias = aliases.find(key);
  return alias == aliases.end() ? key : alias->second;
}

namespace {

/// The parameter for canonical key `k`. With a `shape`, also checks that the stage, booster set or
/// pitch event it names exists there (and may be varied); without one, only the key's pattern.
DesignParameter lookup_design_parameter(const std::string& k, const FlightConfig* shape,
                                        const std::function<void(const std::string&)>& fail) {
  constexpr double kDeg = units::kRadPerDeg;
  constexpr double inf = kUnbounded;
  std::smatch m;
  if (shape && shape->initial_state && (k.starts_with("pitch.") || k.starts_with("launch_site."))) {
    fail(k + ": the study starts from [initial_state]: it has no pitch program and no launch site");
  }

  static const std::regex pitch_re(R"(pitch\.(primary|secondary\[(\d+)\])\.(start_s|duration_s|rate_deg_s))");
  if (std::regex_match(k, m, pitch_re)) {
    const int i = m[1] == "primary" ? -1 : static_cast<int>(event_index(m[2], shape, fail));
    const std::string field = m[3];
    if (field == "start_s") {
      return make(k, "s", false, 0, false, inf, false, i,
                  [](const FlightConfig& c, const DesignParameter& p) { return event(c, p).start_s; },
                  [](FlightConfig& c, const DesignParameter& p, double v) { event(c, p).start_s = v; });
    }
    if (field == "duration_s") {
      if (shape && i >= 0 && shape->pitch.secondary[static_cast<std::size_t>(i)].until_burnout) {
        fail("pitch.secondary[" + std::to_string(i) +
             "] runs until burnout (until_burnout = true): its end follows the vehicle, it has no duration_s");
      }
      return make(k, "s", false, 0, true, inf, false, i,
                  [](const FlightConfig& c, const DesignParameter& p) { return event(c, p).duration_s; },
                  [](FlightConfig& c, const DesignParameter& p, double v) { event(c, p).duration_s = v; });
    }
    return make(k, "deg/s", false, -inf, false, inf, false, i,
                [](const FlightConfig& c, const DesignParameter& p) { return event(c, p).rate_rad_s / kDeg; },
                [](FlightConfig& c, const DesignParameter& p, double v) { event(c, p).rate_rad_s = v * kDeg; });
  }

  static const std::regex stage_re(R"(vehicle\.stage([12])\.(propellant_mass_kg|inert_mass_kg|engine_count|throttle))");
  if (std::regex_match(k, m, stage_re)) {
    const int n = m[1] == "1" ? 1 : 2;
    const std::optional<CoreStage>* st = !shape ? nullptr : n == 1 ? &shape->vehicle.stage1 : &shape->vehicle.stage2;
    if (st && !*st) fail("the vehicle has no stage" + std::to_string(n));
    const std::string field = m[2];
    if (field == "propellant_mass_kg") {
      return make(k, "kg", false, 0, true, inf, false, n,
                  [](const FlightConfig& c, const DesignParameter& p) { return stage(c, p).propellant_mass_kg; },
                  [](FlightConfig& c, const DesignParameter& p, double v) { stage(c, p).set_propellant_mass(v); });
    }
    if (field == "inert_mass_kg") {
      if (st && (*st)->inert_fraction) fail("stage" + std::to_string(n) + " inert mass is given as inert_fraction");
      return make(k, "kg", false, 0, false, inf, false, n,
                  [](const FlightConfig& c, const DesignParameter& p) { return stage(c, p).inert_mass_kg; },
                  [](FlightConfig& c, const DesignParameter& p, double v) { stage(c, p).inert_mass_kg = v; });
    }
    if (field == "engine_count") {
      return make(k, "1", true, 1, false, inf, false, n,
                  [](const FlightConfig& c, const DesignParameter& p) { return double(stage(c, p).engines.engine_count); },
                  [](FlightConfig& c, const DesignParameter& p, double v) { stage(c, p).engines.engine_count = int(v); });
    }
    return make(k, "1", false, 0, true, kMaxThrottle, false, n,
                [](const FlightConfig& c, const DesignParameter& p) { return stage(c, p).engines.throttle; },
                [](FlightConfig& c, const DesignParameter& p, double v) { stage(c, p).engines.throttle = v; });
  }

  static const std::regex booster_re(R"(vehicle\.boosters\.(count|thrust_factor|burn_time_scale))");
  if (std::regex_match(k, m, booster_re)) {
    if (shape && !shape->vehicle.boosters) fail("the vehicle has no boosters");
    const std::string field = m[1];
    if (field == "count") {
      return make(k, "1", true, 1, false, inf, false, 0,
                  [](const FlightConfig& c, const DesignParameter&) { return double(c.vehicle.boosters->count); },
                  [](FlightConfig& c, const DesignParameter&, double v) { c.vehicle.boosters->count = int(v); });
    }
    if (field == "thrust_factor") {
      return make(k, "1", false, 0, true, inf, false, 0,
                  [](const FlightConfig& c, const DesignParameter&) { return c.vehicle.boosters->thrust_factor; },
                  [](FlightConfig& c, const DesignParameter&, double v) { c.vehicle.boosters->thrust_factor = v; });
    }
    return make(k, "1", false, 0, true, inf, false, 0,
                [](const FlightConfig& c, const DesignParameter&) { return c.vehicle.boosters->burn_time_scale; },
                [](FlightConfig& c, const DesignParameter&, double v) { c.vehicle.boosters->burn_time_scale = v; });
  }
  if (k == "vehicle.payload_mass_kg") {
    return make(k, "kg", false, 0, false, inf, false, 0,
                [](const FlightConfig& c, const DesignParameter&) { return c.vehicle.payload_mass_kg; },
                [](FlightConfig& c, const DesignParameter&, double v) { c.vehicle.payload_mass_kg = v; });
  }
  if (k == "vehicle.shroud_mass_kg") {
    return make(k, "kg", false, 0, false, inf, false, 0,
                [](const FlightConfig& c, const DesignParameter&) { return c.vehicle.shroud_mass_kg; },
                [](FlightConfig& c, const DesignParameter&, double v) { c.vehicle.shroud_mass_kg = v; });
  }
  if (k == "target.altitude_m") {
    return make(k, "m", false, 0, true, inf, false, 0,
                [](const FlightConfig& c, const DesignParameter&) { return c.target.altitude_m; },
                [](FlightConfig& c, const DesignParameter&, double v) { c.target.altitude_m = v; });
  }
  if (k == "launch_site.azimuth_deg") {
    return make(k, "deg", false, 0, false, 360, true, 0,
                [](const FlightConfig& c, const DesignParameter&) { return c.site.azimuth_rad / kDeg; },
                [](FlightConfig& c, const DesignParameter&, double v) { c.site.azimuth_rad = v * kDeg; });
  }
  std::string list;
  for (const auto& p : design_parameter_list()) list += "\n  " + p;
  fail("not a design parameter; these can be swept or optimized:" + list);
  return {};
}

}  // namespace

DesignParameter find_design_parameter(const std::string& key, const FlightConfig& base,
                                      const std::string& where) {
  return lookup_design_parameter(canonical_design_key(key), &base,
                                 [&](const std::string& why) { throw ConfigError(where + ": " + why); });
}

DesignParameter design_parameter_rule(const std::string& key) {
  DesignParameter p = lookup_design_parameter(canonical_design_key(key), nullptr, [&](const std::string& why) {
    throw std::logic_error("design_parameter_rule(\"" + key + "\"): " + why);
  });
  p.read = nullptr;  // bound to no configuration shape: a rule, not an accessor
  p.write = nullptr;
  return p;
}

std::vector<std::string> design_parameter_list() {
  return {"pitch.primary.start_s [s] (alias pitch_start_s)",
          "pitch.primary.duration_s [s] (alias pitch_length_s)",
          "pitch.primary.rate_deg_s [deg/s] (alias pitch_rate_deg_s)",
          "pitch.secondary[i].start_s / duration_s / rate_deg_s",
          "vehicle.stage1.propellant_mass_kg [kg] (alias stage1_propellant_kg)",
          "vehicle.stage2.propellant_mass_kg [kg] (alias stage2_propellant_kg)",
          "vehicle.stage1|stage2.inert_mass_kg [kg], .engine_count, .throttle",
          "vehicle.boosters.count, .thrust_factor, .burn_time_scale",
          "vehicle.payload_mass_kg [kg], vehicle.shroud_mass_kg [kg]",
          "target.altitude_m [m]", "launch_site.azimuth_deg [deg]"};
}

}  // namespace theo
