#pragma once
/// Everything one trajectory needs, immutable while flights run (Drake's System): a sweep shares
/// one FlightConfig per case across threads without locks; each flight owns its mutable state.
#include <optional>

#include "engine/core/field_violation.hpp"
#include "engine/models/aerodynamics.hpp"
#include "engine/models/atmosphere.hpp"
#include "engine/models/initial_state.hpp"
#include "engine/guidance/guidance_config.hpp"
#include "engine/integrators/integrator_options.hpp"
#include "engine/models/mission.hpp"
#include "engine/models/pitch_program.hpp"
#include "engine/models/planet.hpp"
#include "engine/models/shroud.hpp"
#include "engine/core/units.hpp"
#include "engine/models/vehicle.hpp"
#include "engine/models/wind_profile.hpp"

namespace theo {

struct FlightConfig {
  Planet planet{wgs84_constants(), GravityModelKind::CentralJ2};
  AtmosphereModel atmosphere;
  /// The air's motion relative to the Earth (default: still air, the air rotating with the Earth).
  WindProfile wind;
  /// The profiles a study lists for the design key wind.profile to choose from (`[wind] profiles`):
  /// `wind` is then wind_profiles[wind_profile_index] at `wind`'s scale. Empty: `wind` is the one.
  std::vector<WindProfile> wind_profiles;
  std::size_t wind_profile_index = 0;
  Aerodynamics aerodynamics;
  Vehicle vehicle;
  PitchProgram pitch;
  LaunchSite site;
  /// If set, the flight starts in the air from this state at t = 0 instead of on the pad at
  /// `site`: no lift-off, no pitch program (the body axis follows the Earth-relative velocity).
  std::optional<InitialState> initial_state;
  TargetOrbit target;
  SuccessTolerances tolerances;
  StructuralLimits limits;
  IntegratorOptions integrator;
  /// When the shroud is dropped, and the heating indicator's k.
  ShroudJettison shroud;
  /// Open loop (the pitch program to burnout) or closed-loop guidance of the upper stage.
  GuidanceConfig guidance;
  /// The flight stops with status time_limit at this mission time [s].
  double max_flight_time_s = 3000.0;
  static constexpr ValueRange kMaxFlightTime = ranges::kPositive;

  /// The first rule this configuration breaks, the field named by its path from here
  /// ("vehicle.stage1.throttle", "pitch.secondary[2].start_s", "limits.max_dynamic_pressure_pa"):
  /// each part's own `violation()` (the wind; the vehicle; the launch site and pitch program, or the initial
  /// state; target, tolerances, limits, integrator, shroud), max_flight_time_s, then the rule
  /// across parts: a tolerance from booster separation on needs a vehicle with boosters (without,
  /// it would never apply, silently); closed-loop guidance's own ranges and a start event this
  /// vehicle has (booster separation: boosters and a core; stage separation: two stages; shroud
  /// jettison: a shroud; a time: after the primary pitch event, in a flight from the pad).
  /// None when every rule holds.
  std::optional<FieldViolation> violation() const;
  /// Throws ConfigError naming the field, its value and the rule (FieldViolation).
  void validate() const;

 private:
  /// The guidance rules of violation(), for a closed-loop configuration.
  std::optional<FieldViolation> guidance_violation() const;
};

}  // namespace theo
