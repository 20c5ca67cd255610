#pragma once
/// Two-body orbits in closed form for tests: the state on an ellipse from its classical elements
/// through Kepler's equation (Newton to machine precision), independent of any propagator the
/// engine has (the coast integration, the guidance law's universal-variable conic).
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace theo::test {

struct Elements {
  double a, e, i, raan, argp, mean_anomaly;
};

/// Eccentric anomaly from Kepler's equation M = E - e sin E (Newton, to machine precision).
inline double eccentric_anomaly(double M, double e) {
  M = std::remainder(M, 2.0 * std::numbers::pi);
  double E = e < 0.8 ? M : std::numbers::pi;
  for (int it = 0; it < 50; ++it) {
    const double dE = (E - e * std::sin(E) - M) / (1.0 - e * std::cos(E));
    E -= dE;
    if (std::abs(dE) < 1e-15) break;
  }
  return E;
}

/// Position and velocity of an elliptic orbit (perifocal frame rotated by 3-1-3 Euler angles).
inline void kepler_state(const Elements& el, double mu, Eigen::Vector3d& r, Eigen::Vector3d& v) {
  const double E = eccentric_anomaly(el.mean_anomaly, el.e);
  const double b = el.a * std::sqrt(1.0 - el.e * el.e);
  const double rn = el.a * (1.0 - el.e * std::cos(E));
  const double n = std::sqrt(mu / (el.a * el.a * el.a));
  const Eigen::Vector3d r_pf(el.a * (std::cos(E) - el.e), b * std::sin(E), 0.0);
  const Eigen::Vector3d v_pf(-el.a * n * el.a / rn * std::sin(E), b * n * el.a / rn * std::cos(E), 0.0);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(el.raan, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(el.i, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(el.argp, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  r = R * r_pf;
  v = R * v_pf;
}

}  // namespace theo::test
