#pragma once
/// A flight state for the dynamics tests: a point above the ellipsoid and an Earth-relative
/// velocity given by its flight-path angle and heading, in ECI at t = 0 (Earth-fixed = ECI then).
#include <cmath>
#include <numbers>

#include "engine/flight/flight_dynamics.hpp"

namespace theo::test {

/// Geocentric latitude and longitude [deg], altitude above the ellipsoid [m], |v_rel| [m/s],
/// flight-path angle and heading from north [deg]; mass [kg]; the budget quadratures zero.
inline FlightStateVector flight_state(const Planet& planet, double lat_deg, double lon_deg, double alt_m,
                                      double speed_m_s, double gamma_deg, double heading_deg, double mass_kg) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double phi = lat_deg * kDeg, lon = lon_deg * kDeg;
  const Eigen::Vector3d u(std::cos(phi) * std::cos(lon), std::cos(phi) * std::sin(lon), std::sin(phi));
  const Eigen::Vector3d e(-std::sin(lon), std::cos(lon), 0.0);
  const Eigen::Vector3d n = u.cross(e);
  const Eigen::Vector3d r = (planet.surface_radius_m(std::sin(phi)) + alt_m) * u;
  const double gam = gamma_deg * kDeg, hdg = heading_deg * kDeg;
  const Eigen::Vector3d v_rel = speed_m_s * (std::sin(gam) * u + std::cos(gam) * (std::sin(hdg) * e + std::cos(hdg) * n));
  FlightStateVector y = FlightStateVector::Zero();
  y.segment<3>(idx::r) = r;
  y.segment<3>(idx::v) = v_rel + planet.angular_velocity().cross(r);
  y[idx::mass] = mass_kg;
  return y;
}

}  // namespace theo::test
