#include "engine/models/initial_state.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <utility>

#include "engine/models/geodetic.hpp"

namespace theo {

std::optional<FieldViolation> InitialState::violation() const {
  if (auto v = position_violation("geodetic_latitude_rad", geodetic_latitude_rad, "longitude_rad", longitude_rad)) {
    return v;
  }
  if (auto v = range_violation("geodetic_altitude_m", geodetic_altitude_m, kGeodeticAltitude)) return v;
  if (auto v = range_violation("velocity_north_m_s", velocity_north_m_s, kVelocity)) return v;
  if (auto v = range_violation("velocity_east_m_s", velocity_east_m_s, kVelocity)) return v;
  return range_violation("velocity_down_m_s", velocity_down_m_s, kVelocity);
}

void InitialState::validate() const { throw_if_violated(violation()); }

EciState eci_state(const InitialState& s, const Planet& planet) {
  const PlanetConstants& c = planet.constants();
  const Geodetic g{s.geodetic_latitude_rad, s.longitude_rad, s.geodetic_altitude_m};
  const Eigen::Vector3d r = earth_fixed_from_geodetic(g, c.equatorial_radius_m, c.polar_radius_m);
  const NedFrame ned = ned_frame(s.geodetic_latitude_rad, s.longitude_rad);
  const Eigen::Vector3d v_rel =
      s.velocity_north_m_s * ned.north + s.velocity_east_m_s * ned.east + s.velocity_down_m_s * ned.down;
  return {r, v_rel + planet.angular_velocity().cross(r)};
}

}  // namespace theo
