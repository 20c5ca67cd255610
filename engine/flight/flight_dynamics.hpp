#pragma once
/// The 3-DOF point-mass dynamics in the ECI frame: position, velocity, mass, plus five budget
/// quadratures. `FlightDynamics` is const and shared; `FlightMode` (discrete phase) and
/// `FlightCursors` (table hints) belong to one flight.
///
/// Thrust acts along the body axis at pitch angle delta above the local horizontal, in the
/// vertical plane of the Earth-relative velocity (of the launch azimuth during the vertical rise
/// and the primary pitch event, when that velocity is still vertical). Lift acts normal to the
/// relative velocity in the plane it shares with the body axis; drag against it. No spherical
/// equations of motion are integrated, so there is no gamma = 90 deg or V = 0 singularity (the
/// thesis's §2.4.11 work-arounds are not needed): the thesis's V, gamma, azimuth are derived.
///
/// Wind (FlightConfig::wind): the air moves at W relative to the Earth, so the aerodynamics see
/// the air-relative velocity v_air = v_rel - W: drag, lift, q, Mach, heating and alpha are of
/// v_air, and so is the attitude: the gravity turn flies the body along v_air (alpha = 0 to the
/// air, a zero-lift turn, which is what a gravity turn is for: no lift and no side load), and a
/// pitch event turns the body in v_air's vertical plane (so that its end meets the gravity turn's
/// axis without a jump out of plane). The reported flight-path angle, azimuth and relative speed
/// stay Earth-relative (v_rel): they are the trajectory's, the target's quantities. Without wind
/// v_air is v_rel itself (the same doubles, no extra operation).
#include <Eigen/Core>

#include "engine/core/sine_cosine.hpp"
#include "engine/models/aerodynamics.hpp"
#include "engine/models/atmosphere_state.hpp"
#include "engine/flight/flight_config.hpp"
#include "engine/guidance/upfg.hpp"
#include "engine/models/local_frame.hpp"
#include "engine/integrators/ode.hpp"
#include "engine/models/propulsion.hpp"
#include "engine/models/wind_profile.hpp"

#include <optional>
#include <vector>

namespace theo {

/// State layout: r (0-2) [m], v (3-5) [m/s] in ECI, mass (6) [kg], then budget integrals [m/s]:
/// propellant dV, steering loss, drag loss, gravity loss, centrifugal gain along v_air (the
/// air-relative velocity, v_rel without wind: with wind they do not add up to |v_rel|'s change).
inline constexpr int kStateSize = 12;
using FlightStateVector = ode::Vec<kStateSize>;
namespace idx {
inline constexpr int r = 0, v = 3, mass = 6, dv_prop = 7, dv_steer = 8, dv_drag = 9,
                     dv_gravity = 10, dv_centrifugal = 11;
/// r, v and mass: what the right-hand side reads and the error control weighs; the budget
/// integrals after them are quadratures (ode::ErrorControl).
inline constexpr int fed_back = 7;
}

/// Vertical rise, a pitch event (or a realignment), the gravity turn (alpha = 0), or closed-loop
/// guidance's thrust direction (FlightMode::steering).
enum class Attitude : std::int8_t { Vertical, Pitching, GravityTurn, Guided };

/// Earth-relative speed [m/s] above which the vehicle counts as moving (v_rel has a direction);
/// the same for v_rel's horizontal part (the pitch plane follows it).
inline constexpr double kMovingSpeed_m_s = 1e-9;

/// The discrete phase of one flight, changed only at located events.
struct FlightMode {
  bool lifted_off = false;
  bool boosters_attached = false;
  bool stage1_burning = false;
  bool stage2_burning = false;
  /// The throttle each core stage runs at: 0 its own, k + 1 its throttle_events[k] (StageEngines).
  int stage1_throttle = 0, stage2_throttle = 0;
  bool shroud_attached = true;
  Attitude attitude = Attitude::Vertical;
  bool pitch_in_launch_plane = true;  ///< pitch plane from launch azimuth (until primary ends)
  double pitch_start_s = 0.0;         ///< current pitch event start [s]
  double pitch_start_rad = 0.0;       ///< delta at the event start [rad]
  SineCosine pitch_start_sc{0.0, 1.0};  ///< sin, cos of pitch_start_rad [-] (the pitch law adds to it)
  double pitch_rate_rad_s = 0.0;      ///< current pitch rate [rad/s]
  /// Pitching toward the relative velocity at the realignment rate after a pitch event's end
  /// (PitchProgram::realignment_rate_rad_s), until alpha is 0.
  bool realigning = false;
  /// The thrust direction while Guided: unit(steering.command(t)), in inertial axes (the law's
  /// solution of the last guidance cycle).
  UpfgSteering steering;

