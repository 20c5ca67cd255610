#include "engine/models/propulsion.hpp"

#include <algorithm>

#include "engine/core/units.hpp"

namespace theo {

std::optional<FieldViolation> LiquidEngineSpec::violation() const {
  if (auto v = range_violation("vacuum_thrust_n", vacuum_thrust_n, kVacuumThrust)) return v;
  if (auto v = range_violation("vacuum_isp_s", vacuum_isp_s, kVacuumIsp)) return v;
  return range_violation("nozzle_exit_area_m2", nozzle_exit_area_m2, kNozzleExitArea);
}

std::optional<FieldViolation> LiquidCluster::violation() const {
  if (auto v = engine.violation()) return v;
  if (auto v = range_violation("engine_count", engine_count, kEngineCount)) return v;
  return range_violation("throttle", throttle, kThrottle);
}

std::optional<FieldViolation> SolidMotorSpec::violation() const {
  if (auto v = range_violation("vacuum_isp_s", vacuum_isp_s, kVacuumIsp)) return v;
  if (auto v = range_violation("nozzle_exit_area_m2", nozzle_exit_area_m2, kNozzleExitArea)) return v;
  if (auto v = range_violation("inert_mass_kg", inert_mass_kg, kInertMass)) return v;
  return range_violation("diameter_m", diameter_m, kDiameter);
}

std::optional<FieldViolation> BoosterSet::violation() const {
  if (auto v = motor.violation()) return v;
  if (auto v = range_violation("count", count, kCount)) return v;
  if (auto v = range_violation("thrust_factor", thrust_factor, kThrustFactor)) return v;
  return range_violation("burn_time_scale", burn_time_scale, kBurnTimeScale);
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

std::optional<BoosterStepCurve> BoosterCurve::over_step(double t0_s, double h_s, std::size_t& cursor) const {
  const double t1_s = t0_s + h_s;
  const std::size_t first = segment_index(t0_s, cursor) + 1;  // the first breakpoint after t0
  if (first >= segments_.size() || !(segments_[first].start_s < t1_s)) return std::nullopt;
  std::size_t last = first;  // the segment t1 lies in (steps end at burnout, the curves' last node)
  segment_index(t1_s, last);
  const Segment& start = segments_[cursor];
  const Segment& end = segments_[last];
  const double f0[2] = {start.vacuum_thrust_at(t0_s), start.mass_flow_at(t0_s)};
  const double f1[2] = {end.vacuum_thrust_at(t1_s), end.mass_flow_at(t1_s)};
  // g = curve - its chord over the step is piecewise linear in s = (t - t0) / h, zero at both
  // ends: the sum of g_k hat_k over the breakpoints s_k inside (hat_k: 1 at s_k, 0 at its
  // neighbours s_k-, s_k+, the step's ends included). Exactly, int hat_k ds = (s_k+ - s_k-) / 2 =: w_k
  // and int hat_k s ds = w_k (s_k- + s_k + s_k+) / 3. The cubic adds s (1 - s) (c0 + c1 u),
  // u = 2 s - 1, to the chord; under the weight s (1 - s), 1 and u are orthogonal, with integrals
  // of s (1 - s) and s (1 - s) u^2 over [0, 1] of 1/6 and 1/30, so c0 = 6 int g ds and
  // c1 = 30 int g u ds give the cubic the curve's integrals against 1 and s.
  const double inv_h = 1.0 / h_s;
  double g_integral[2] = {0.0, 0.0}, gu_integral[2] = {0.0, 0.0};
  double s_before = 0.0;
  for (std::size_t k = first; k < segments_.size() && segments_[k].start_s < t1_s; ++k) {
    const Segment& seg = segments_[k];
    const double s_k = (seg.start_s - t0_s) * inv_h;
    const double s_after = k + 1 < segments_.size() && segments_[k + 1].start_s < t1_s
                               ? (segments_[k + 1].start_s - t0_s) * inv_h : 1.0;
    const double w = 0.5 * (s_after - s_before);
    const double hat_u = 2.0 * w * (s_before + s_k + s_after) / 3.0 - w;  // int hat_k (2 s - 1) ds
    const double value[2] = {seg.vacuum_thrust_n, seg.mass_flow_kg_s};
    for (int q = 0; q < 2; ++q) {
      const double g = value[q] - ((1.0 - s_k) * f0[q] + s_k * f1[q]);
      g_integral[q] += g * w;
      gu_integral[q] += g * hat_u;
    }
    s_before = s_k;
  }
  BoosterStepCurve c;
  c.t0_s_ = t0_s;
  c.h_s_ = h_s;
  c.exit_area_m2_ = exit_area_m2_;
  double* coefficients[2] = {c.thrust_n_, c.flow_kg_s_};
  for (int q = 0; q < 2; ++q) {
    coefficients[q][0] = f0[q];
    coefficients[q][1] = f1[q];
    coefficients[q][2] = 6.0 * g_integral[q];
    coefficients[q][3] = 30.0 * gu_integral[q];
  }
  return c;
}

}  // namespace theo
