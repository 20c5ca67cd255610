#pragma once
/// Rocket propulsion models: liquid engine clusters and solid strap-on boosters. Immutable,
/// thread-safe; the only mutable thing is a caller-owned table cursor.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/field_violation.hpp"
#include "engine/core/table1d.hpp"

namespace theo {

/// Thrust at ambient pressure p_a [Pa] of a nozzle (or nozzles) of exit area A_e [m^2] giving
/// `vacuum_thrust_n` [N] in vacuum: T_vac - p_a A_e (thesis Eq. 4.6), never below zero.
inline double ambient_thrust_n(double vacuum_thrust_n, double ambient_pressure_pa, double exit_area_m2) {
  const double thrust = vacuum_thrust_n - ambient_pressure_pa * exit_area_m2;
  return thrust > 0.0 ? thrust : 0.0;
}

/// One liquid engine as catalogued (vacuum values).
struct LiquidEngineSpec {
  std::string name;
  double vacuum_thrust_n = 0.0;      ///< vacuum thrust at 100% throttle [N]
  double vacuum_isp_s = 0.0;         ///< vacuum specific impulse [s]
  double nozzle_exit_area_m2 = 0.0;  ///< nozzle exit area A_e [m^2]

  static constexpr ValueRange kVacuumThrust = ranges::kPositive;
  static constexpr ValueRange kVacuumIsp = ranges::kPositive;
  static constexpr ValueRange kNozzleExitArea = ranges::kNonNegative;
  /// The first field outside its range (vacuum_thrust_n, vacuum_isp_s, nozzle_exit_area_m2), or none.
  std::optional<FieldViolation> violation() const;
};

/// A cluster of identical liquid engines firing at one throttle setting.
struct LiquidCluster {
  LiquidEngineSpec engine;
  int engine_count = 1;
  double throttle = 1.0;  ///< fraction of rated vacuum thrust [-], in kThrottle

  static constexpr ValueRange kEngineCount = ranges::kCount;
  /// Up to 120 % of rated thrust: the upper end of what throttleable engines are rated for
  /// (approximation, because the thesis gives no throttle range; RS-25 flew 104.5-109 %).
  static constexpr ValueRange kThrottle{0.0, 1.2, true, false};
  /// The first field outside its range: the engine's (engine.violation(), fields named as the
  /// engine's), engine_count, throttle; or none.
  std::optional<FieldViolation> violation() const;

  /// Total thrust at ambient pressure p_a [Pa]: count * (throttle*T_vac - p_a*A_e), >= 0.
  /// The thesis's Eq. 4.6 subtracts the ambient-pressure loss p_a*A_e; throttling lowers chamber
  /// pressure and mass flow but not the exit area, so the throttle multiplies the vacuum thrust
  /// only (writing throttle*(T_vac - p_a*A_e) would shrink the back-pressure loss with throttle).
  double thrust_n(double ambient_pressure_pa) const {
    return engine_count * ambient_thrust_n(throttle * engine.vacuum_thrust_n, ambient_pressure_pa, engine.nozzle_exit_area_m2);
  }
  /// Total vacuum thrust [N].
  double vacuum_thrust_n() const { return engine_count * throttle * engine.vacuum_thrust_n; }
  /// Total propellant mass flow from the vacuum Isp: T_vac / (Isp g0) [kg/s].
  double mass_flow_kg_s() const;
  /// Total nozzle exit area [m^2].
  double exit_area_m2() const { return engine_count * engine.nozzle_exit_area_m2; }
};

/// A solid rocket motor as catalogued: vacuum thrust vs time since ignition.
struct SolidMotorSpec {
  std::string name;
  Table1D vacuum_thrust_n;           ///< vacuum thrust [N] vs time since ignition [s]
  Table1D mass_flow_kg_s;            ///< optional [kg/s] on the thrust curve's time grid; empty: T_vac / (Isp g0)
  double vacuum_isp_s = 0.0;         ///< vacuum specific impulse [s]
  double nozzle_exit_area_m2 = 0.0;  ///< nozzle exit area per motor [m^2]
  double inert_mass_kg = 0.0;        ///< burnt-out motor mass dropped at separation [kg]
  double diameter_m = 0.0;           ///< case diameter (adds to the reference area) [m]

