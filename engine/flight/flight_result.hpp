#pragma once
/// What one flight records: the burnout state, its orbit, limits, events, velocity budget, target
/// miss and status. SI units (angles in radians); NaN marks "did not happen".
#include <cstdint>
#include <string_view>

namespace theo {

/// How the flight ended.
enum class FlightStatus : std::int8_t {
  Burnout = 0,             ///< flown to final-stage burnout
  NoLiftoff = 1,           ///< thrust never exceeded weight before a propulsion element burnt out
  GroundImpact = 2,        ///< altitude fell to zero after lift-off
  TimeLimit = 3,           ///< mission time reached max_flight_time_s
  NonFinite = 4,           ///< the state became NaN or infinite
  PitchBeforeLiftoff = 5,  ///< the primary pitch event started while still on the pad
  IntegratorFailure = 6,   ///< step size collapsed or the step limit was reached
  /// Closed-loop guidance could not steer: its law found no solution (GuidanceStatus says why).
  GuidanceFailure = 7,
};
std::string_view to_string(FlightStatus s);

/// What closed-loop guidance did (FlightConfig::guidance). A guided flight that cuts off on the
/// target ends with FlightStatus::Burnout: its burnout record is the cutoff's.
enum class GuidanceStatus : std::int8_t {
  OpenLoop = 0,          ///< no closed-loop guidance configured: the pitch program to burnout
  NotEngaged = 1,        ///< configured, but the flight ended before its start event
  Cutoff = 2,            ///< engaged and cut off when the target speed was reached
  Depleted = 3,          ///< engaged, but the propellant ran out before the target speed (too little dV)
  NoConvergence = 4,     ///< its law found no finite solution (at engagement or at a cycle)
  BoostersAttached = 5,  ///< its start came with the boosters still burning, which the law does not model
  Interrupted = 6,       ///< engaged, but the flight ended otherwise before the cutoff (FlightStatus says how)
  UnreachablePlane = 7,  ///< the target inclination is below the latitude at engagement: no such plane through it
};
std::string_view to_string(GuidanceStatus s);

/// How close burnout came to the target (thesis §2.5.1).
enum class TargetClass : std::int8_t { Fail = 0, Partial = 1, Success = 2 };
std::string_view to_string(TargetClass c);

/// Within the structural limits: every limit's flag set (each flag is "margin >= 0"; an absent
/// limit's flag is always set). The one statement of "within limits", for a flight's record and
/// for a results file's columns alike.
constexpr bool within_limits(bool dynamic_pressure_ok, bool alpha_ok, bool q_alpha_ok, bool axial_acceleration_ok) {
  return dynamic_pressure_ok && alpha_ok && q_alpha_ok && axial_acceleration_ok;
}

struct FlightResult {
  FlightStatus status = FlightStatus::Burnout;
  TargetClass target_class = TargetClass::Fail;

  // Burnout (or end-of-flight) state.
  double time_s = 0.0;
  double altitude_m = 0.0;
  double latitude_rad = 0.0;          ///< geocentric
  double geodetic_altitude_m = 0.0;   ///< above the ellipsoid along its normal (other tools' altitude)
  double geodetic_latitude_rad = 0.0;
  double longitude_rad = 0.0;         ///< Earth-fixed, east positive, in (-pi, pi]
  double relative_speed_m_s = 0.0;
  double inertial_speed_m_s = 0.0;
  double relative_fpa_rad = 0.0;
  double inertial_fpa_rad = 0.0;
  double relative_azimuth_rad = 0.0;  ///< compass heading of the Earth-relative velocity
  double mass_kg = 0.0;

  // Osculating orbit at burnout.
  double semi_major_axis_m = 0.0;
  double eccentricity = 0.0;
  double inclination_rad = 0.0;
  double perigee_altitude_m = 0.0;  ///< periapsis radius minus the equatorial radius
  double apogee_altitude_m = 0.0;   ///< apoapsis radius minus the equatorial radius (inf unbound)

  double glow_kg = 0.0;

