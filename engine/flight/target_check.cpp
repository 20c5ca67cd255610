#include "engine/flight/target_check.hpp"

#include <algorithm>
#include <cmath>

namespace theo {

namespace {
struct Scaled {
  double h, v, g;
};
Scaled scaled(const TargetMiss& m, const SuccessTolerances& tol) {
  return {m.altitude_miss_m / (tol.altitude_fraction * m.target_altitude_m),
          m.speed_miss_m_s / (tol.velocity_fraction * m.target_speed_m_s),
          m.fpa_miss_rad / tol.flight_path_angle_rad};
}
}  // namespace

TargetClass classify_target(const TargetMiss& m, FlightStatus status, const SuccessTolerances& tol) {
  if (status != FlightStatus::Burnout) return TargetClass::Fail;
  const Scaled s = scaled(m, tol);
  if (std::abs(s.h) <= 1.0 && std::abs(s.v) <= 1.0 && std::abs(s.g) <= 1.0) return TargetClass::Success;
  if (m.fpa_miss_rad >= tol.partial_fpa_min_rad && m.fpa_miss_rad <= tol.partial_fpa_max_rad) {
    return TargetClass::Partial;
  }
  return TargetClass::Fail;
}

double worst_miss_fraction(const TargetMiss& m, const SuccessTolerances& tol) {
  const Scaled s = scaled(m, tol);
  return std::max({std::abs(s.h), std::abs(s.v), std::abs(s.g)});
}

double normalized_miss(const TargetMiss& m, const SuccessTolerances& tol) {
  const Scaled s = scaled(m, tol);
  return std::sqrt(s.h * s.h + s.v * s.v + s.g * s.g);
}

}  // namespace theo
