#include "engine/flight/flight_dynamics.hpp"

#include <cmath>

#include "engine/core/angle_from_sine_cosine.hpp"
#include "engine/core/sine_cosine.hpp"
#include "engine/core/units.hpp"

namespace theo {

namespace {
/// sin|alpha| [-] above which the lift direction (the normal of v_air towards the body axis) and
/// the rate of |alpha| are defined.
constexpr double kMinimumAlphaSine = 1e-12;

/// |r|, the ellipsoid radius under r and the altitude above it [m]: the first links of every
/// point's chain of dependent operations.
struct RadialPosition {
  double radius_m, surface_radius_m, altitude_m;
};
EIGEN_STRONG_INLINE RadialPosition radial_position(const Planet& planet, const Eigen::Vector3d& r) {
  const double radius_m = r.norm();
  const double surface_radius_m = planet.surface_radius_m(r, radius_m);
  return {radius_m, surface_radius_m, radius_m - surface_radius_m};
}

/// The air data at an altitude for an air-relative velocity (speed 0 on the pad).
struct AirData {
  double speed_m_s;  ///< |v_air| [m/s]
  AtmosphereState air;
  double dynamic_pressure_pa, heating_w_m2;
};
EIGEN_STRONG_INLINE AirData air_data(const FlightConfig& c, double altitude_m, const Eigen::Vector3d& v_air,
                                     bool lifted_off, FlightCursors& cur) {
  const double speed_m_s = lifted_off ? v_air.norm() : 0.0;
  const AtmosphereState air = c.atmosphere.at(altitude_m, cur.atmosphere);
  const double dynamic_pressure_pa = 0.5 * air.density_kg_m3 * speed_m_s * speed_m_s;
  return {speed_m_s, air, dynamic_pressure_pa, c.shroud.heating_k_factor * dynamic_pressure_pa * speed_m_s};
}
}  // namespace

FlightDynamics::FlightDynamics(const FlightConfig& config)
    : c_(config), windy_(config.wind.blows()), omega_rad_s_(config.planet.rotation_rate_rad_s()) {
  const Vehicle& veh = c_.vehicle;
  if (veh.boosters) booster_curve_.emplace(*veh.boosters);
  if (veh.stage1) stage1_ = StageEngines(*veh.stage1);
  if (veh.stage2) stage2_ = StageEngines(*veh.stage2);
  core_area_m2_ = veh.core_reference_area_m2();
  booster_area_m2_ = veh.booster_reference_area_m2();
  cos_azimuth_ = std::cos(c_.site.azimuth_rad);
  sin_azimuth_ = std::sin(c_.site.azimuth_rad);
}

StageEngines::StageEngines(const CoreStage& stage) {
  clusters.push_back(stage.engines);
  for (const ThrottleEvent& e : stage.throttle_events) clusters.push_back(stage.engines_at(e.level));
  for (const LiquidCluster& c : clusters) mass_flows_kg_s.push_back(c.mass_flow_kg_s());
}

double pitch_angle_rad(const FlightPoint& p) {
  // atan2 of the vertical and horizontal components, not asin of the vertical one: asin's slope is
  // infinite at 90 deg, where the primary pitch event starts, so asin turned the last bit of
  // rounding of a unit vector into a 1e-8 rad pitch-angle jitter (0.4 m at burnout, which made
  // burnout converge non-monotonically at tight tolerances).
  const double vertical = p.body_axis.dot(p.up);
  return std::atan2(vertical, (p.body_axis - vertical * p.up).norm());
}

double axial_acceleration_g(const FlightPoint& p) {
  const double aerodynamic_n = (p.lift_n * p.lift_direction - p.drag_n * p.v_air_hat).dot(p.body_axis);
  return (p.thrust_n + aerodynamic_n) * p.inverse_mass_1_kg * (1.0 / units::kStandardGravity_m_s2);
}

double air_path_angle_rad(const FlightPoint& p) {
  const double vertical = p.v_air.dot(p.up);
  return std::atan2(vertical, (p.v_air - vertical * p.up).norm());
}

Eigen::Vector3d FlightDynamics::wind_m_s(const Eigen::Vector3d& r, double altitude_m, FlightCursors& cur) const {
  return wind_velocity_eci(r, c_.wind.at(altitude_m, cur.wind));
}

void FlightDynamics::evaluate_kinematics(double t, const FlightStateVector& y, const FlightMode& mode,
                                         FlightCursors& cur, FlightPoint& p) const {
  if (windy_) [[unlikely]] {
    kinematics<true>(t, y, mode, cur, p);
  } else {
    kinematics<false>(t, y, mode, cur, p);
  }
}

template <bool Windy>
void FlightDynamics::kinematics(double t, const FlightStateVector& y, const FlightMode& mode, FlightCursors& cur,
                                FlightPoint& p) const {
  // Computed in locals and stored to `p` as they are found, never read back from it: `p` might
  // alias `y` as far as the compiler knows, so values read back from `p` are not kept in
  // registers, and a 3-vector read back whole from its components' separate stores is not
  // forwarded from the store buffer (bench/README.md, round 6656a11).
  const Eigen::Vector3d r = y.segment<3>(idx::r), v = y.segment<3>(idx::v);
  const double mass_kg = y[idx::mass];
  const RadialPosition pos = radial_position(c_.planet, r);
  const double inverse_radius_1_m = 1.0 / pos.radius_m;
  const Eigen::Vector3d up = r * inverse_radius_1_m;
  Eigen::Vector3d v_air = relative_velocity(r, v, omega_rad_s_);  // v_rel,
  if constexpr (Windy) v_air -= wind_m_s(r, pos.altitude_m, cur);  // minus the wind
  const AirData flow = air_data(c_, pos.altitude_m, v_air, mode.lifted_off, cur);
  const double speed_m_s = flow.speed_m_s;  // |v_air|
  p.t_s = t;
  p.r = r;
  p.v = v;
  p.mass_kg = mass_kg;
  p.inverse_mass_1_kg = 1.0 / mass_kg;
  p.radius_m = pos.radius_m;
  p.inverse_radius_1_m = inverse_radius_1_m;
  p.up = up;
  p.surface_radius_m = pos.surface_radius_m;
  p.altitude_m = pos.altitude_m;
  p.v_air = v_air;
  p.airspeed_m_s = speed_m_s;
  p.air = flow.air;
  p.mach = flow.air.speed_of_sound_m_s > 0 ? speed_m_s / flow.air.speed_of_sound_m_s : 0.0;
  p.dynamic_pressure_pa = flow.dynamic_pressure_pa;
  p.heating_w_m2 = flow.heating_w_m2;

  // Attitude: body axis from the pitch law.
  const bool moving = speed_m_s > kMovingSpeed_m_s;
  const double inverse_speed_1_m_s = moving ? 1.0 / speed_m_s : 0.0;
  Eigen::Vector3d body_axis = up;  // vertical, and the gravity turn before moving
  Eigen::Vector3d v_air_hat = v_air * inverse_speed_1_m_s;
  double v_up_m_s = 0.0;            // v_air . up, while pitching
  double horizontal_speed_m_s = 0.0;  // |v_air - v_up up| when the pitch plane holds v_air, else 0
  double pitch_sin = 0.0, pitch_cos = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();  // the pitch angle's horizontal
  switch (mode.attitude) {
    case Attitude::Vertical:
      break;
    case Attitude::GravityTurn:
      if (moving) body_axis = v_air_hat;
      break;
    case Attitude::Guided:
      body_axis = mode.steering.command(t).normalized();
      break;
    case Attitude::Pitching: {
      const double turned_rad = mode.pitch_rate_rad_s * (t - mode.pitch_start_s);  // delta - delta_0
      v_up_m_s = v_air.dot(up);
      const Eigen::Vector3d v_h = v_air - v_up_m_s * up;
      const double v_hn = mode.pitch_in_launch_plane ? 0.0 : v_h.norm();
      if (mode.pitch_in_launch_plane || v_hn < kMovingSpeed_m_s) {  // no horizontal direction yet
        const LocalFrame f = local_frame(r);  // the launch azimuth's horizontal
        h = cos_azimuth_ * f.north + sin_azimuth_ * f.east;
      } else {
        h = v_h * (1.0 / v_hn);
        horizontal_speed_m_s = v_hn;
      }
      const SineCosine sc = sine_cosine_of_sum(mode.pitch_start_rad, mode.pitch_start_sc, turned_rad);
      pitch_sin = sc.sin;
      pitch_cos = sc.cos;
      body_axis = sc.cos * h + sc.sin * up;
      p.pitch_horizontal = h;
      p.pitch_sin = pitch_sin;
      p.pitch_cos = pitch_cos;
      p.pitch_horizontal_speed_m_s = horizontal_speed_m_s;
      break;
    }
  }
  if (!moving) v_air_hat = body_axis;
  p.body_axis = body_axis;
  p.v_air_hat = v_air_hat;

  // Angle of attack: total angle between body axis and relative velocity, signed by which of the
  // two is higher above the horizon (the thesis's alpha = delta - gamma within the pitch plane).
  // In the gravity turn the body axis is the velocity direction itself: alpha is exactly zero.
  Eigen::Vector3d lift_direction = Eigen::Vector3d::Zero();
  if (mode.attitude == Attitude::GravityTurn || !moving) {
    p.alpha_rad = 0.0;
    p.alpha_sine = 0.0;
  } else if (horizontal_speed_m_s > 0.0) {
    // Pitching in v_air's own vertical plane: v_air = v_up up + |v_h| h and b = cos(delta) h +
    // sin(delta) up, so V sin(alpha) = sin(delta) |v_h| - cos(delta) v_up and V cos(alpha) =
    // cos(delta) |v_h| + sin(delta) v_up, and the lift normal is (|v_h| up - v_up h) / V: the same
    // angle as the general form below without its square root and dot products, which lie on
    // the chain of dependent operations into the lift.
    const double sine_speed = pitch_sin * horizontal_speed_m_s - pitch_cos * v_up_m_s;    // V sin(alpha)
    const double cosine_speed = pitch_cos * horizontal_speed_m_s + pitch_sin * v_up_m_s;  // V cos(alpha)
    const double alpha_sine = std::abs(sine_speed) * inverse_speed_1_m_s;
    const double angle = angle_from_sine_cosine(std::abs(sine_speed), cosine_speed);
    p.alpha_sine = alpha_sine;
    p.alpha_rad = sine_speed >= 0.0 ? angle : -angle;
    if (alpha_sine > kMinimumAlphaSine) {
      lift_direction = (horizontal_speed_m_s * up - v_up_m_s * h) * inverse_speed_1_m_s;
    }
  } else {
    const double cos_a = body_axis.dot(v_air_hat);
    const Eigen::Vector3d normal = body_axis - cos_a * v_air_hat;  // length sin|alpha|
    const double alpha_sine = normal.norm();
    const bool body_above = body_axis.dot(up) >= v_air_hat.dot(up);
    const double angle = angle_from_sine_cosine(alpha_sine, cos_a);
    p.alpha_sine = alpha_sine;
    p.alpha_rad = body_above ? angle : -angle;
    // Positive lift is toward increasing flight-path angle: toward the body axis when it is above.
    if (alpha_sine > kMinimumAlphaSine) lift_direction = normal * ((body_above ? 1.0 : -1.0) / alpha_sine);
  }
  p.lift_direction = lift_direction;
}

void FlightDynamics::evaluate(double t, const FlightStateVector& y, const FlightMode& mode,
                              FlightCursors& cur, FlightPoint& p, const BoosterStepCurve* step_boosters) const {
  evaluate_kinematics(t, y, mode, cur, p);

  // Propulsion.
  double thrust = 0, flow = 0;
  if (mode.boosters_attached) {
    const BoosterOutput b = step_boosters ? step_boosters->at(t, p.air.pressure_pa)
                                          : booster_curve_->at(t, p.air.pressure_pa, cur.booster);
    thrust += b.thrust_n;
    flow += b.mass_flow_kg_s;
  }
  if (mode.stage1_burning) {
    thrust += stage1_.clusters[std::size_t(mode.stage1_throttle)].thrust_n(p.air.pressure_pa);
    flow += stage1_.mass_flows_kg_s[std::size_t(mode.stage1_throttle)];
  }
  if (mode.stage2_burning) {
    thrust += stage2_.clusters[std::size_t(mode.stage2_throttle)].thrust_n(p.air.pressure_pa);
    flow += stage2_.mass_flows_kg_s[std::size_t(mode.stage2_throttle)];
  }
  p.thrust_n = thrust;
  p.mass_flow_kg_s = flow;

  // Aerodynamics.
  p.reference_area_m2 = core_area_m2_ + (mode.boosters_attached ? booster_area_m2_ : 0.0);
  const double qa = p.dynamic_pressure_pa * p.reference_area_m2;
  p.drag_coefficient = c_.aerodynamics.drag_coefficient(p.mach, p.alpha_rad, cur.aero);
  p.drag_n = p.drag_coefficient * qa;
  Eigen::Vector3d aero = -p.drag_n * p.v_air_hat;
  if (c_.aerodynamics.lift_model() != LiftModelKind::None && p.alpha_sine > kMinimumAlphaSine) {
    p.lift_coefficient = c_.aerodynamics.lift_coefficient(p.mach, p.alpha_rad, cur.aero);
    p.lift_n = p.lift_coefficient * qa;
    aero += p.lift_n * p.lift_direction;  // positive CL lifts toward increasing flight-path angle
  } else {
    p.lift_coefficient = 0.0;
    p.lift_n = 0.0;
  }

  p.gravity = c_.planet.gravity(p.r, p.inverse_radius_1_m);
  if (mode.lifted_off) {
    p.acceleration = p.gravity + (thrust * p.body_axis + aero) * p.inverse_mass_1_kg;
  } else {
    // On the pad: carried round by the Earth (v = omega x r), the pad reacting the rest.
    p.acceleration = centripetal_acceleration(p.r, omega_rad_s_);
  }
}

namespace {

/// d/dt of the unit vector w/|w| given dw/dt: the part of w' normal to it, over |w|.
EIGEN_STRONG_INLINE Eigen::Vector3d unit_vector_rate(const Eigen::Vector3d& unit, double norm,
                                                     const Eigen::Vector3d& w_rate) {
  return (w_rate - w_rate.dot(unit) * unit) * (1.0 / norm);
}

/// The local horizontal axes at unit radial `up` and their rates as up turns at `up_rate` [1/s]:
/// east = (z x up)/|z x up|, north = up x east (local_frame's axes); over a pole east is fixed
/// along +y and both rates are zero (local_frame's convention).
struct HorizontalAxes {
  Eigen::Vector3d east, north, east_rate, north_rate;
};
EIGEN_STRONG_INLINE HorizontalAxes horizontal_axes(const Eigen::Vector3d& up, const Eigen::Vector3d& up_rate) {
  const Eigen::Vector3d e{-up.y(), up.x(), 0.0};
  const double en = e.norm();
  if (!(en > kPoleEastNorm)) {
    const Eigen::Vector3d east{0.0, 1.0, 0.0};
    return {east, up.cross(east), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  }
  const Eigen::Vector3d east = e * (1.0 / en);
  const Eigen::Vector3d east_rate = unit_vector_rate(east, en, {-up_rate.y(), up_rate.x(), 0.0});
  return {east, up.cross(east), east_rate, up_rate.cross(east) + up.cross(east_rate)};
}

}  // namespace

Eigen::Vector3d FlightDynamics::wind_rate_m_s2(const FlightPoint& p, double altitude_rate_m_s,
                                               FlightCursors& cur) const {
  // W = w_e(h) east + w_n(h) north: W' = (w_e' h') east + (w_n' h') north + w_e east' + w_n north'.
  const WindSample w = c_.wind.at(p.altitude_m, cur.wind);
  const HorizontalAxes axes = horizontal_axes(p.up, unit_vector_rate(p.up, p.radius_m, p.v));
  return (w.east_slope_1_s * altitude_rate_m_s) * axes.east + (w.north_slope_1_s * altitude_rate_m_s) * axes.north +
         w.east_m_s * axes.east_rate + w.north_m_s * axes.north_rate;
}

double FlightDynamics::altitude_m(const FlightStateVector& y) const {
  return radial_position(c_.planet, y.segment<3>(idx::r)).altitude_m;
}

double FlightDynamics::heating_w_m2(const FlightStateVector& y, const FlightMode& mode, FlightCursors& cur) const {
  const Eigen::Vector3d r = y.segment<3>(idx::r);
  const double altitude_m = radial_position(c_.planet, r).altitude_m;
  Eigen::Vector3d v_air = relative_velocity(r, y.segment<3>(idx::v), omega_rad_s_);
  if (windy_) [[unlikely]] v_air -= wind_m_s(r, altitude_m, cur);
  return air_data(c_, altitude_m, v_air, mode.lifted_off, cur).heating_w_m2;
}

double FlightDynamics::altitude_rate_m_s(const FlightPoint& p) const {
  const double radial_speed_m_s = p.up.dot(p.v);
  const double sin_lat = p.up.z();
  const double sin_lat_rate_1_s = (p.v.z() - sin_lat * radial_speed_m_s) / p.radius_m;
  return radial_speed_m_s - c_.planet.surface_radius_slope_m(sin_lat, p.surface_radius_m) * sin_lat_rate_1_s;
}

double FlightDynamics::mach_rate_1_s(const FlightPoint& p, FlightCursors& cur) const {
  const double sound_m_s = p.air.speed_of_sound_m_s;
  const double altitude_rate = altitude_rate_m_s(p);
  const double sound_rate_m_s2 = c_.atmosphere.sound_speed_gradient_1_s(p.altitude_m, cur.atmosphere) * altitude_rate;
  return (air_acceleration_m_s2(p, altitude_rate, cur).dot(p.v_air_hat) - p.mach * sound_rate_m_s2) / sound_m_s;
}

KinematicRates FlightDynamics::kinematic_rates(const FlightPoint& p, const FlightMode& mode,
                                               FlightCursors& cur) const {
  KinematicRates out;
  const double r_norm = p.radius_m;
  const double altitude_rate = altitude_rate_m_s(p);
  const double density_rate = c_.atmosphere.density_gradient_kg_m4(p.altitude_m, cur.atmosphere) * altitude_rate;

  const Eigen::Vector3d a_air = air_acceleration_m_s2(p, altitude_rate, cur);
  const double speed = p.airspeed_m_s;
  out.airspeed_m_s2 = a_air.dot(p.v_air_hat);
  out.dynamic_pressure_pa_s =
      0.5 * density_rate * speed * speed + p.air.density_kg_m3 * speed * out.airspeed_m_s2;
  out.heating_w_m2_s = c_.shroud.heating_k_factor * (out.dynamic_pressure_pa_s * speed +
                                              p.dynamic_pressure_pa * out.airspeed_m_s2);

  // |alpha| = angle between the body axis b and v_hat: cos|alpha| = b . v_hat, so
  // d|alpha|/dt = -(b' . v_hat + b . v_hat') / sin|alpha|.
  const bool moving = speed > kMovingSpeed_m_s;
  if (mode.attitude == Attitude::GravityTurn || !moving) return out;
  const Eigen::Vector3d up_rate = unit_vector_rate(p.up, r_norm, p.v);
  Eigen::Vector3d body_rate = up_rate;  // vertical: b = up
  if (mode.attitude == Attitude::Pitching) {
    const Eigen::Vector3d& h = p.pitch_horizontal;
    Eigen::Vector3d h_rate;
    if (p.pitch_horizontal_speed_m_s > 0.0) {
      // h = v_h / |v_h| with v_h = v_air - (v_air . up) up.
      const double v_up = p.v_air.dot(p.up);
      const Eigen::Vector3d v_h_rate =
          a_air - (a_air.dot(p.up) + p.v_air.dot(up_rate)) * p.up - v_up * up_rate;
      h_rate = unit_vector_rate(h, p.pitch_horizontal_speed_m_s, v_h_rate);
    } else {
      // h = cos(az) north + sin(az) east.
      const HorizontalAxes axes = horizontal_axes(p.up, up_rate);
      h_rate = cos_azimuth_ * axes.north_rate + sin_azimuth_ * axes.east_rate;
    }
    // b = cos(delta) h + sin(delta) up, delta' = the pitch rate.
    body_rate = mode.pitch_rate_rad_s * (p.pitch_cos * p.up - p.pitch_sin * h) + p.pitch_cos * h_rate +
                p.pitch_sin * up_rate;
  } else if (mode.attitude == Attitude::Guided) {
    // b = u / |u| with u = lambda + lambda_dot (t - t_lambda), u' = lambda_dot.
    body_rate = unit_vector_rate(p.body_axis, mode.steering.command(p.t_s).norm(), mode.steering.lambda_rate_1_s);
  }
  const Eigen::Vector3d v_hat_rate = (a_air - out.airspeed_m_s2 * p.v_air_hat) * (1.0 / speed);
  if (p.alpha_sine > kMinimumAlphaSine) {
    out.abs_alpha_rad_s = -(body_rate.dot(p.v_air_hat) + p.body_axis.dot(v_hat_rate)) / p.alpha_sine;
  }
  return out;
}

void FlightDynamics::derivative(const FlightPoint& p, const FlightMode& mode,
                                FlightStateVector& dydt) const {
  dydt.segment<3>(idx::r) = p.v;
  dydt.segment<3>(idx::v) = p.acceleration;
  dydt[idx::mass] = -p.mass_flow_kg_s;
  if (!mode.lifted_off) {
    dydt.tail<5>().setZero();
    return;
  }
  const double inv_m = p.inverse_mass_1_kg;
  const double t_over_m = p.thrust_n * inv_m;
  dydt[idx::dv_prop] = t_over_m;
  dydt[idx::dv_steer] = t_over_m * (1.0 - p.body_axis.dot(p.v_air_hat));
  dydt[idx::dv_drag] = p.drag_n * inv_m;
  dydt[idx::dv_gravity] = -p.gravity.dot(p.v_air_hat);
  dydt[idx::dv_centrifugal] = -centripetal_acceleration(p.r, omega_rad_s_).dot(p.v_air_hat);
}

double FlightDynamics::pad_weight_minus_thrust_n(const FlightPoint& p) const {
  const Eigen::Vector3d pad_accel = centripetal_acceleration(p.r, omega_rad_s_);
  const double apparent_weight = p.mass_kg * (pad_accel - p.gravity).dot(p.up);
  return apparent_weight - p.thrust_n;
}

}  // namespace theo
