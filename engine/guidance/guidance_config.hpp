#pragma once
/// How the upper stage is steered: the thesis's open-loop pitch program to burnout (the default),
/// or closed-loop explicit guidance (engine/guidance/upfg.hpp) from a chosen event to a cutoff on
/// the target orbit. Immutable configuration (FlightConfig::guidance).
#include <cstdint>
#include <optional>
#include <string_view>

#include "engine/core/field_violation.hpp"
#include "engine/core/units.hpp"

namespace theo {

enum class GuidanceMode : std::int8_t {
  OpenLoop = 0,  ///< the pitch program to final burnout (thesis §2.3.2)
  Upfg = 1,      ///< Unified Powered Flight Guidance from `start` to the cutoff on target
};
std::string_view to_string(GuidanceMode m);

/// The instant closed-loop guidance takes over the attitude from the pitch program.
enum class GuidanceStart : std::int8_t {
  BoosterSeparation = 0,  ///< the boosters' separation (the core flies on)
  StageSeparation = 1,    ///< stage 1's separation (stage 2 flies on)
  ShroudJettison = 2,     ///< the shroud's jettison (above the sensible atmosphere)
  Time = 3,               ///< a mission time, GuidanceConfig::start_s
};
std::string_view to_string(GuidanceStart s);

struct GuidanceConfig {
  GuidanceMode mode = GuidanceMode::OpenLoop;
  GuidanceStart start = GuidanceStart::ShroudJettison;
  /// Mission time of engagement with start = Time [s].
  double start_s = 0.0;
  /// Guidance cycle [s]: the law is re-solved from the state every cycle and flown between them.
  /// 2 s by default: the slow end of the 0.5-2 s real ones run at (the Shuttle's PEG major cycle
  /// was about 2 s), so a guided flight takes the fewest events.
  double cycle_s = 2.0;
  /// The steering is held (the last solution flown to the cutoff, no further re-solving) once the
  /// time to go falls below this [s]: the solution's sensitivity to the state grows without bound
  /// as the time to go vanishes (every explicit guidance law freezes its steering there).
  double terminal_s = 8.0;
  /// The target orbit's inclination [rad] (0 prograde equatorial .. pi): the law steers into the
  /// plane of that inclination through the vehicle's position at engagement, of the two the one
  /// nearer the plane flown (the ascending or descending pass). Absent: the plane flown at
  /// engagement, no out-of-plane steering.
  std::optional<double> inclination_rad;

  static constexpr ValueRange kStart = ranges::kPositive;
  /// 0.5-2 s, the cycles real explicit guidance runs at.
  static constexpr ValueRange kCycle{0.5, 2.0};
  static constexpr ValueRange kTerminal{0.0, 120.0};
  static constexpr ValueRange kInclination{0.0, units::kPi, false, false, false, units::kDegPerRad, " deg"};

  bool closed_loop() const { return mode != GuidanceMode::OpenLoop; }
  /// The first field outside its range (start_s with start = Time, cycle_s, terminal_s,
  /// inclination_rad), or none.
  std::optional<FieldViolation> violation() const;
};

}  // namespace theo
