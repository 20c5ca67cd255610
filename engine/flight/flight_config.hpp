#pragma once
/// Everything one trajectory needs, immutable while flights run (Drake's System): a sweep shares
/// one FlightConfig per case across threads without locks; each flight owns its mutable state.
#include <optional>

#include "engine/core/field_violation.hpp"
#include "engine/models/aerodynamics.hpp"
#include "engine/models/atmosphere.hpp"
#include "engine/models/initial_state.hpp"
#include "engine/integrators/integrator_options.hpp"
#include "engine/models/mission.hpp"
#include "engine/models/pitch_program.hpp"
#include "engine/models/planet.hpp"
#include "engine/core/units.hpp"
#include "engine/models/vehicle.hpp"

namespace theo {

struct FlightConfig {
  Planet planet{wgs84_constants(), GravityModelKind::CentralJ2};
  AtmosphereModel atmosphere;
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
  /// Shroud jettison when the heating rate of thesis Eq. 3.5 falls to this after its peak [W/m^2]
  /// (thesis §3.2.4: 0.1 BTU/ft^2/s, Isakowitz et al. 2004).
  double shroud_jettison_heating_w_m2 = 0.1 * units::kWattPerM2PerBtuPerFt2S;
  /// k-factor of the free-molecular heating rate q_dot = k * q * V (thesis Eq. 3.5: 2).
  double heating_k_factor = 2.0;
  /// The flight stops with status time_limit at this mission time [s].
  double max_flight_time_s = 3000.0;

  /// The first rule across this configuration's parts that it breaks, with the field named by its
  /// path from here ("integrator.relative_tolerance_after_boosters"); each part's own ranges are
  /// that part's `violation()`. The one such rule: a tolerance from booster separation on needs a
  /// vehicle with boosters (without, it would never apply, silently).
  std::optional<FieldViolation> violation() const;
  /// Throws ConfigError naming the field, its value and the rule (FieldViolation).
  void validate() const;
};

}  // namespace theo