  /// Enters a pitch event at t [s] from pitch angle delta [rad] at `rate` [rad/s] (sets the four
  /// pitch fields together, so the angle and its sine and cosine cannot disagree).
  void start_pitch(double t_s, double delta_rad, double rate_rad_s) {
    attitude = Attitude::Pitching;
    pitch_start_s = t_s;
    pitch_start_rad = delta_rad;
    pitch_start_sc = sine_cosine(delta_rad);
    pitch_rate_rad_s = rate_rad_s;
    realigning = false;
  }
};

struct FlightCursors {
  std::size_t atmosphere = 0, booster = 0, wind = 0;
  AeroCursor aero;
};

/// Every quantity at one instant; shared by the right-hand side, witnesses, extremes and history.
/// Zero-initialised: a flight's state holds points and is copied whole (SharedRise).
struct FlightPoint {
  double t_s = 0;
  Eigen::Vector3d r = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();  ///< ECI [m], [m/s]
  double mass_kg = 0;
  double inverse_mass_1_kg = 0;  ///< 1 / mass [1/kg] (the acceleration and the velocity budget's rates)
  double radius_m = 0;           ///< |r| [m]
  double inverse_radius_1_m = 0; ///< 1 / |r| [1/m] (the unit radial and gravity both need it)
  Eigen::Vector3d up = Eigen::Vector3d::Zero();  ///< local vertical (geocentric radial) unit vector
  double surface_radius_m = 0;   ///< ellipsoid radius under the vehicle (thesis Eq. 2.3) [m]
  double altitude_m = 0;         ///< radius_m - surface_radius_m [m]
  /// Air-relative velocity v_rel - W, ECI axes [m/s] (the Earth-relative v_rel without wind;
  /// v_rel itself, which only reports read, is earth_relative_velocity(p, omega)).
  Eigen::Vector3d v_air = Eigen::Vector3d::Zero();
  double airspeed_m_s = 0;   ///< |v_air| [m/s] (0 on the pad): what q, Mach and heating are of
  Eigen::Vector3d v_air_hat = Eigen::Vector3d::Zero();  ///< unit v_air (the body axis when v_air = 0) [-]
  AtmosphereState air;
  double mach = 0;
  double dynamic_pressure_pa = 0;
  double heating_w_m2 = 0;       ///< k * q * V (thesis Eq. 3.5 in consistent units)
  double thrust_n = 0;
  double mass_flow_kg_s = 0;
  Eigen::Vector3d body_axis = Eigen::Vector3d::Zero();  ///< unit thrust direction [-]
  /// While pitching: the unit horizontal the pitch angle is measured from (launch azimuth or
  /// the relative velocity's horizontal part) and sin, cos of the pitch angle delta [-].
  Eigen::Vector3d pitch_horizontal = Eigen::Vector3d::Zero();
  double pitch_sin = 0, pitch_cos = 0;
  /// |horizontal part of v_rel| [m/s] when pitch_horizontal is its direction, else 0 (launch azimuth).
  double pitch_horizontal_speed_m_s = 0;
  double alpha_rad = 0;          ///< signed angle of attack (body axis above velocity: > 0)
  double alpha_sine = 0;         ///< sin|alpha| [-] (0 where alpha is 0 by construction)
  /// Unit normal of v_rel in the plane of v_rel and the body axis, on the side of increasing
  /// flight-path angle: the direction of positive lift [-] (zero where alpha_sine is not above
  /// the threshold at which the plane is defined).
  Eigen::Vector3d lift_direction = Eigen::Vector3d::Zero();
  double reference_area_m2 = 0;
  double drag_coefficient = 0, lift_coefficient = 0;
  double drag_n = 0, lift_n = 0;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< gravitational acceleration [m/s^2]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< total inertial acceleration [m/s^2]
};

/// Time derivatives of the limit quantities at one point as the state moves with dy/dt (the
/// extremum tracker's Hermite needs them at each step end, one-sided from inside the step).
struct KinematicRates {
  double dynamic_pressure_pa_s = 0;  ///< dq/dt [Pa/s]
  double airspeed_m_s2 = 0;          ///< d|v_air|/dt [m/s^2]
  double abs_alpha_rad_s = 0;        ///< d|alpha|/dt [rad/s] (0 where alpha is 0 by construction)
  double heating_w_m2_s = 0;         ///< d(k q V)/dt [W/m^2/s]
};

/// The Earth-relative velocity v_rel = v - omega x r at `p`, ECI axes [m/s] (planet spin omega
/// [rad/s]): what the trajectory's reported speed, flight-path angle and azimuth are of.
inline Eigen::Vector3d earth_relative_velocity(const FlightPoint& p, double omega_rad_s) {
  return relative_velocity(p.r, p.v, omega_rad_s);
}

/// Pitch angle delta [rad]: body-axis elevation above the local horizontal.
double pitch_angle_rad(const FlightPoint& p);
/// Air-relative flight-path angle [rad]: v_air's elevation above the local horizontal (as
/// pitch_angle_rad measures the body axis', so delta minus it is alpha in v_air's vertical plane,
/// the plane a pitch event leaves the body in). Without wind the relative flight-path angle gamma.
double air_path_angle_rad(const FlightPoint& p);

/// Axial load factor [-, in g0 = units::kStandardGravity_m_s2] at a point filled by `evaluate`:
/// (thrust + aerodynamic force . body axis) / (m g0), the sensed (non-gravitational) acceleration
/// along the body axis in flight (on the pad: thrust only, the pad's reaction not counted).
double axial_acceleration_g(const FlightPoint& p);

/// A liquid core stage's engines at each throttle it runs at: [0] at the stage's own throttle,
/// [k + 1] at its throttle_events[k]'s level, with their mass flows [kg/s].
struct StageEngines {
  std::vector<LiquidCluster> clusters;
  std::vector<double> mass_flows_kg_s;
  explicit StageEngines(const CoreStage& stage);
  StageEngines() = default;
};

class FlightDynamics {
 public:
  /// Precomputes the flight's constants (mass flows, areas, the booster curve's segment lines).
  explicit FlightDynamics(const FlightConfig& config);

