#include "engine/models/orbit_elements.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace theo {

OrbitElements orbit_elements(const Eigen::Vector3d& r, const Eigen::Vector3d& v, double gm) {
  OrbitElements el;
  const double rn = r.norm();
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d e_vec = v.cross(h) / gm - r / rn;
  const double energy = 0.5 * v.squaredNorm() - gm / rn;
  el.eccentricity = e_vec.norm();
  el.inclination_rad = std::acos(std::clamp(h.z() / h.norm(), -1.0, 1.0));
  // p = h^2/mu is well defined for every conic; periapsis = p / (1 + e).
  const double p = h.squaredNorm() / gm;
  el.periapsis_radius_m = p / (1.0 + el.eccentricity);
  el.semi_major_axis_m = energy != 0.0 ? -gm / (2.0 * energy) : std::numeric_limits<double>::infinity();
  el.apoapsis_radius_m = el.eccentricity < 1.0 ? p / (1.0 - el.eccentricity)
                                               : std::numeric_limits<double>::infinity();
  return el;
}

double circular_speed_m_s(double gm, double radius_m) { return std::sqrt(gm / radius_m); }

}  // namespace theo