  static constexpr ValueRange kVacuumIsp = ranges::kPositive;
  static constexpr ValueRange kNozzleExitArea = ranges::kNonNegative;
  static constexpr ValueRange kInertMass = ranges::kNonNegative;
  static constexpr ValueRange kDiameter = ranges::kPositive;
  /// The first field outside its range (vacuum_isp_s, nozzle_exit_area_m2, inert_mass_kg,
  /// diameter_m), or none. The thrust curve is checked where it is read (a CSV table).
  std::optional<FieldViolation> violation() const;
};

/// Thrust and mass flow of a booster set at one instant.
struct BoosterOutput {
  double thrust_n = 0.0;       ///< total thrust, ambient-pressure corrected, >= 0 [N]
  double mass_flow_kg_s = 0.0; ///< total propellant mass flow [kg/s]
};

/// N identical strap-on motors with the thesis §7.8 modifications: a thrust multiplication
/// factor k and a burn-time scale s. Thrust and mass flow scale together and Isp stays:
/// T(t) = k*T0(t/s), mdot(t) = k*mdot0(t/s), so the propellant is k*s times the motor's.
struct BoosterSet {
  SolidMotorSpec motor;
  int count = 0;
  double thrust_factor = 1.0;    ///< k [-]
  double burn_time_scale = 1.0;  ///< s [-]

  static constexpr ValueRange kCount = ranges::kCount;
  static constexpr ValueRange kThrustFactor = ranges::kPositive;
  static constexpr ValueRange kBurnTimeScale = ranges::kPositive;
  /// The first field outside its range: the motor's (fields named as the motor's), count,
  /// thrust_factor, burn_time_scale; or none.
  std::optional<FieldViolation> violation() const;

  /// Time since ignition at which the motors are exhausted [s].
  double burn_time_s() const;
  /// Propellant per motor [kg]: integral of mdot over the burn.
  double propellant_mass_per_motor_kg() const;
  /// Loaded mass of all motors [kg].
  double loaded_mass_kg() const { return count * (motor.inert_mass_kg + propellant_mass_per_motor_kg()); }
};

/// A booster set's vacuum thrust and mass flow over one integration step [t0, t0 + h] as cubics in
/// s = (t - t0) / h: equal to the curves at both ends, and with the curves' integrals against 1 and
/// s over the step (the curves' projection onto cubics with pinned ends; on a step inside one
/// segment of the curves, the segment's line itself).
///
/// Why: the curves are piecewise linear in time (59 breakpoints for the RSRM), and a kink inside an
/// integration step is an error its embedded estimate sees only in part, so steps had to end on
/// every breakpoint (two thirds of a Table 2.4 flight's steps). Over a step the right-hand side
/// sees these cubics instead: smooth, so the estimate is honest, and integrated exactly by
/// Dormand–Prince 5(4) and classical RK4 and their embedded solutions, so the step uses exactly
/// the curves' propellant and impulse and their first moment. What the step does not reproduce is
/// the curves' higher moments against T/m's variation over the step: ~1e-5 of the step's
/// velocity gain in the RSRM's tail-off at 5.6 s steps (bench/README.md, issue 10). Inside the
/// step the state follows the cubics, not the curves (the mass within the integral of |T - P| /
/// (Isp g0) of the curve's): exact at the ends only, which the integrator knows (ode.hpp,
/// `begin_step`). The ends are the curves' values, so the right-hand side is continuous from step
/// to step (first-same-as-last holds).
class BoosterStepCurve {
 public:
  /// Thrust (ambient-pressure corrected, >= 0) and mass flow of all motors at t in [t0, t0 + h].
  BoosterOutput at(double t_s, double ambient_pressure_pa) const {
    const double s = (t_s - t0_s_) / h_s_, s1 = 1.0 - s, u = 2.0 * s - 1.0;
    return {ambient_thrust_n(s1 * thrust_n_[0] + s * thrust_n_[1] + s * s1 * (thrust_n_[2] + u * thrust_n_[3]),
                             ambient_pressure_pa, exit_area_m2_),
            s1 * flow_kg_s_[0] + s * flow_kg_s_[1] + s * s1 * (flow_kg_s_[2] + u * flow_kg_s_[3])};
  }

