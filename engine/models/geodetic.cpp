#include "engine/models/geodetic.hpp"

#include <cmath>

#include "engine/core/units.hpp"

namespace theo {

Eigen::Vector3d earth_fixed_from_geodetic(const Geodetic& g, double a, double b) {
  const double e2 = 1.0 - (b * b) / (a * a);
  const double sl = std::sin(g.latitude_rad), cl = std::cos(g.latitude_rad);
  const double n = a / std::sqrt(1.0 - e2 * sl * sl);  // prime-vertical radius of curvature
  return {(n + g.altitude_m) * cl * std::cos(g.longitude_rad),
          (n + g.altitude_m) * cl * std::sin(g.longitude_rad), (n * (1.0 - e2) + g.altitude_m) * sl};
}

Geodetic geodetic_from_earth_fixed(const Eigen::Vector3d& r, double a, double b) {
  // Heikkinen (Zhu 1994, Eq. 5-16), in Zhu's symbols.
  const double a2 = a * a, b2 = b * b;
  const double e2 = 1.0 - b2 / a2;      // first eccentricity squared
  const double ep2 = a2 / b2 - 1.0;     // second eccentricity squared
  const double z = r.z(), z2 = z * z;
  const double p = std::hypot(r.x(), r.y());
  const double p2 = p * p;
  const double F = 54.0 * b2 * z2;
  const double G = p2 + (1.0 - e2) * z2 - e2 * (a2 - b2);
  const double c = e2 * e2 * F * p2 / (G * G * G);
  const double s = std::cbrt(1.0 + c + std::sqrt(c * c + 2.0 * c));
  const double k = s + 1.0 + 1.0 / s;
  const double P = F / (3.0 * k * k * G * G);
  const double Q = std::sqrt(1.0 + 2.0 * e2 * e2 * P);
  // On the spin axis (p = 0) rounding can take the radicand a hair below zero: clamp it.
  const double r0 = -P * e2 * p / (1.0 + Q) +
                    std::sqrt(std::max(0.0, 0.5 * a2 * (1.0 + 1.0 / Q) -
                                                P * (1.0 - e2) * z2 / (Q * (1.0 + Q)) - 0.5 * P * p2));
  const double dp = p - e2 * r0;
  const double U = std::sqrt(dp * dp + z2);
  const double V = std::sqrt(dp * dp + (1.0 - e2) * z2);
  const double z0 = b2 * z / (a * V);
  Geodetic g;
  g.altitude_m = U * (1.0 - b2 / (a * V));
  g.latitude_rad = std::atan2(z + ep2 * z0, p);
  g.longitude_rad = std::atan2(r.y(), r.x());
  return g;
}

std::optional<FieldViolation> position_violation(const char* latitude_field, double latitude_rad,
                                                 const char* longitude_field, double longitude_rad) {
  if (auto v = range_violation(latitude_field, latitude_rad, kLatitudeRange)) return v;
  return range_violation(longitude_field, longitude_rad, kLongitudeRange);
}

NedFrame ned_frame(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  return {{-sl * co, -sl * so, cl}, {-so, co, 0.0}, {-cl * co, -cl * so, -sl}};
}

}  // namespace theo