  /// All quantities at (t, y) in `mode`, written into `p` (no allocation, no copy). With
  /// `step_boosters`, the boosters' thrust and mass flow come from it (an integration step's
  /// projection of their curves, BoosterStepCurve) instead of the curves.
  void evaluate(double t, const FlightStateVector& y, const FlightMode& mode, FlightCursors& cursors,
                FlightPoint& p, const BoosterStepCurve* step_boosters = nullptr) const;
  /// The part of `evaluate` that needs no forces: position, altitude, air data, q, heating,
  /// attitude and alpha (thrust, aerodynamic coefficients, forces, gravity and acceleration are
  /// left as they were). What the limit quantities need, at about half the cost.
  void evaluate_kinematics(double t, const FlightStateVector& y, const FlightMode& mode, FlightCursors& cursors,
                           FlightPoint& p) const;
  /// Rates of q, |v_air|, |alpha| and heating at `p`, a point filled by `evaluate` (its velocity
  /// and acceleration are dr/dt and dv/dt), in closed form: the chain rule through altitude
  /// (with the ellipsoid radius's change), the atmosphere's density gradient, v_air' = a - omega x v
  /// - W' (air_acceleration_m_s2) and the pitch law's body-axis rate. A fraction of the
  /// `evaluate_kinematics` that a difference of the whole point would cost.
  KinematicRates kinematic_rates(const FlightPoint& p, const FlightMode& mode, FlightCursors& cursors) const;
  /// dM/dt at `p` (filled by `evaluate`) [1/s]: (d|v_air|/dt - M dc/dt) / c, the speed of sound's
  /// change dc/dt from the atmosphere's gradient and the altitude rate.
  double mach_rate_1_s(const FlightPoint& p, FlightCursors& cursors) const;
  /// dy/dt at (t, y) in `mode`.
  void derivative(const FlightPoint& p, const FlightMode& mode, FlightStateVector& dydt) const;
  const FlightConfig& config() const { return c_; }
  /// Core stage `stage`'s (1 or 2) engines at each of its throttles.
  const StageEngines& stage_engines(int stage) const { return stage == 1 ? stage1_ : stage2_; }
  /// The boosters' curves as this flight's right-hand side reads them (nullopt: no boosters).
  const std::optional<BoosterCurve>& booster_curve() const { return booster_curve_; }

