#include "engine/models/planet.hpp"

#include <cmath>
#include <numbers>

#include "engine/core/config_error.hpp"

namespace theo {

PlanetConstants wgs84_constants() {
  return {"wgs84", 6378137.0, 6356752.3142, 3.986004418e14, 7.292115e-5,
          0.484166774985e-3 * std::sqrt(5.0)};
}

PlanetConstants thesis_table_2_2_constants() {
  return {"thesis_table_2_2", 6378214.0, 6356829.0, 6.6726e-11 * 5.9736e24, 7.29e-5,
          0.484166774985e-3 * std::sqrt(5.0)};
}

PlanetConstants spherical(PlanetConstants c) {
  c.polar_radius_m = c.equatorial_radius_m;
  c.name += " sphere";
  return c;
}

PlanetConstants without_j2(PlanetConstants c) {
  c.j2 = 0.0;
  c.name += " point-mass";
  return c;
}

PlanetConstants non_rotating(PlanetConstants c) {
  c.rotation_rate_rad_s = 0.0;
  c.name += " non-rotating";
  return c;
}

Planet::Planet(PlanetConstants constants, GravityModelKind gravity)
    : c_(std::move(constants)), gravity_(gravity) {
  if (!(c_.polar_radius_m > 0.0 && c_.equatorial_radius_m >= c_.polar_radius_m)) {
    throw ConfigError("planet: radii must satisfy equatorial >= polar > 0");
  }
  if (!(c_.gm_m3_s2 > 0.0)) throw ConfigError("planet: GM must be > 0");
  thesis_g0_m_s2_ = somigliana_gravity_m_s2(std::numbers::pi / 4.0);
  inv_a2_ = 1.0 / (c_.equatorial_radius_m * c_.equatorial_radius_m);
  inv_b2_ = 1.0 / (c_.polar_radius_m * c_.polar_radius_m);
}

double Planet::somigliana_gravity_m_s2(double geodetic_latitude_rad) {
  // Somigliana: g = ge (1 + k sin^2(lat)) / sqrt(1 - e^2 sin^2(lat)), with the thesis's constants
  // (ge = 9.7803267714 m/s^2, k = 0.00193185138639, e^2 = 0.00669437999013: the WGS-84 values it
  // prints in Eq. 2.2). The thesis's Eq. 2.2 drops the square root; we restore it.
  constexpr double ge = 9.7803267714, k = 0.00193185138639, e2 = 0.00669437999013;
  const double s2 = std::sin(geodetic_latitude_rad) * std::sin(geodetic_latitude_rad);
  return ge * (1.0 + k * s2) / std::sqrt(1.0 - e2 * s2);
}

double Planet::surface_radius_m(double sin_lat) const {
  // Eq. 2.3: r0 = a b / sqrt(b^2 cos^2 + a^2 sin^2)  ==  1 / sqrt(cos^2/a^2 + sin^2/b^2).
  const double s2 = sin_lat * sin_lat;
  return 1.0 / std::sqrt((1.0 - s2) * inv_a2_ + s2 * inv_b2_);
}

double Planet::altitude_m(const Eigen::Vector3d& r) const {
  const double rn = r.norm();
  return rn - surface_radius_m(r.z() / rn);
}

Eigen::Vector3d Planet::gravity(const Eigen::Vector3d& r) const {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  if (gravity_ == GravityModelKind::ThesisInverseSquare) {
    const double r0 = surface_radius_m(r.z() / rn);
    const double g = thesis_g0_m_s2_ * (r0 * r0) / r2;  // Eq. 2.4 with r0 + h = |r|
    return (-g / rn) * r;
  }
  // Point mass + J2 (Vallado, Fundamentals of Astrodynamics, Eq. 8-33 in ECI).
  const double mu_r3 = c_.gm_m3_s2 / (r2 * rn);
  const double k = 1.5 * c_.j2 * c_.equatorial_radius_m * c_.equatorial_radius_m / r2;
  const double z2 = r.z() * r.z() / r2;
  const double fxy = 1.0 + k * (1.0 - 5.0 * z2);
  const double fz = 1.0 + k * (3.0 - 5.0 * z2);
  return {-mu_r3 * fxy * r.x(), -mu_r3 * fxy * r.y(), -mu_r3 * fz * r.z()};
}

}  // namespace theo
