#include "engine/models/local_frame.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/units.hpp"

namespace theo {

LocalFrame local_frame(const Eigen::Vector3d& r) {
  LocalFrame f;
  f.up = r.normalized();
  const Eigen::Vector3d e{-f.up.y(), f.up.x(), 0.0};  // z x up
  const double en = e.norm();
  f.east = en > kPoleEastNorm ? Eigen::Vector3d(e / en) : Eigen::Vector3d(0.0, 1.0, 0.0);
  f.north = f.up.cross(f.east);
  return f;
}

VelocityAngles velocity_angles(const LocalFrame& f, const Eigen::Vector3d& v) {
  const double vn = v.norm();
  if (vn == 0.0) return {0.5 * units::kPi, 0.0};
  const double vu = v.dot(f.up);
  const double ve = v.dot(f.east), vnorth = v.dot(f.north);
  double az = std::atan2(ve, vnorth);
  if (az < 0) az += 2.0 * units::kPi;
  return {std::atan2(vu, std::hypot(ve, vnorth)), az};  // atan2: no asin precision loss near +-90 deg
}

}  // namespace theo
