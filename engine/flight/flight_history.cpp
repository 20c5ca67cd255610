#include "engine/flight/flight_history.hpp"

#include <array>
#include <cmath>

#include "engine/models/geodetic.hpp"
#include "engine/models/local_frame.hpp"
#include "engine/core/units.hpp"

namespace theo {

std::optional<FieldViolation> OutputOptions::violation(double max_flight_time_s) const {
  if (!(history_interval_s >= kMinHistoryInterval_s && max_flight_time_s / history_interval_s <= kMaxHistorySamples)) {
    return FieldViolation{"history_interval_s", history_interval_s,
                          ">= 1e-3 s and >= integrator.max_flight_time_s / 1e7"};
  }
  return std::nullopt;
}

FlightSample make_sample(const FlightPoint& p, const FlightStateVector& y, const FlightMode& mode,
                         const Planet& planet, const Eigen::Vector3d& start_m, int events) {
  FlightSample s{};
  const double earth_rotation_angle_rad = planet.rotation_rate_rad_s() * p.t_s;
  s.time_s = p.t_s;
  s.altitude_m = p.altitude_m;
  s.latitude_rad = std::asin(std::clamp(p.r.z() / p.r.norm(), -1.0, 1.0));
  s.longitude_rad = std::remainder(std::atan2(p.r.y(), p.r.x()) - earth_rotation_angle_rad,
                                   2.0 * units::kPi);
  const Eigen::Vector3d r_fixed = earth_fixed_from_eci(p.r, earth_rotation_angle_rad);
  const Geodetic geo = planet.geodetic(r_fixed);
  s.geodetic_altitude_m = geo.altitude_m;
  s.geodetic_latitude_rad = geo.latitude_rad;
  s.earth_fixed_x_m = r_fixed.x();
  s.earth_fixed_y_m = r_fixed.y();
  s.earth_fixed_z_m = r_fixed.z();
  const double start_radius_m = start_m.norm();
  const double ground_angle_rad = std::atan2(r_fixed.cross(start_m).norm(), r_fixed.dot(start_m));
  s.downrange_m = ground_angle_rad * planet.surface_radius_m(start_m, start_radius_m);
  s.events = events;
  const NedFrame ned = ned_frame(geo.latitude_rad, geo.longitude_rad);
  const Eigen::Vector3d v_rel = earth_relative_velocity(p, planet.rotation_rate_rad_s());
  const Eigen::Vector3d v_rel_fixed = earth_fixed_from_eci(v_rel, earth_rotation_angle_rad);
  s.velocity_north_m_s = v_rel_fixed.dot(ned.north);
  s.velocity_east_m_s = v_rel_fixed.dot(ned.east);
  s.velocity_down_m_s = v_rel_fixed.dot(ned.down);
  const LocalFrame frame = local_frame(p.r);
  const VelocityAngles rel = velocity_angles(frame, v_rel);
  const VelocityAngles in = velocity_angles(frame, p.v);
  s.relative_speed_m_s = mode.lifted_off ? v_rel.norm() : 0.0;  // Earth-relative (airspeed: with wind, differs)
  s.inertial_speed_m_s = p.v.norm();
  s.relative_fpa_rad = mode.lifted_off ? rel.flight_path_angle_rad : 0.5 * units::kPi;
  s.inertial_fpa_rad = in.flight_path_angle_rad;
  s.relative_azimuth_rad = rel.azimuth_rad;
  s.mass_kg = p.mass_kg;
  s.thrust_n = p.thrust_n;
  s.mass_flow_kg_s = p.mass_flow_kg_s;
  s.pitch_rad = pitch_angle_rad(p);
  s.alpha_rad = p.alpha_rad;
  s.dynamic_pressure_pa = p.dynamic_pressure_pa;
  s.q_alpha_pa_rad = p.dynamic_pressure_pa * std::abs(p.alpha_rad);
  s.heating_w_m2 = p.heating_w_m2;
  s.mach = p.mach;
  s.drag_coefficient = p.drag_coefficient;
  s.lift_coefficient = p.lift_coefficient;
  s.drag_n = p.drag_n;
  s.lift_n = p.lift_n;
  s.reference_area_m2 = p.reference_area_m2;
  s.sensed_acceleration_m_s2 = (p.acceleration - p.gravity).norm();
  s.axial_acceleration_g = axial_acceleration_g(p);
  s.density_kg_m3 = p.air.density_kg_m3;
  s.pressure_pa = p.air.pressure_pa;
  s.temperature_k = p.air.temperature_k;
  s.dv_propellant_m_s = y[idx::dv_prop];
  s.dv_steering_m_s = y[idx::dv_steer];
  s.dv_drag_m_s = y[idx::dv_drag];
  s.dv_gravity_m_s = y[idx::dv_gravity];
  s.x_m = p.r.x();
  s.y_m = p.r.y();
  s.z_m = p.r.z();
  s.vx_m_s = p.v.x();
  s.vy_m_s = p.v.y();
  s.vz_m_s = p.v.z();
  s.phase = !mode.lifted_off ? 0.0
            : mode.attitude == Attitude::Vertical ? 1.0
            : mode.realigning                      ? 4.0
            : mode.attitude == Attitude::Pitching ? 2.0
            : mode.attitude == Attitude::Guided   ? 5.0
                                                  : 3.0;
  return s;
}

std::span<const HistoryColumn> history_columns() {
  using S = FlightSample;
  static const std::array<HistoryColumn, 49> columns{{
      {"time_s", "s", "mission time since ignition", &S::time_s},
      {"altitude_m", "m", "altitude above the ellipsoid (radial, thesis Eq. 2.3)", &S::altitude_m},
      {"latitude_rad", "rad", "geocentric latitude", &S::latitude_rad},
      {"longitude_rad", "rad", "Earth-fixed longitude, east positive", &S::longitude_rad},
      {"geodetic_altitude_m", "m", "altitude above the ellipsoid along its normal (as other tools report it)",
       &S::geodetic_altitude_m},
      {"geodetic_latitude_rad", "rad", "geodetic latitude (ellipsoid normal)", &S::geodetic_latitude_rad},
      {"relative_speed_m_s", "m/s", "Earth-relative speed V", &S::relative_speed_m_s},
      {"inertial_speed_m_s", "m/s", "inertial speed", &S::inertial_speed_m_s},
      {"relative_fpa_rad", "rad", "Earth-relative flight-path angle gamma", &S::relative_fpa_rad},
      {"inertial_fpa_rad", "rad", "inertial flight-path angle", &S::inertial_fpa_rad},
      {"relative_azimuth_rad", "rad", "velocity azimuth (compass heading of V)", &S::relative_azimuth_rad},
      {"mass_kg", "kg", "vehicle mass", &S::mass_kg},
      {"thrust_n", "N", "total thrust (ambient-pressure corrected)", &S::thrust_n},
      {"mass_flow_kg_s", "kg/s", "total propellant mass flow", &S::mass_flow_kg_s},
      {"pitch_rad", "rad", "pitch angle delta: body axis above the local horizontal", &S::pitch_rad},
      {"alpha_rad", "rad", "angle of attack alpha = delta - gamma", &S::alpha_rad},
      {"dynamic_pressure_pa", "Pa", "dynamic pressure q = rho V^2 / 2", &S::dynamic_pressure_pa},
      {"q_alpha_pa_rad", "Pa rad", "q * |alpha|", &S::q_alpha_pa_rad},
      {"heating_w_m2", "W/m^2", "heating rate k q V (thesis Eq. 3.5)", &S::heating_w_m2},
      {"mach", "1", "Mach number", &S::mach},
      {"drag_coefficient", "1", "drag coefficient", &S::drag_coefficient},
      {"lift_coefficient", "1", "lift coefficient", &S::lift_coefficient},
      {"drag_n", "N", "drag force", &S::drag_n},
      {"lift_n", "N", "lift force (signed)", &S::lift_n},
      {"reference_area_m2", "m^2", "aerodynamic reference area", &S::reference_area_m2},
      {"sensed_acceleration_m_s2", "m/s^2", "non-gravitational acceleration magnitude", &S::sensed_acceleration_m_s2},
      {"axial_acceleration_g", "g0",
       "axial load factor: thrust, drag and lift along the body axis over m g0 (g0 = 9.80665 m/s^2; on the pad thrust only)",
       &S::axial_acceleration_g},
      {"density_kg_m3", "kg/m^3", "air density", &S::density_kg_m3},
      {"pressure_pa", "Pa", "ambient pressure", &S::pressure_pa},
      {"temperature_k", "K", "air temperature", &S::temperature_k},
      {"dv_propellant_m_s", "m/s", "integral of T/m since lift-off", &S::dv_propellant_m_s},
      {"dv_steering_m_s", "m/s", "steering loss so far", &S::dv_steering_m_s},
      {"dv_drag_m_s", "m/s", "drag loss so far", &S::dv_drag_m_s},
      {"dv_gravity_m_s", "m/s", "gravity loss so far", &S::dv_gravity_m_s},
      {"x_m", "m", "ECI position x (Greenwich at ignition)", &S::x_m},
      {"y_m", "m", "ECI position y", &S::y_m},
      {"z_m", "m", "ECI position z (spin axis)", &S::z_m},
      {"vx_m_s", "m/s", "ECI velocity x", &S::vx_m_s},
      {"vy_m_s", "m/s", "ECI velocity y", &S::vy_m_s},
      {"vz_m_s", "m/s", "ECI velocity z", &S::vz_m_s},
      {"earth_fixed_x_m", "m", "Earth-fixed position x (Greenwich meridian)", &S::earth_fixed_x_m},
      {"earth_fixed_y_m", "m", "Earth-fixed position y (90 deg east)", &S::earth_fixed_y_m},
      {"earth_fixed_z_m", "m", "Earth-fixed position z (spin axis)", &S::earth_fixed_z_m},
      {"velocity_north_m_s", "m/s", "Earth-relative velocity, geodetic north", &S::velocity_north_m_s},
      {"velocity_east_m_s", "m/s", "Earth-relative velocity, east", &S::velocity_east_m_s},
      {"velocity_down_m_s", "m/s", "Earth-relative velocity, down along the ellipsoid normal", &S::velocity_down_m_s},
      {"phase", "1", "0 pad, 1 vertical rise, 2 pitch event, 3 gravity turn, 4 realigning with the velocity at the realignment rate, 5 closed-loop guidance", &S::phase},
      {"downrange_m", "m",
       "great-circle distance over the ground from the start point (Earth-fixed angle times the ellipsoid radius under the start)",
       &S::downrange_m},
      {"events", "1",
       "bits of the events this row follows: 1 lift-off, 2 pitch event start, 4 pitch event end, 8 realigned, "
       "16 throttle change, 32 booster separation, 64 stage separation, 128 stage 2 ignition, 256 shroud jettison, "
       "512 guidance engaged, 1024 guidance cutoff on target",
       &S::events},
  }};
  return columns;
}

}  // namespace theo
