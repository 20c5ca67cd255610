/// Closed-loop guidance's part of a flight (FlightRun's guidance members): engagement at the
/// chosen event, the guidance cycles, the burn phases the law is given, and the cutoff witness.
/// The law itself is engine/guidance/upfg.hpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "engine/core/units.hpp"
#include "engine/flight/flight_run.hpp"
#include "engine/models/orbit_elements.hpp"

namespace theo::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The first guess of the cutoff point, this far downrange in the plane [rad]: an upper stage
/// from staging to a low orbit flies some 10-25 deg of range (configuration A from shroud
/// jettison: 11 deg); the engagement iterations move it to the law's own.
constexpr double kFirstRangeAngle_rad = 20.0 * units::kRadPerDeg;
/// Engagement: the law is iterated at the engagement instant until its time to go changes by less
/// than this fraction of itself from one iteration to the next, in at most kMaxSettleCycles (a
/// real UPFG's pre-engagement convergence). Its slowest mode (the free downrange position) closes
/// by a few per cent per iteration, so settling to the last millisecond would take ~150 iterations;
/// the cycles in flight go on converging it (one iteration each) while the steering is still
/// far from the cutoff.
constexpr double kSettleFraction = 1e-3;
constexpr int kMaxSettleCycles = 100;

}  // namespace

void FlightRun::engage_guidance_if_due() {
  if (!c_.guidance.closed_loop() || s_.guidance.engaged || s_.done) return;
  const FlightResult& out = s_.out;
  bool due = false;
  switch (c_.guidance.start) {
    case GuidanceStart::BoosterSeparation: due = out.booster_separation_s == s_.t_s; break;
    case GuidanceStart::StageSeparation: due = out.stage_separation_s == s_.t_s; break;
    case GuidanceStart::ShroudJettison: due = out.shroud_jettison_s == s_.t_s; break;
    case GuidanceStart::Time: break;  // its cycle instant (GuidanceRun::next_cycle_s) engages it
  }
  if (due) engage_guidance();
}

std::size_t FlightRun::guidance_burns(std::array<GuidedBurn, 2>& burns) {
  const Vehicle& veh = c_.vehicle;
  const FlightMode& mode = s_.mode;
  const double m = s_.y[idx::mass];
  // Carried to the cutoff: the payload and the shroud if still on.
  const double carried_kg = veh.payload_mass_kg + (mode.shroud_attached ? veh.shroud_mass_kg : 0.0);
  std::size_t n = 0;
  const auto add = [&](int stage, int throttle, double start_mass_kg, double propellant_kg) {
    const StageEngines& engines = dyn_.stage_engines(stage);
    const double flow_kg_s = engines.mass_flows_kg_s[std::size_t(throttle)];
    burns[n++] = {engines.clusters[std::size_t(throttle)].vacuum_thrust_n(), flow_kg_s, start_mass_kg,
                  propellant_kg / flow_kg_s};
  };
  if (mode.stage1_burning) {
    const double stage2_kg = veh.stage2 ? veh.stage2->propellant_mass_kg + veh.stage2->inert_mass_kg : 0.0;
    const double left_kg = m - carried_kg - veh.stage1->inert_mass_kg - stage2_kg;
    add(1, mode.stage1_throttle, m, left_kg);
    if (veh.stage2) add(2, 0, m - left_kg - veh.stage1->inert_mass_kg, veh.stage2->propellant_mass_kg);
  } else if (veh.stage2 && (mode.stage2_burning || s_.t_s < veh.stage2_ignition_s())) {
    add(2, mode.stage2_throttle, m, m - carried_kg - veh.stage2->inert_mass_kg);
  }
  return n;
}

void FlightRun::aim_guidance_target(const Eigen::Vector3d& r_m) {
  UpfgTarget& target = s_.guidance.target;
  target.radius_m = target_radius_m(r_m);
  target.speed_m_s = circular_speed_m_s(c_.planet.gm_m3_s2(), target.radius_m);
  target.flight_path_angle_rad = 0.0;
}

void FlightRun::steer(const UpfgSteering& steering) {
  s_.mode.attitude = Attitude::Guided;
  s_.mode.realigning = false;
  s_.mode.steering = steering;
  set_mode_changed();
}

void FlightRun::end_guidance(GuidanceStatus why) {
  s_.out.status = FlightStatus::GuidanceFailure;
  s_.out.guidance_status = why;
  s_.done = true;
}