  // Extremes.
  double max_dynamic_pressure_pa = 0.0;
  double max_dynamic_pressure_time_s = 0.0;
  double max_alpha_rad = 0.0;  ///< max |alpha| below the alpha-limit ceiling altitude
  double max_alpha_time_s = 0.0;
  double max_q_alpha_pa_rad = 0.0;  ///< max q*|alpha|
  double max_q_alpha_time_s = 0.0;
  double max_heating_w_m2 = 0.0;  ///< free-molecular heating indicator k q V (thesis Eq. 3.5), not a wall heat flux
  double max_heating_time_s = 0.0;
  /// Peak axial load factor [g0]: max of the sensed (non-gravitational: thrust, drag, lift)
  /// acceleration along the body axis over standard gravity g0 = units::kStandardGravity_m_s2,
  /// after lift-off. At an event (a burnout, a throttle change) it is the limit from before it.
  double max_axial_acceleration_g = 0.0;
  double max_axial_acceleration_time_s = 0.0;

  // Margins: limit minus maximum, in SI (negative: exceeded by that much).
  double dynamic_pressure_margin_pa = 0.0;
  double alpha_margin_rad = 0.0;
  double q_alpha_margin_pa_rad = 0.0;
  double axial_acceleration_margin_g = 0.0;  ///< [g0]; +inf without a limit

  // Physical sanity flags.
  double liftoff_thrust_to_weight = 0.0;  ///< thrust / apparent weight on the pad at ignition [-]
  /// Stage 1 burns out while the boosters still burn: stage 2 ignites then and carries the burning
  /// boosters until their separation (thesis §7.3's RSRM V case: a real design complication).
  bool stage1_dry_before_boosters = false;
  double worst_miss_fraction = 0.0;  ///< largest |miss| / its success tolerance (<= 1: success band)
  /// Success, but some miss uses more than kToleranceEdgeFraction of its band.
  bool success_at_tolerance_edge = false;

  // Event times (mission time since ignition) [s].
  double liftoff_time_s = 0.0;
  double primary_pitch_start_s = 0.0;
  double primary_pitch_end_s = 0.0;
  double booster_separation_s = 0.0;
  double stage_separation_s = 0.0;
  double shroud_jettison_s = 0.0;

  // Closed-loop guidance (NaN where it did not happen).
  GuidanceStatus guidance_status = GuidanceStatus::OpenLoop;
  double guidance_start_s = 0.0;   ///< engagement [s]
  double guidance_cutoff_s = 0.0;  ///< the cutoff on target [s]
  std::int64_t guidance_cycles = 0;  ///< guidance cycles after engagement (each re-solves the law)
  /// Propellant left in the final stage at the end of powered flight [kg]: the flight performance
  /// reserve a guided cutoff leaves (0 to rounding at an open-loop final burnout; negative for a
  /// guided flight that ran dry: minus the propellant its speed deficit needed,
  /// FlightRun::guidance_shortfall_kg; NaN where powered flight did not end with the final stage
  /// alone: a failure, or the time limit).
  double propellant_remaining_kg = 0.0;

  // Velocity budget (thesis Eq. 4.13–4.14) [m/s], integrated from lift-off.
  double dv_orbit_m_s = 0.0;       ///< circular speed at the target altitude (thesis dV_LEO)
  double dv_steering_m_s = 0.0;    ///< integral of T/m (1 - cos alpha)
  double dv_drag_m_s = 0.0;        ///< integral of D/m
  double dv_gravity_m_s = 0.0;     ///< integral of -g . v_rel_hat  (= g sin gamma, central gravity)
  double dv_rotation_m_s = 0.0;    ///< Earth-rotation term: closes the budget exactly (see flight.cpp)
  double dv_required_m_s = 0.0;    ///< dv_orbit + steering + drag + gravity + rotation
  double dv_propellant_m_s = 0.0;  ///< integral of T/m (delivered by the propellant)

  // Limits (values and margins above; pass flags here: ok <=> margin >= 0).
  bool dynamic_pressure_ok = true;
  bool alpha_ok = true;
  bool q_alpha_ok = true;
  bool axial_acceleration_ok = true;  ///< always set without a limit
  bool limits_ok() const { return within_limits(dynamic_pressure_ok, alpha_ok, q_alpha_ok, axial_acceleration_ok); }

  // Target miss.
  double target_altitude_m = 0.0;
  double target_speed_m_s = 0.0;         ///< circular speed sqrt(mu/r) at the target altitude
  double altitude_miss_m = 0.0;          ///< h - h_target
  double speed_miss_m_s = 0.0;           ///< v_inertial - v_circular
  double fpa_miss_rad = 0.0;             ///< gamma_inertial - 0
  double normalized_miss = 0.0;          ///< RSS of each miss divided by its success tolerance

  // Integration statistics.
  std::int64_t rhs_evaluations = 0;
  std::int64_t steps = 0;
};

}  // namespace theo
