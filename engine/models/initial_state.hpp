#pragma once
/// A flight that starts in the air (air launch, upper stage, ballistic body, the NESC check cases)
/// instead of on the pad: a geodetic position and an Earth-relative velocity in the local
/// geodetic north-east-down frame at mission time t = 0. Immutable configuration.
#include <Eigen/Core>
#include <optional>

#include "engine/core/field_violation.hpp"

#include "engine/models/planet.hpp"

namespace theo {

struct InitialState {
  double geodetic_latitude_rad = 0.0;  ///< [rad]
  double longitude_rad = 0.0;          ///< east positive [rad]
  double geodetic_altitude_m = 0.0;    ///< height above the ellipsoid along its normal [m]
  double velocity_north_m_s = 0.0;     ///< Earth-relative velocity, local geodetic NED [m/s]
  double velocity_east_m_s = 0.0;
  double velocity_down_m_s = 0.0;

  /// At or above the ellipsoid.
  static constexpr ValueRange kGeodeticAltitude{0.0, ranges::kInf, false, false, false, 1.0, "",
                                                " (at or above the ellipsoid)"};
  static constexpr ValueRange kVelocity = ranges::kFinite;
  /// The first field outside its range: latitude and longitude (engine/models/geodetic.hpp),
  /// altitude in kGeodeticAltitude, finite velocities. None when all are in range.
  std::optional<FieldViolation> violation() const;
  /// Throws ConfigError "<field> = <value>: must be <constraint>" for the first violation.
  void validate() const;
};

/// ECI position [m] and inertial velocity [m/s] at t = 0, when ECI and Earth-fixed axes coincide:
/// v = v_rel + omega x r.
struct EciState {
  Eigen::Vector3d r, v;
};
EciState eci_state(const InitialState& s, const Planet& planet);

}  // namespace theo