void FlightRun::engage_guidance() {
  GuidanceRun& g = s_.guidance;
  const double t = s_.t_s;
  g.engaged = true;
  g.next_cycle_s = kInf;
  s_.out.guidance_start_s = t;
  if (s_.mode.boosters_attached) return end_guidance(GuidanceStatus::BoostersAttached);
  std::array<GuidedBurn, 2> burns;
  const std::size_t n = guidance_burns(burns);
  if (n == 0) return;  // nothing left to burn: the flight ends at this instant's burnout
  const FlightPoint& p = point(t, s_.y);
  const Eigen::Vector3d r = p.r, v = p.v, gravity = p.gravity;
  const Eigen::Vector3d h_now = r.cross(v).normalized();
  g.target.plane_normal = -h_now;  // the plane flown at engagement, unless an inclination is asked
  if (c_.guidance.inclination_rad) {
    const auto normal = plane_normal_of_inclination(r, *c_.guidance.inclination_rad, h_now);
    if (!normal) return end_guidance(GuidanceStatus::UnreachablePlane);
    g.target.plane_normal = *normal;
  }
  aim_guidance_target(r);
  sample(t, s_.y);
  if (!(cutoff_witness(s_.y) > 0.0)) {  // already at the target speed: cut off at once
    cut_off();
    set_mode_changed();
    sample(t, s_.y);
    return;
  }
  g.memory = upfg_first_guess(g.target, t, r, v, kFirstRangeAngle_rad);
  const UpfgCycle first = upfg_converge(
      std::span<const GuidedBurn>(burns.data(), n), g.target, GuidanceGravity{c_.planet.gm_m3_s2()}, t, r, v, gravity,
      g.memory, kSettleFraction, kMaxSettleCycles,
      [this](UpfgTarget&, const UpfgMemory& m) { aim_guidance_target(m.r_predicted_m); });
  if (!first.valid) return end_guidance(GuidanceStatus::NoConvergence);
  steer(first.steering);
  s_.history_events |= kEventGuidanceStart;
  g.next_cycle_s = first.t_go_s <= c_.guidance.terminal_s ? kInf : t + c_.guidance.cycle_s;
  sample(t, s_.y);
}

void FlightRun::guidance_cycle() {
  GuidanceRun& g = s_.guidance;
  if (!g.engaged) return engage_guidance();  // start = Time
  const double t = s_.t_s;
  ++s_.out.guidance_cycles;
  std::array<GuidedBurn, 2> burns;
  const std::size_t n = guidance_burns(burns);
  if (n == 0) {  // no propellant left to steer: the steering is held to the burnout
    g.next_cycle_s = kInf;
    return;
  }
  const FlightPoint& p = point(t, s_.y);
  const Eigen::Vector3d r = p.r, v = p.v, gravity = p.gravity;
  aim_guidance_target(g.memory.r_predicted_m);
  const UpfgCycle cycle = upfg_cycle(std::span<const GuidedBurn>(burns.data(), n), g.target,
                                     GuidanceGravity{c_.planet.gm_m3_s2()}, t, r, v, gravity, g.memory);
  if (!cycle.valid) return end_guidance(GuidanceStatus::NoConvergence);
  sample(t, s_.y);
  steer(cycle.steering);
  g.next_cycle_s = cycle.t_go_s <= c_.guidance.terminal_s ? kInf : t + c_.guidance.cycle_s;
  sample(t, s_.y);
}

void FlightRun::cut_off() {
  s_.mode.stage1_burning = s_.mode.stage2_burning = false;
  s_.out.guidance_cutoff_s = s_.t_s;
  s_.out.guidance_status = GuidanceStatus::Cutoff;
  s_.history_events |= kEventGuidanceCutoff;
  s_.done = true;
}

double FlightRun::cutoff_witness(const FlightStateVector& y) const {
  return circular_speed_m_s(c_.planet.gm_m3_s2(), target_radius_m(y.segment<3>(idx::r))) - y.segment<3>(idx::v).norm();
}

double FlightRun::guidance_shortfall_kg(const FlightPoint& p) const {
  const Vehicle& veh = c_.vehicle;
  const int stage = veh.stage2 ? 2 : 1;
  const StageEngines& engines = dyn_.stage_engines(stage);
  const std::size_t throttle = std::size_t(stage == 2 ? s_.mode.stage2_throttle : s_.mode.stage1_throttle);
  const double exhaust_m_s = engines.clusters[throttle].vacuum_thrust_n() / engines.mass_flows_kg_s[throttle];
  const double deficit_m_s = std::max(0.0, cutoff_witness(s_.y));
  return p.mass_kg * std::expm1(deficit_m_s / exhaust_m_s);
}

double FlightRun::cutoff_witness_rate(const FlightPoint& p) const {
  const double target_radius_m = p.surface_radius_m + c_.target.altitude_m;
  const double target_speed_m_s = circular_speed_m_s(c_.planet.gm_m3_s2(), target_radius_m);
  // d(surface radius)/dt = d|r|/dt - d(altitude)/dt; sqrt(mu / rho)' = -(1/2) sqrt(mu / rho) rho' / rho.
  const double surface_rate_m_s = p.up.dot(p.v) - dyn_.altitude_rate_m_s(p);
  return -0.5 * target_speed_m_s / target_radius_m * surface_rate_m_s - p.v.normalized().dot(p.acceleration);
}

}  // namespace theo::detail
