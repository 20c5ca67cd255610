#include "engine/models/propulsion.hpp"

#include <algorithm>

#include "engine/core/units.hpp"

namespace theo {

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

BoosterCurve::BoosterCurve(const BoosterSet& set) {
  const SolidMotorSpec& m = set.motor;
  // Nodes in motor time: the thrust curve's, plus the mass-flow curve's inside the burn (the
  // catalog puts both on one grid, so usually nothing is added).
  const auto thrust_x = m.vacuum_thrust_n.x();
  const double motor_end_s = thrust_x.back();
  std::vector<double> nodes(thrust_x.begin(), thrust_x.end());
  if (!m.mass_flow_kg_s.empty() && !std::ranges::equal(m.mass_flow_kg_s.x(), thrust_x)) {
    for (double x : m.mass_flow_kg_s.x()) {
      if (x > nodes.front() && x < motor_end_s) nodes.push_back(x);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
  if (nodes.front() > 0.0) nodes.insert(nodes.begin(), 0.0);  // the curve is clamped before its first point

  const double k_all = set.count * set.thrust_factor;
  const double flow_per_thrust = 1.0 / (m.vacuum_isp_s * units::kStandardGravity_m_s2);
  std::size_t thrust_hint = 0, flow_hint = 0;  // nodes ascend: each lookup is a cursor step
  std::vector<double> thrust(nodes.size()), flow(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    thrust[i] = k_all * m.vacuum_thrust_n.at(nodes[i], thrust_hint);
    flow[i] = m.mass_flow_kg_s.empty() ? thrust[i] * flow_per_thrust : k_all * m.mass_flow_kg_s.at(nodes[i], flow_hint);
  }
  segments_.reserve(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const bool last = i + 1 == nodes.size();
    const double inv_width = last ? 0.0 : 1.0 / ((nodes[i + 1] - nodes[i]) * set.burn_time_scale);
    segments_.push_back({nodes[i] * set.burn_time_scale, thrust[i], last ? 0.0 : (thrust[i + 1] - thrust[i]) * inv_width,
                         flow[i], last ? 0.0 : (flow[i + 1] - flow[i]) * inv_width});
  }
  end_s_ = motor_end_s * set.burn_time_scale;
  exit_area_m2_ = set.count * m.nozzle_exit_area_m2;
}

std::vector<double> BoosterSet::breakpoints_s() const {
  std::vector<double> t;
  for (double x : motor.vacuum_thrust_n.x()) t.push_back(x * burn_time_scale);
  return t;
}

}  // namespace theo
