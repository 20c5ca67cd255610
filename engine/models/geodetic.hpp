#pragma once
/// Geodetic coordinates on an ellipsoid of revolution (semi-axes a >= b > 0; a sphere when a = b)
/// and the local north-east-down frame, as other simulation tools report them (the NESC check
/// cases, NASA/TM-2015-218675). Earth-fixed frame: z along the spin axis, x through Greenwich.
/// THEO's dynamics use the geocentric radial altitude (thesis Eq. 2.3); these conversions are for
/// initial states and reporting, never the right-hand side.
#include <Eigen/Core>
#include <cmath>
#include <optional>

#include "engine/core/field_violation.hpp"
#include "engine/core/units.hpp"

namespace theo {

struct Geodetic {
  double latitude_rad = 0.0;   ///< geodetic latitude: angle of the ellipsoid normal [rad]
  double longitude_rad = 0.0;  ///< east positive, in (-pi, pi] [rad]
  double altitude_m = 0.0;     ///< height above the ellipsoid along its normal [m]
};

/// Earth-fixed position [m] of a geodetic point (closed form).
Eigen::Vector3d earth_fixed_from_geodetic(const Geodetic& g, double a_m, double b_m);

/// Geodetic coordinates of an Earth-fixed position [m]: Heikkinen's exact closed form (1982; Zhu,
/// IEEE TAES 30(3), 1994), valid at any latitude and altitude outside the ellipsoid's core
/// (|r| > 50 km), with no iteration.
Geodetic geodetic_from_earth_fixed(const Eigen::Vector3d& r_m, double a_m, double b_m);

/// Latitude [rad]: [-90, 90] deg.
inline constexpr ValueRange kLatitudeRange{-90.0 * units::kRadPerDeg, 90.0 * units::kRadPerDeg, false, false,
                                           false, units::kDegPerRad, " deg"};
/// Longitude [rad], east positive, either way of counting a full turn: [-180, 360] deg.
inline constexpr ValueRange kLongitudeRange{-180.0 * units::kRadPerDeg, 360.0 * units::kRadPerDeg, false, false,
                                            false, units::kDegPerRad, " deg"};

/// The range a configured position must lie in: kLatitudeRange and kLongitudeRange. The violation names
/// `latitude_field` or `longitude_field`; none when both are in range (NaN is out of range).
std::optional<FieldViolation> position_violation(const char* latitude_field, double latitude_rad,
                                                 const char* longitude_field, double longitude_rad);

/// Unit north, east and down vectors at geodetic latitude and longitude, in Earth-fixed axes.
struct NedFrame {
  Eigen::Vector3d north, east, down;
};
NedFrame ned_frame(double geodetic_latitude_rad, double longitude_rad);

/// Earth-fixed vector of an ECI vector at Earth rotation angle theta = omega t [rad] (the frames
/// coincide at t = 0): a rotation by -theta about z.
inline Eigen::Vector3d earth_fixed_from_eci(const Eigen::Vector3d& v, double theta_rad) {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}

}  // namespace theo
