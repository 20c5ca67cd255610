#pragma once
/// Osculating Keplerian elements of an inertial state (two-body, point mass GM).
#include <Eigen/Core>

namespace theo {

struct OrbitElements {
  double semi_major_axis_m = 0.0;  ///< a [m]; negative for hyperbolic orbits
  double eccentricity = 0.0;       ///< e [-]
  double inclination_rad = 0.0;    ///< i [rad], angle between angular momentum and the spin axis
  double periapsis_radius_m = 0.0; ///< a(1 - e) [m]
  double apoapsis_radius_m = 0.0;  ///< a(1 + e) [m]; +inf when unbound (e >= 1)
};

/// Elements of ECI position r [m] and velocity v [m/s] about a body of GM [m^3/s^2].
OrbitElements orbit_elements(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double gm_m3_s2);

/// Circular orbital speed sqrt(GM / r) [m/s] at radius r [m] (thesis Eq. 2.16).
double circular_speed_m_s(double gm_m3_s2, double radius_m);

}  // namespace theo
