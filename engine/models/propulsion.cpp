#include "engine/models/propulsion.hpp"

#include <algorithm>

#include "engine/core/units.hpp"

namespace theo {

double LiquidCluster::thrust_n(double ambient_pressure_pa) const {
  const double per_engine =
      throttle * engine.vacuum_thrust_n - ambient_pressure_pa * engine.nozzle_exit_area_m2;
  return engine_count * std::max(per_engine, 0.0);
}

double LiquidCluster::mass_flow_kg_s() const {
  return vacuum_thrust_n() / (engine.vacuum_isp_s * units::kStandardGravity_m_s2);
}

double BoosterSet::burn_time_s() const {
  return burn_time_scale * motor.vacuum_thrust_n.x().back();
}

double BoosterSet::propellant_mass_per_motor_kg() const {
  const double per_motor = motor.mass_flow_kg_s.empty()
      ? motor.vacuum_thrust_n.integral() / (motor.vacuum_isp_s * units::kStandardGravity_m_s2)
      : motor.mass_flow_kg_s.integral();
  return thrust_factor * burn_time_scale * per_motor;
}

BoosterOutput BoosterSet::output(double t_s, double ambient_pressure_pa, std::size_t& thrust_hint,
                                 std::size_t& flow_hint) const {
  const double t_motor = t_s / burn_time_scale;
  BoosterOutput out;
  if (t_motor < 0.0 || t_motor > motor.vacuum_thrust_n.x().back()) return out;
  const double vac = thrust_factor * motor.vacuum_thrust_n.at(t_motor, thrust_hint);
  out.thrust_n = count * std::max(vac - ambient_pressure_pa * motor.nozzle_exit_area_m2, 0.0);
  out.mass_flow_kg_s = count * (motor.mass_flow_kg_s.empty()
                                    ? vac / (motor.vacuum_isp_s * units::kStandardGravity_m_s2)
                                    : thrust_factor * motor.mass_flow_kg_s.at(t_motor, flow_hint));
  return out;
}

std::vector<double> BoosterSet::breakpoints_s() const {
  std::vector<double> t;
  for (double x : motor.vacuum_thrust_n.x()) t.push_back(x * burn_time_scale);
  return t;
}

}  // namespace theo
