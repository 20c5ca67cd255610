#include "engine/design/design_parameters.hpp"

#include <cctype>
#include <charconv>
#include <optional>
#include <stdexcept>
#include <vector>

#include "engine/core/config_error.hpp"
#include "engine/core/units.hpp"

namespace theo {

/// How a row's '#' are read: none, a core stage's number (1 or 2), a secondary pitch event's index,
/// a core stage's number and then one of its throttle events' index (stage_event_index).
enum class RowIndex { None, Stage, SecondaryEvent, StageThrottleEvent };

/// The one int a StageThrottleEvent row's accessors take: core stage n (1, 2), throttle event k.
constexpr int stage_event_index(int n, int k) { return 2 * k + (n - 1); }
constexpr int stage_of(int index) { return index % 2 + 1; }
constexpr int event_of(int index) { return index / 2; }

/// One row of the registry. `pattern` is the canonical key with '#' where a stage number or a
/// secondary event index goes; `range` is the owning type's, in SI, and `si_per_unit` turns the
/// study's value into SI (deg to rad), so a value is admitted exactly when the type would admit
/// the value it becomes.
struct DesignParameterRow {
  std::string_view pattern;
  std::string_view units;
  ValueRange range;
  double si_per_unit;
  FirstChanged first_changed;
  RowIndex index;
  /// Why `shape` has no such parameter (no stage 2, no such pitch event, ...); empty if it has.
  std::string (*unavailable)(const FlightConfig& shape, int index);
  double (*read)(const FlightConfig& config, int index);       ///< SI
  void (*write)(FlightConfig& config, int index, double value);  ///< SI
};

namespace {

constexpr double kDeg = units::kRadPerDeg;
constexpr std::string_view kNoPitchProgram =
    ": the study starts from [initial_state]: it has no pitch program and no launch site";

// Accessors, each written once and shared by the rows they serve (index -1: the primary event).
PitchEvent& event(FlightConfig& c, int i) { return i < 0 ? c.pitch.primary : c.pitch.secondary[std::size_t(i)]; }
const PitchEvent& event(const FlightConfig& c, int i) {
  return i < 0 ? c.pitch.primary : c.pitch.secondary[std::size_t(i)];
}
CoreStage& stage(FlightConfig& c, int n) { return n == 1 ? *c.vehicle.stage1 : *c.vehicle.stage2; }
const CoreStage& stage(const FlightConfig& c, int n) { return n == 1 ? *c.vehicle.stage1 : *c.vehicle.stage2; }

std::string event_unavailable(const FlightConfig& shape, int i) {
  if (shape.initial_state) return std::string(kNoPitchProgram);
  const std::size_t count = shape.pitch.secondary.size();
  if (i >= 0 && std::size_t(i) >= count) {
    return "secondary pitch event index " + std::to_string(i) + " is out of range: the study has " +
           std::to_string(count) + " secondary pitch events (indices 0.." +
           (count == 0 ? std::string("none") : std::to_string(count - 1)) + ")";
  }
  return {};
}
std::string start_unavailable(const FlightConfig& shape, int i) {
  if (std::string why = event_unavailable(shape, i); !why.empty()) return why;
  if (i >= 0 && shape.pitch.secondary[std::size_t(i)].start_after_s) {
    return "pitch.secondary[" + std::to_string(i) + "] is chained (start_after_s): its start follows the event before it";
  }
  return {};
}
std::string start_after_unavailable(const FlightConfig& shape, int i) {
  if (std::string why = event_unavailable(shape, i); !why.empty()) return why;
  if (!shape.pitch.secondary[std::size_t(i)].start_after_s) {
    return "pitch.secondary[" + std::to_string(i) + "] starts at a time (start_s): give it start_after_s instead to chain it";
  }
  return {};
}
std::string duration_unavailable(const FlightConfig& shape, int i) {
  if (std::string why = event_unavailable(shape, i); !why.empty()) return why;
  if (i >= 0 && shape.pitch.secondary[std::size_t(i)].until_burnout) {
    return "pitch.secondary[" + std::to_string(i) +
           "] runs until burnout (until_burnout = true): its end follows the vehicle, it has no duration_s";
  }
  return {};
}
std::string stage_unavailable(const FlightConfig& shape, int n) {
  const bool present = n == 1 ? shape.vehicle.stage1.has_value() : shape.vehicle.stage2.has_value();
  return present ? std::string() : "the vehicle has no stage" + std::to_string(n);
}
std::string throttle_event_unavailable(const FlightConfig& shape, int index) {
  const int n = stage_of(index), k = event_of(index);
  if (std::string why = stage_unavailable(shape, n); !why.empty()) return why;
  const std::size_t count = stage(shape, n).throttle_events.size();
  if (std::size_t(k) >= count) {
    return "vehicle.stage" + std::to_string(n) + ".throttle_events index " + std::to_string(k) +
           " is out of range: the stage has " + std::to_string(count) + " throttle events" +
           (count == 0 ? std::string() : " (indices 0.." + std::to_string(count - 1) + ")");
  }
  return {};
}
/// Why throttle event `index` of `shape` has no field of `trigger`'s form (it is another form).
std::string throttle_form_unavailable(const FlightConfig& shape, int index, ThrottleTrigger trigger) {
  if (std::string why = throttle_event_unavailable(shape, index); !why.empty()) return why;
  const ThrottleTrigger has = stage(shape, stage_of(index)).throttle_events[std::size_t(event_of(index))].trigger;
  if (has == trigger) return {};
  const auto form = [](ThrottleTrigger t) {
    return t == ThrottleTrigger::Time ? "a time window (start_s, duration_s)"
           : t == ThrottleTrigger::Mach ? "a Mach window (start_mach, end_mach)"
                                        : "a dynamic-pressure window (above_dynamic_pressure_psf)";
  };
  return "vehicle.stage" + std::to_string(stage_of(index)) + ".throttle_events[" + std::to_string(event_of(index)) +
         "] is " + form(has) + ", not " + form(trigger);
}
std::string timed_throttle_unavailable(const FlightConfig& shape, int index) {
  return throttle_form_unavailable(shape, index, ThrottleTrigger::Time);
}
std::string mach_throttle_unavailable(const FlightConfig& shape, int index) {
  return throttle_form_unavailable(shape, index, ThrottleTrigger::Mach);
}
std::string pressure_throttle_unavailable(const FlightConfig& shape, int index) {
  return throttle_form_unavailable(shape, index, ThrottleTrigger::DynamicPressure);
}
ThrottleEvent& throttle_event(FlightConfig& c, int index) {
  return stage(c, stage_of(index)).throttle_events[std::size_t(event_of(index))];
}
const ThrottleEvent& throttle_event(const FlightConfig& c, int index) {
  return stage(c, stage_of(index)).throttle_events[std::size_t(event_of(index))];
}
std::string inert_mass_unavailable(const FlightConfig& shape, int n) {
  if (std::string why = stage_unavailable(shape, n); !why.empty()) return why;
  return stage(shape, n).inert_fraction ? "stage" + std::to_string(n) + " inert mass is given as inert_fraction"
                                        : std::string();
}
std::string inert_fraction_unavailable(const FlightConfig& shape, int n) {
  if (std::string why = stage_unavailable(shape, n); !why.empty()) return why;
  return stage(shape, n).inert_fraction ? std::string()
                                        : "stage" + std::to_string(n) + " inert mass is given as inert_mass_kg";
}
std::string boosters_unavailable(const FlightConfig& shape, int) {
  return shape.vehicle.boosters ? std::string() : "the vehicle has no boosters";
}
std::string site_unavailable(const FlightConfig& shape, int) {
  return shape.initial_state ? std::string(kNoPitchProgram) : std::string();
}
std::string always_available(const FlightConfig&, int) { return {}; }
std::string wind_unavailable(const FlightConfig& shape, int) {
  return shape.wind.blows() ? std::string() : "the study has no [wind] (still air has nothing to scale)";
}
std::string wind_profiles_unavailable(const FlightConfig& shape, int) {
  return shape.wind_profiles.size() > 1 ? std::string() : "the study lists no [wind] profiles to choose from";
}
/// Wind profile `index` of the study's list, at the scale the wind had.
void choose_wind_profile(FlightConfig& c, double index) {
  const double scale = c.wind.scale();
  c.wind_profile_index = static_cast<std::size_t>(index);
  if (c.wind_profile_index < c.wind_profiles.size()) c.wind = c.wind_profiles[c.wind_profile_index];
  c.wind.set_scale(scale);
}

double event_start(const FlightConfig& c, int i) { return event(c, i).start_s; }
void set_event_start(FlightConfig& c, int i, double v) { event(c, i).start_s = v; }
double event_start_after(const FlightConfig& c, int i) { return *event(c, i).start_after_s; }
void set_event_start_after(FlightConfig& c, int i, double v) { event(c, i).start_after_s = v; }
double event_duration(const FlightConfig& c, int i) { return event(c, i).duration_s; }
void set_event_duration(FlightConfig& c, int i, double v) { event(c, i).duration_s = v; }
double event_rate(const FlightConfig& c, int i) { return event(c, i).rate_rad_s; }
void set_event_rate(FlightConfig& c, int i, double v) { event(c, i).rate_rad_s = v; }

const DesignParameterRow kRows[] = {
    {"pitch.primary.start_s", "s", PitchEvent::kStart, 1.0, FirstChanged::PitchProgram,
     RowIndex::None, start_unavailable, event_start, set_event_start},
    {"pitch.primary.duration_s", "s", PitchEvent::kDuration, 1.0, FirstChanged::PitchProgram,
     RowIndex::None, duration_unavailable, event_duration, set_event_duration},
    {"pitch.primary.rate_deg_s", "deg/s", PitchEvent::kRate, kDeg, FirstChanged::PitchProgram,
     RowIndex::None, event_unavailable, event_rate, set_event_rate},
    {"pitch.secondary[#].start_s", "s", PitchEvent::kStart, 1.0, FirstChanged::PitchProgram,
     RowIndex::SecondaryEvent, start_unavailable, event_start, set_event_start},
    {"pitch.secondary[#].start_after_s", "s", PitchEvent::kStartAfter, 1.0, FirstChanged::PitchProgram,
     RowIndex::SecondaryEvent, start_after_unavailable, event_start_after, set_event_start_after},
    {"pitch.secondary[#].duration_s", "s", PitchEvent::kDuration, 1.0, FirstChanged::PitchProgram,
     RowIndex::SecondaryEvent, duration_unavailable, event_duration, set_event_duration},
    {"pitch.secondary[#].rate_deg_s", "deg/s", PitchEvent::kRate, kDeg, FirstChanged::PitchProgram,
     RowIndex::SecondaryEvent, event_unavailable, event_rate, set_event_rate},
    {"vehicle.stage#.propellant_mass_kg", "kg", CoreStage::kPropellantMass, 1.0, FirstChanged::Ignition,
     RowIndex::Stage, stage_unavailable, [](const FlightConfig& c, int n) { return stage(c, n).propellant_mass_kg; },
     [](FlightConfig& c, int n, double v) { stage(c, n).set_propellant_mass(v); }},
    {"vehicle.stage#.inert_mass_kg", "kg", CoreStage::kInertMass, 1.0, FirstChanged::Ignition, RowIndex::Stage,
     inert_mass_unavailable, [](const FlightConfig& c, int n) { return stage(c, n).inert_mass_kg; },
     [](FlightConfig& c, int n, double v) { stage(c, n).inert_mass_kg = v; }},
    {"vehicle.stage#.inert_fraction", "1", CoreStage::kInertFraction, 1.0, FirstChanged::Ignition, RowIndex::Stage,
     inert_fraction_unavailable, [](const FlightConfig& c, int n) { return *stage(c, n).inert_fraction; },
     [](FlightConfig& c, int n, double v) {
       CoreStage& s = stage(c, n);
       s.inert_fraction = v;
       s.set_propellant_mass(s.propellant_mass_kg);  // the inert mass follows the fraction
     }},
    {"vehicle.stage#.engine_count", "1", LiquidCluster::kEngineCount, 1.0, FirstChanged::Ignition,
     RowIndex::Stage, stage_unavailable,
     [](const FlightConfig& c, int n) { return double(stage(c, n).engines.engine_count); },
     [](FlightConfig& c, int n, double v) { stage(c, n).engines.engine_count = int(v); }},
    {"vehicle.stage#.throttle", "1", LiquidCluster::kThrottle, 1.0, FirstChanged::Ignition, RowIndex::Stage,
     stage_unavailable, [](const FlightConfig& c, int n) { return stage(c, n).engines.throttle; },
     [](FlightConfig& c, int n, double v) { stage(c, n).engines.throttle = v; }},
    {"vehicle.stage#.throttle_events[#].start_s", "s", ThrottleEvent::kStart, 1.0, FirstChanged::Ignition,
     RowIndex::StageThrottleEvent, timed_throttle_unavailable,
     [](const FlightConfig& c, int i) { return throttle_event(c, i).start_s; },
     [](FlightConfig& c, int i, double v) { throttle_event(c, i).start_s = v; }},
    {"vehicle.stage#.throttle_events[#].duration_s", "s", ThrottleEvent::kDuration, 1.0, FirstChanged::Ignition,
     RowIndex::StageThrottleEvent, timed_throttle_unavailable,
     [](const FlightConfig& c, int i) { return throttle_event(c, i).duration_s; },
     [](FlightConfig& c, int i, double v) { throttle_event(c, i).duration_s = v; }},
    {"vehicle.stage#.throttle_events[#].level", "1", ThrottleEvent::kLevel, 1.0, FirstChanged::Ignition,
     RowIndex::StageThrottleEvent, throttle_event_unavailable,
     [](const FlightConfig& c, int i) { return throttle_event(c, i).level; },
     [](FlightConfig& c, int i, double v) { throttle_event(c, i).level = v; }},
    {"vehicle.stage#.throttle_events[#].start_mach", "1", ThrottleEvent::kMach, 1.0, FirstChanged::Ignition,
     RowIndex::StageThrottleEvent, mach_throttle_unavailable,
     [](const FlightConfig& c, int i) { return throttle_event(c, i).start_mach; },
     [](FlightConfig& c, int i, double v) { throttle_event(c, i).start_mach = v; }},
    {"vehicle.stage#.throttle_events[#].end_mach", "1", ThrottleEvent::kMach, 1.0, FirstChanged::Ignition,
     RowIndex::StageThrottleEvent, mach_throttle_unavailable,
     [](const FlightConfig& c, int i) { return throttle_event(c, i).end_mach; },
     [](FlightConfig& c, int i, double v) { throttle_event(c, i).end_mach = v; }},
    {"vehicle.stage#.throttle_events[#].above_dynamic_pressure_psf", "psf", ThrottleEvent::kDynamicPressure,
     units::kPascalPerPsf, FirstChanged::Ignition, RowIndex::StageThrottleEvent, pressure_throttle_unavailable,
     [](const FlightConfig& c, int i) { return throttle_event(c, i).above_dynamic_pressure_pa; },
     [](FlightConfig& c, int i, double v) { throttle_event(c, i).above_dynamic_pressure_pa = v; }},
    {"vehicle.stage#.vacuum_thrust_n", "N", LiquidEngineSpec::kVacuumThrust, 1.0, FirstChanged::Ignition,
     RowIndex::Stage, stage_unavailable,
     [](const FlightConfig& c, int n) { return stage(c, n).engines.engine.vacuum_thrust_n; },
     [](FlightConfig& c, int n, double v) { stage(c, n).engines.engine.vacuum_thrust_n = v; }},
    {"vehicle.stage#.vacuum_isp_s", "s", LiquidEngineSpec::kVacuumIsp, 1.0, FirstChanged::Ignition,
     RowIndex::Stage, stage_unavailable,
     [](const FlightConfig& c, int n) { return stage(c, n).engines.engine.vacuum_isp_s; },
     [](FlightConfig& c, int n, double v) { stage(c, n).engines.engine.vacuum_isp_s = v; }},
    {"vehicle.boosters.count", "1", BoosterSet::kCount, 1.0, FirstChanged::Ignition, RowIndex::None,
     boosters_unavailable, [](const FlightConfig& c, int) { return double(c.vehicle.boosters->count); },
     [](FlightConfig& c, int, double v) { c.vehicle.boosters->count = int(v); }},
    {"vehicle.boosters.thrust_factor", "1", BoosterSet::kThrustFactor, 1.0, FirstChanged::Ignition,
     RowIndex::None, boosters_unavailable, [](const FlightConfig& c, int) { return c.vehicle.boosters->thrust_factor; },
     [](FlightConfig& c, int, double v) { c.vehicle.boosters->thrust_factor = v; }},
    {"vehicle.boosters.burn_time_scale", "1", BoosterSet::kBurnTimeScale, 1.0, FirstChanged::Ignition,
     RowIndex::None, boosters_unavailable,
     [](const FlightConfig& c, int) { return c.vehicle.boosters->burn_time_scale; },
     [](FlightConfig& c, int, double v) { c.vehicle.boosters->burn_time_scale = v; }},
    {"vehicle.boosters.vacuum_isp_s", "s", SolidMotorSpec::kVacuumIsp, 1.0, FirstChanged::Ignition,
     RowIndex::None, boosters_unavailable,
     [](const FlightConfig& c, int) { return c.vehicle.boosters->motor.vacuum_isp_s; },
     [](FlightConfig& c, int, double v) { c.vehicle.boosters->motor.vacuum_isp_s = v; }},
    {"vehicle.payload_mass_kg", "kg", Vehicle::kPayloadMass, 1.0, FirstChanged::Ignition, RowIndex::None,
     always_available, [](const FlightConfig& c, int) { return c.vehicle.payload_mass_kg; },
     [](FlightConfig& c, int, double v) { c.vehicle.payload_mass_kg = v; }},
    {"vehicle.shroud_mass_kg", "kg", Vehicle::kShroudMass, 1.0, FirstChanged::Ignition, RowIndex::None,
     always_available, [](const FlightConfig& c, int) { return c.vehicle.shroud_mass_kg; },
     [](FlightConfig& c, int, double v) { c.vehicle.shroud_mass_kg = v; }},
    {"target.altitude_m", "m", TargetOrbit::kAltitude, 1.0, FirstChanged::Ignition, RowIndex::None,
     always_available, [](const FlightConfig& c, int) { return c.target.altitude_m; },
     [](FlightConfig& c, int, double v) { c.target.altitude_m = v; }},
    {"aerodynamics.drag_factor", "1", Aerodynamics::kDragFactor, 1.0, FirstChanged::Ignition, RowIndex::None,
     always_available, [](const FlightConfig& c, int) { return c.aerodynamics.drag_factor(); },
     [](FlightConfig& c, int, double v) { c.aerodynamics.set_drag_factor(v); }},
    {"atmosphere.density_factor", "1", AtmosphereModel::kDensityFactor, 1.0, FirstChanged::Ignition, RowIndex::None,
     always_available, [](const FlightConfig& c, int) { return c.atmosphere.density_factor(); },
     [](FlightConfig& c, int, double v) { c.atmosphere.set_density_factor(v); }},
    {"wind.scale", "1", WindProfile::kScale, 1.0, FirstChanged::Ignition, RowIndex::None, wind_unavailable,
     [](const FlightConfig& c, int) { return c.wind.scale(); },
     [](FlightConfig& c, int, double v) { c.wind.set_scale(v); }},
    {"wind.profile", "1", ranges::kIndex, 1.0, FirstChanged::Ignition, RowIndex::None, wind_profiles_unavailable,
     [](const FlightConfig& c, int) { return double(c.wind_profile_index); },
     [](FlightConfig& c, int, double v) { choose_wind_profile(c, v); }},
    {"launch_site.azimuth_deg", "deg", LaunchSite::kAzimuth, kDeg, FirstChanged::Ignition, RowIndex::None,
     site_unavailable, [](const FlightConfig& c, int) { return c.site.azimuth_rad; },
     [](FlightConfig& c, int, double v) { c.site.azimuth_rad = v; }},
};

/// The thesis's five variables by their short names (its Table 2.4), and the keys they stand for.
constexpr std::pair<std::string_view, std::string_view> kAliases[] = {
    {"pitch_start_s", "pitch.primary.start_s"},
    {"pitch_length_s", "pitch.primary.duration_s"},
    {"pitch_rate_deg_s", "pitch.primary.rate_deg_s"},
    {"stage1_propellant_kg", "vehicle.stage1.propellant_mass_kg"},
    {"stage2_propellant_kg", "vehicle.stage2.propellant_mass_kg"},
};

/// The numbers `key` holds where `pattern` has '#' (each a decimal integer >= 0), if it matches.
std::optional<std::vector<int>> match_pattern(std::string_view pattern, std::string_view key) {
  std::vector<int> numbers;
  while (true) {
    const std::size_t hash = pattern.find('#');
    if (hash == std::string_view::npos) {
      if (key != pattern) return std::nullopt;
      return numbers;
    }
    if (key.substr(0, hash) != pattern.substr(0, hash)) return std::nullopt;
    key.remove_prefix(hash);
    pattern.remove_prefix(hash + 1);
    int number = 0;
    const auto res = std::from_chars(key.data(), key.data() + key.size(), number);
    if (res.ec != std::errc() || res.ptr == key.data() || number < 0 || !std::isdigit(static_cast<unsigned char>(key[0]))) {
      return std::nullopt;
    }
    numbers.push_back(number);
    key.remove_prefix(std::size_t(res.ptr - key.data()));
  }
}

/// The row whose pattern `key` (canonical) matches, and the index its '#' stand for.
std::optional<std::pair<const DesignParameterRow*, int>> match(std::string_view key) {
  for (const DesignParameterRow& row : kRows) {
    const auto numbers = match_pattern(row.pattern, key);
    if (!numbers) continue;
    const bool stage_first = row.index == RowIndex::Stage || row.index == RowIndex::StageThrottleEvent;
    if (stage_first && (*numbers)[0] != 1 && (*numbers)[0] != 2) continue;
    switch (row.index) {
      case RowIndex::None: return std::pair{&row, -1};
      case RowIndex::Stage:
      case RowIndex::SecondaryEvent: return std::pair{&row, (*numbers)[0]};
      case RowIndex::StageThrottleEvent: return std::pair{&row, stage_event_index((*numbers)[0], (*numbers)[1])};
    }
  }
  return std::nullopt;
}

[[noreturn]] void not_a_design_parameter(const std::string& key, const std::string& where) {
  std::string list;
  for (const std::string& line : design_parameter_list()) list += "\n  " + line;
  throw ConfigError(where + ": " + key + ": not a design parameter; these can be swept or optimized:" + list);
}

}  // namespace

std::string_view DesignParameter::units() const { return row_->units; }

ValueRange DesignParameter::range() const {
  // The type's range in study units: bounds divided by the unit's size in SI; shown as the type shows it.
  ValueRange r = row_->range;
  r.lower /= row_->si_per_unit;
  r.upper /= row_->si_per_unit;
  r.display_per_si *= row_->si_per_unit;
  return r;
}

FirstChanged DesignParameter::first_changed() const { return row_->first_changed; }

double DesignParameter::value_in(const FlightConfig& config) const {
  return row_->read(config, index_) / row_->si_per_unit;
}

void DesignParameter::apply(FlightConfig& config, double value) const {
  row_->write(config, index_, value * row_->si_per_unit);
}

std::string canonical_design_key(const std::string& key) {
  for (const auto& [alias, canonical] : kAliases) {
    if (key == alias) return std::string(canonical);
  }
  return key;
}

DesignParameter find_design_parameter(const std::string& key, const FlightConfig& shape, const std::string& where) {
  const std::string k = canonical_design_key(key);
  const auto found = match(k);
  if (!found) not_a_design_parameter(k, where);
  const auto [row, index] = *found;
  if (std::string why = row->unavailable(shape, index); !why.empty()) {
    throw ConfigError(where + ": " + (why.starts_with(":") ? k + why : why));
  }
  return DesignParameter(row, index, k);
}

DesignParameter design_parameter_rule(const std::string& key) {
  const std::string k = canonical_design_key(key);
  const auto found = match(k);
  if (!found) throw std::logic_error("design_parameter_rule(\"" + key + "\"): not a design parameter");
  return DesignParameter(found->first, found->second, k);
}

bool is_design_key(const std::string& key) { return match(canonical_design_key(key)).has_value(); }

std::vector<std::string> design_parameter_list() {
  std::vector<std::string> lines;
  for (const DesignParameterRow& row : kRows) {
    std::string pattern(row.pattern);
    const bool stage_first = row.index == RowIndex::Stage || row.index == RowIndex::StageThrottleEvent;
    bool first = true;
    for (std::size_t hash = pattern.find('#'); hash != std::string::npos; hash = pattern.find('#'), first = false) {
      pattern.replace(hash, 1, first && stage_first ? "1|2" : "i");
    }
    const int example = row.index == RowIndex::Stage ? 1 : row.index == RowIndex::StageThrottleEvent ? 0 : -1;
    const DesignParameter p(&row, example, pattern);
    std::string aliases;
    for (const auto& [alias, canonical] : kAliases) {
      if (match(canonical) && match(canonical)->first == &row) {
        aliases += (aliases.empty() ? " (alias " : ", ") + std::string(alias) + " for " + std::string(canonical);
      }
    }
    lines.push_back(pattern + " [" + std::string(row.units) + "] " + p.constraint() + (aliases.empty() ? "" : aliases + ")"));
  }
  return lines;
}

}  // namespace theo
