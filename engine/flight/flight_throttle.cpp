/// State-triggered throttle events in flight (FlightRun's located-burn members, LocatedBurn): the
/// kThrottle witness and its rate, the changes it locates, and the burnout that follows the
/// propellant; with the integration segment that carries the kThrottle witness (a translation unit
/// of its own: flight_segment.hpp says why).
#include <cmath>
#include <limits>
#include <vector>

#include "engine/flight/flight_segment.hpp"

namespace theo::detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

template ode::SegmentResult<kWitnessCountWithThrottle>
FlightRun::fly_segment<kWitnessCountWithThrottle>(double t_target, bool pause_after_step);

bool FlightRun::burnout_located(int stage) const {
  const Vehicle& veh = c_.vehicle;
  const bool stage1_located = veh.stage1 && veh.stage1->state_throttled();
  if (stage == 1) return stage1_located;
  return veh.stage2 && (veh.stage2->state_throttled() || stage1_located);
}

const ThrottleEvent* FlightRun::armed_throttle_event() const {
  const LocatedBurn& b = s_.burn;
  if (b.stage == 0) return nullptr;
  const std::vector<ThrottleEvent>& events = (b.stage == 1 ? c_.vehicle.stage1 : c_.vehicle.stage2)->throttle_events;
  return b.next_event < events.size() ? &events[b.next_event] : nullptr;
}

double FlightRun::throttle_witness(double mach, double q_pa) const {
  const ThrottleEvent* e = armed_throttle_event();
  if (!e) return 1.0;
  const bool inside = s_.burn.inside;
  if (e->trigger == ThrottleTrigger::Mach) return (inside ? e->end_mach : e->start_mach) - mach;
  return inside ? q_pa - e->above_dynamic_pressure_pa : e->above_dynamic_pressure_pa - q_pa;
}

double FlightRun::throttle_witness_rate(const FlightPoint& p) {
  const ThrottleEvent* e = armed_throttle_event();
  if (!e) return 0.0;
  if (e->trigger == ThrottleTrigger::Mach) return -dyn_.mach_rate_1_s(p, s_.cursors);
  const double q_rate_pa_s = cache_rates().dynamic_pressure_pa_s;
  return s_.burn.inside ? q_rate_pa_s : -q_rate_pa_s;
}

void FlightRun::begin_located_burn(int stage) {
  const CoreStage& st = *(stage == 1 ? c_.vehicle.stage1 : c_.vehicle.stage2);
  const int throttle = stage == 1 ? s_.mode.stage1_throttle : s_.mode.stage2_throttle;
  LocatedBurn& b = s_.burn;
  b = LocatedBurn{};
  b.stage = stage;
  b.since_s = s_.t_s;
  b.propellant_kg = st.propellant_mass_kg;
  b.burnout_s = s_.t_s + st.propellant_mass_kg / dyn_.stage_engines(stage).mass_flows_kg_s[std::size_t(throttle)];
  const FlightPoint& p = point(s_.t_s, s_.y);
  apply_due_throttle_changes(p.mach, p.dynamic_pressure_pa);
}

void FlightRun::apply_throttle_change() {
  LocatedBurn& b = s_.burn;
  const std::vector<double>& flows_kg_s = dyn_.stage_engines(b.stage).mass_flows_kg_s;
  int& throttle = b.stage == 1 ? s_.mode.stage1_throttle : s_.mode.stage2_throttle;
  const double t = s_.t_s;
  b.propellant_kg -= flows_kg_s[std::size_t(throttle)] * (t - b.since_s);
  b.since_s = t;
  throttle = b.inside ? 0 : int(b.next_event) + 1;
  b.burnout_s = t + b.propellant_kg / flows_kg_s[std::size_t(throttle)];
  if (b.inside) ++b.next_event;
  b.inside = !b.inside;
  if (history_) s_.history_events |= kEventThrottleChange;
}

void FlightRun::apply_due_throttle_changes(double mach, double q_pa) {
  while (!s_.burn.inside && armed_throttle_event() && !(throttle_witness(mach, q_pa) > 0.0)) {
    apply_throttle_change();                                                  // starts at once
    if (!(throttle_witness(mach, q_pa) > 0.0)) apply_throttle_change();  // and is over at once
  }
}

void FlightRun::apply_located_burnout() {
  const Vehicle& veh = c_.vehicle;
  const double t = s_.t_s;
  const int stage = s_.burn.stage;
  s_.burn = LocatedBurn{};
  const auto apply_now = [&](TimeEventKind kind) {
    const TimeEvent e{t, kind, 0};
    apply(e, kNaN, kNaN);
    if (history_) s_.history_events |= history_event(e);
  };
  if (stage == 2) return apply_now(TimeEventKind::Stage2Burnout);
  // The flag the time event's flights take from the burn times before they fly.
  if (veh.boosters) s_.out.stage1_dry_before_boosters = t < veh.boosters->burn_time_s();
  apply_now(TimeEventKind::Stage1Burnout);
  if (veh.stage2) apply_now(TimeEventKind::Stage2Ignition);  // begins stage 2's located burn
}

void FlightRun::end_until_burnout_pitch() {
  for (int i = 0; i < static_cast<int>(pitch_events_.size()); ++i) {
    const PitchEvent& e = pitch_events_[std::size_t(i)];
    if (!(e.end_s() == kInf && e.start_s <= s_.t_s)) continue;  // none, or not started before the burnout
    const double pitch_now = pitch_angle_rad(point(s_.t_s, s_.y));
    const double alpha_after = pitch_now - air_path_angle_rad(point(s_.t_s, s_.y));
    const TimeEvent end{s_.t_s, TimeEventKind::PitchEnd, i};
    apply(end, pitch_now, alpha_after);
    if (history_) s_.history_events |= history_event(end);
  }
}

}  // namespace theo::detail