 private:
  friend class BoosterCurve;
  double t0_s_ = 0.0, h_s_ = 1.0;
  /// Vacuum thrust [N] at s = 0 and 1, then the cubic's s (1 - s) (c0 + c1 (2 s - 1)) coefficients.
  double thrust_n_[4] = {};
  double flow_kg_s_[4] = {};  ///< mass flow [kg/s], the same form
  double exit_area_m2_ = 0.0;
};

/// A booster set's thrust and mass flow as straight lines in mission time, one per thrust-curve
/// (and mass-flow-curve) segment, with the count, thrust factor k and burn-time scale s folded in:
/// built once per flight, so a lookup is a cursor step, one multiply-add per quantity and the
/// ambient-pressure loss (no division, no search). Identical to the curves to rounding.
class BoosterCurve {
 public:
  explicit BoosterCurve(const BoosterSet& set);
  /// Thrust and mass flow of all motors at mission time t [s] and ambient pressure [Pa]: zero
  /// before ignition and after burnout. `cursor` is the caller's segment index (start it at 0).
  BoosterOutput at(double t_s, double ambient_pressure_pa, std::size_t& cursor) const {
    if (!(t_s >= 0.0) || t_s > end_s_) return {};
    const Segment& s = segments_[segment_index(t_s, cursor)];
    return {ambient_thrust_n(s.vacuum_thrust_at(t_s), ambient_pressure_pa, exit_area_m2_), s.mass_flow_at(t_s)};
  }
  /// The curves over the step [t0, t0 + h] inside the burn (BoosterStepCurve); nullopt when no
  /// breakpoint lies strictly inside it (the step sees the curves themselves, `at`). `cursor` as for `at`.
  std::optional<BoosterStepCurve> over_step(double t0_s, double h_s, std::size_t& cursor) const;

 private:
  struct Segment {
    double start_s;                  ///< mission time of the segment start [s]
    double vacuum_thrust_n;          ///< all motors' vacuum thrust at the start [N]
    double vacuum_thrust_slope_n_s;  ///< its rate of change [N/s]
    double mass_flow_kg_s;           ///< all motors' mass flow at the start [kg/s]
    double mass_flow_slope_kg_s2;    ///< its rate of change [kg/s^2]
    /// The segment's lines at mission time t [s]: vacuum thrust [N], mass flow [kg/s].
    double vacuum_thrust_at(double t_s) const { return vacuum_thrust_n + (t_s - start_s) * vacuum_thrust_slope_n_s; }
    double mass_flow_at(double t_s) const { return mass_flow_kg_s + (t_s - start_s) * mass_flow_slope_kg_s2; }
  };
  /// The segment t [s] lies in (the last one at or before it), walked from `cursor`, which it updates.
  std::size_t segment_index(double t_s, std::size_t& cursor) const {
    std::size_t i = cursor < segments_.size() ? cursor : segments_.size() - 1;
    while (i + 1 < segments_.size() && t_s >= segments_[i + 1].start_s) ++i;
    while (i > 0 && t_s < segments_[i].start_s) --i;
    cursor = i;
    return i;
  }
  std::vector<Segment> segments_;
  double end_s_ = 0.0;        ///< burnout [s]
  double exit_area_m2_ = 0.0; ///< all motors' nozzle exit area [m^2]
};

}  // namespace theo
