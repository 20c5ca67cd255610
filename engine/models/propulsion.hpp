#pragma once
/// Rocket propulsion models: liquid engine clusters and solid strap-on boosters. Immutable,
/// thread-safe; the only mutable thing is a caller-owned table cursor.
#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/table1d.hpp"

namespace theo {

/// One liquid engine as catalogued (vacuum values).
struct LiquidEngineSpec {
  std::string name;
  double vacuum_thrust_n = 0.0;      ///< vacuum thrust at 100% throttle [N]
  double vacuum_isp_s = 0.0;         ///< vacuum specific impulse [s]
  double nozzle_exit_area_m2 = 0.0;  ///< nozzle exit area A_e [m^2]
};

/// A cluster of identical liquid engines firing at one throttle setting.
struct LiquidCluster {
  LiquidEngineSpec engine;
  int engine_count = 1;
  double throttle = 1.0;  ///< fraction of rated vacuum thrust [-], in (0, 1.2]

  /// Total thrust at ambient pressure p_a [Pa]: count * (throttle*T_vac - p_a*A_e), >= 0.
  /// The thesis's Eq. 4.6 subtracts the ambient-pressure loss p_a*A_e; throttling lowers chamber
  /// pressure and mass flow but not the exit area, so the throttle multiplies the vacuum thrust
  /// only (writing throttle*(T_vac - p_a*A_e) would shrink the back-pressure loss with throttle).
  double thrust_n(double ambient_pressure_pa) const {
    const double per_engine = throttle * engine.vacuum_thrust_n - ambient_pressure_pa * engine.nozzle_exit_area_m2;
    return engine_count * (per_engine > 0.0 ? per_engine : 0.0);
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

  /// Time since ignition at which the motors are exhausted [s].
  double burn_time_s() const;
  /// Propellant per motor [kg]: integral of mdot over the burn.
  double propellant_mass_per_motor_kg() const;
  /// Loaded mass of all motors [kg].
  double loaded_mass_kg() const { return count * (motor.inert_mass_kg + propellant_mass_per_motor_kg()); }
  /// Breakpoints of the thrust (and mass-flow) curve in mission time [s], for exact stepping.
  std::vector<double> breakpoints_s() const;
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
    BoosterOutput out;
    if (!(t_s >= 0.0) || t_s > end_s_) return out;
    std::size_t i = cursor < segments_.size() ? cursor : segments_.size() - 1;
    while (i + 1 < segments_.size() && t_s >= segments_[i + 1].start_s) ++i;
    while (i > 0 && t_s < segments_[i].start_s) --i;
    cursor = i;
    const Segment& s = segments_[i];
    const double dt = t_s - s.start_s;
    const double thrust = s.vacuum_thrust_n + dt * s.vacuum_thrust_slope_n_s - ambient_pressure_pa * exit_area_m2_;
    out.thrust_n = thrust > 0.0 ? thrust : 0.0;
    out.mass_flow_kg_s = s.mass_flow_kg_s + dt * s.mass_flow_slope_kg_s2;
    return out;
  }

 private:
  struct Segment {
    double start_s;                  ///< mission time of the segment start [s]
    double vacuum_thrust_n;          ///< all motors' vacuum thrust at the start [N]
    double vacuum_thrust_slope_n_s;  ///< its rate of change [N/s]
    double mass_flow_kg_s;           ///< all motors' mass flow at the start [kg/s]
    double mass_flow_slope_kg_s2;    ///< its rate of change [kg/s^2]
  };
  std::vector<Segment> segments_;
  double end_s_ = 0.0;        ///< burnout [s]
  double exit_area_m2_ = 0.0; ///< all motors' nozzle exit area [m^2]
};

}  // namespace theo
