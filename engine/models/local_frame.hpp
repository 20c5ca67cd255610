#pragma once
/// Local geocentric frame at an ECI position and the thesis's derived quantities of a state.
/// "Up" is the geocentric radial direction (the thesis's local horizontal is normal to r).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace theo {

struct LocalFrame {
  Eigen::Vector3d up, east, north;  ///< unit vectors in ECI
};

/// |z x up| [-] below which the position counts as over a pole, where east has no direction and
/// is taken along +y (local_frame, and the rate of its horizontal in FlightDynamics).
inline constexpr double kPoleEastNorm = 1e-12;

/// Frame at ECI position r [m] (z is the spin axis). At the poles east is taken along +y.
LocalFrame local_frame(const Eigen::Vector3d& r);

/// Earth-relative velocity v - omega x r [m/s], in ECI axes.
inline Eigen::Vector3d relative_velocity(const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                                         double omega_rad_s) {
  return {v.x() + omega_rad_s * r.y(), v.y() - omega_rad_s * r.x(), v.z()};
}

/// Centripetal acceleration omega x (omega x r) = -omega^2 (x, y, 0) of a point carried round by
/// the Earth [m/s^2], ECI axes (omega along z; the double cross product without its zero terms).
inline Eigen::Vector3d centripetal_acceleration(const Eigen::Vector3d& r, double omega_rad_s) {
  return {-omega_rad_s * (omega_rad_s * r.x()), -omega_rad_s * (omega_rad_s * r.y()), 0.0};
}

/// Angles of a velocity vector in a local frame.
struct VelocityAngles {
  double flight_path_angle_rad;  ///< elevation above the local horizontal [rad]
  double azimuth_rad;            ///< compass heading of the horizontal part, 0 north, pi/2 east [rad]
};
VelocityAngles velocity_angles(const LocalFrame& f, const Eigen::Vector3d& velocity);

}  // namespace theo
