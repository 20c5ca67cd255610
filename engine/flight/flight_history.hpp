#pragma once
/// The full time history of one flight (the modern mav.out): one sample per output instant with
/// every state and derived quantity. Columns are described once, here, for every writer.
#include <optional>
#include <span>
#include <vector>

#include "engine/core/field_violation.hpp"
#include "engine/flight/flight_dynamics.hpp"

namespace theo {

/// The events of one instant, as bits of a history row's `events` (FlightSample::events): set on
/// the row after them, so a plot or a reader finds every event instant and its kind.
enum HistoryEvent : int {
  kEventLiftoff = 1,
  kEventPitchStart = 2,           ///< any pitch event's start (primary or secondary)
  kEventPitchEnd = 4,             ///< any pitch event's end
  kEventRealigned = 8,            ///< the body axis reached the velocity after a realignment
  kEventThrottleChange = 16,      ///< a liquid stage's throttle event starts or ends
  kEventBoosterSeparation = 32,   ///< booster burnout (dropped where a core flies on)
  kEventStageSeparation = 64,     ///< stage-1 burnout (dropped where more flies on)
  kEventStage2Ignition = 128,
  kEventShroudJettison = 256,
  kEventGuidanceStart = 512,      ///< closed-loop guidance takes over the attitude
  kEventGuidanceCutoff = 1024,    ///< the engine cut off on the target (guidance)
};

struct FlightSample {
  double time_s, altitude_m, latitude_rad, longitude_rad;
  double geodetic_altitude_m, geodetic_latitude_rad;  ///< for comparison with other tools
  double relative_speed_m_s, inertial_speed_m_s, relative_fpa_rad, inertial_fpa_rad,
      relative_azimuth_rad;
  double mass_kg, thrust_n, mass_flow_kg_s;
  double pitch_rad, alpha_rad, dynamic_pressure_pa, q_alpha_pa_rad, heating_w_m2, mach;
  double drag_coefficient, lift_coefficient, drag_n, lift_n, reference_area_m2;
  double sensed_acceleration_m_s2;
  double axial_acceleration_g;  ///< sensed acceleration along the body axis over g0 [-]
  double density_kg_m3, pressure_pa, temperature_k;
  double dv_propellant_m_s, dv_steering_m_s, dv_drag_m_s, dv_gravity_m_s;
  double x_m, y_m, z_m, vx_m_s, vy_m_s, vz_m_s;
  double earth_fixed_x_m, earth_fixed_y_m, earth_fixed_z_m;
  double velocity_north_m_s, velocity_east_m_s, velocity_down_m_s;  ///< Earth-relative, geodetic NED
  double phase;  ///< 0 pad, 1 vertical rise, 2 pitch event, 3 gravity turn, 4 realigning, 5 guided
  /// Great-circle distance over the ground from the start point [m]: the angle between the
  /// Earth-fixed positions now and at t = 0 times the ellipsoid radius under the start.
  double downrange_m;
  double events;  ///< HistoryEvent bits of the events this row follows (0: none)
};

/// Builds a sample from a flight point and its state vector; `planet` gives the ellipsoid of the
/// geodetic coordinates and the Earth rotation angle omega * t; `start_m` is the ECI (= Earth-fixed)
/// position at t = 0 [m] (the downrange distance's origin); `events` the HistoryEvent bits.
FlightSample make_sample(const FlightPoint& p, const FlightStateVector& y, const FlightMode& mode,
                         const Planet& planet, const Eigen::Vector3d& start_m, int events = 0);

/// One column of the history: name, units, description, accessor.
struct HistoryColumn {
  const char* name;
  const char* units;
  const char* description;
  double FlightSample::*member;
};
std::span<const HistoryColumn> history_columns();

/// What a study's [output] asks of a recorded history.
struct OutputOptions {
  double history_interval_s = 1.0;  ///< sample spacing [s]; event instants are always added

  /// At least 1 ms, so that t + interval advances t...
  static constexpr double kMinHistoryInterval_s = 1e-3;
  /// ... and at most this many samples (~40 doubles each) over the longest flight.
  static constexpr double kMaxHistorySamples = 1e7;
  /// history_interval_s outside [kMinHistoryInterval_s, ...) or giving more than kMaxHistorySamples
  /// over a flight of `max_flight_time_s`, or none.
  std::optional<FieldViolation> violation(double max_flight_time_s) const;
};

struct FlightHistory {
  double interval_s = OutputOptions{}.history_interval_s;  ///< output spacing [s]; event instants are always added
  std::vector<FlightSample> samples;
};

}  // namespace theo