  /// d(altitude above the ellipsoid)/dt at `p` [m/s]: |r| - r0(sin phi), both terms moving.
  double altitude_rate_m_s(const FlightPoint& p) const;

  /// Two of `evaluate_kinematics`'s quantities alone, for a reader that needs only one of them
  /// (the witnesses while an event is located), bit for bit what it writes to FlightPoint:
  /// the altitude above the ellipsoid [m] at state y,
  double altitude_m(const FlightStateVector& y) const;
  /// and the heating k q V [W/m^2] at state y in `mode`.
  double heating_w_m2(const FlightStateVector& y, const FlightMode& mode, FlightCursors& cursors) const;

  /// Apparent weight on the pad minus thrust [N]: lift-off when it reaches zero.
  double pad_weight_minus_thrust_n(const FlightPoint& p) const;

 private:
  /// dv_rel/dt at `p` (filled by `evaluate`) [m/s^2]: v_rel = v - omega x r, so dv_rel/dt =
  /// a - omega x v, the same form one derivative up.
  Eigen::Vector3d relative_acceleration_m_s2(const FlightPoint& p) const {
    return relative_velocity(p.v, p.acceleration, omega_rad_s_);
  }
  /// dv_air/dt at `p` [m/s^2]: dv_rel/dt minus the wind's rate along the path (wind_rate_m_s2);
  /// dv_rel/dt itself without wind. `altitude_rate_m_s`: altitude_rate_m_s(p). (The wind is
  /// subtracted in place behind a branch, not chosen by a conditional expression: that made the
  /// compiler keep both vectors in memory on the still-air path.)
  Eigen::Vector3d air_acceleration_m_s2(const FlightPoint& p, double altitude_rate_m_s, FlightCursors& cursors) const {
    Eigen::Vector3d a = relative_acceleration_m_s2(p);
    if (windy_) [[unlikely]] a -= wind_rate_m_s2(p, altitude_rate_m_s, cursors);
    return a;
  }
  /// dW/dt [m/s^2] (ECI axes) at `p` as the vehicle moves: the profile's altitude slope times the
  /// altitude rate, plus the turn of the local east and north axes as r moves with v.
  Eigen::Vector3d wind_rate_m_s2(const FlightPoint& p, double altitude_rate_m_s, FlightCursors& cursors) const;
  /// evaluate_kinematics with the wind (Windy) or without: two instantiations, so the still-air
  /// one holds no wind code at all (a conditional wind term in the one body cost the still-air
  /// sweep 3 % of this function's instructions: the compiler kept v_rel in memory for it).
  template <bool Windy>
  void kinematics(double t, const FlightStateVector& y, const FlightMode& mode, FlightCursors& cursors,
                  FlightPoint& p) const;
  /// The wind W at ECI position r [m] and altitude [m], ECI axes [m/s] (only when it blows).
  Eigen::Vector3d wind_m_s(const Eigen::Vector3d& r, double altitude_m, FlightCursors& cursors) const;

  const FlightConfig& c_;
  bool windy_ = false;  ///< c_.wind.blows(): one flag on the flight path, tested once per evaluation
  // Per-flight constants of the right-hand side (the configuration is immutable while it flies).
  std::optional<BoosterCurve> booster_curve_;
  StageEngines stage1_, stage2_;  ///< the core stages' engines at each of their throttles
  double core_area_m2_ = 0.0, booster_area_m2_ = 0.0;       ///< reference areas [m^2]
  double cos_azimuth_ = 1.0, sin_azimuth_ = 0.0;            ///< launch azimuth [-]
  double omega_rad_s_ = 0.0;                                ///< Earth spin rate about ECI z [rad/s]
};

}  // namespace theo
