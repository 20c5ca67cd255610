#include "engine/flight/flight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/first_positive_root.hpp"
#include "engine/flight/flight_segment.hpp"
#include "engine/flight/target_check.hpp"
#include "engine/models/orbit_elements.hpp"

namespace theo {

namespace detail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A Mach-table knot is a step end when its kink's error over the step, J h^2 / 8 (J: the jump of
/// the acceleration's rate there [m/s^3], h the step), reaches this many times the error the step
/// may make in a velocity component (atol + rtol |v|). Chosen by measurement (bench/README.md,
/// issue 10): landing on every knot costs a step each for nothing where q is small; at 3 the
/// Table 2.4 samples' burnouts are as accurate as landing on all of them.
constexpr double kKnotLandingFactor = 3.0;
/// A knot predicted within this fraction of the step from its start is not landed on: the step
/// before landed next to it (the prediction's error), and the kink left that close to the start
/// costs (this fraction)^2 of its error over the whole step; landing again would creep up on it.
constexpr double kKnotLeadFraction = 0.01;
/// The first step after a discontinuity is searched for an axial load factor peak only where an
/// end of it comes within this fraction of the running peak: a hump rising more than 5 % above
/// both ends of one step would take a thrust or drag change within seconds that only an event
/// makes (and an event ends the step).
constexpr double kAxialStartSearchFraction = 0.05;

}  // namespace

FlightRun::FlightRun(const FlightConfig& c, FlightHistory* history, bool with_pitch_program)
    : FlightRun(c, std::make_shared<const VehicleRun>(c), history, with_pitch_program) {}

FlightRun::FlightRun(const FlightConfig& c, std::shared_ptr<const VehicleRun> vehicle)
    : FlightRun(c, std::move(vehicle), nullptr, true) {}

FlightRun::FlightRun(const FlightConfig& c, std::shared_ptr<const VehicleRun> vehicle, FlightHistory* history,
                     bool with_pitch_program)
    : c_(c), vehicle_(std::move(vehicle)), dyn_(vehicle_->dynamics), history_(history),
      // An `until_burnout` event of a vehicle whose burnout is located ends there (end_until_burnout_pitch).
      pitch_events_(c.initial_state || !with_pitch_program
                        ? std::vector<PitchEvent>{}
                        : c.pitch.events(c.vehicle.burnouts_known() ? c.vehicle.final_burnout_s() : kInf)),
      events_(time_events()), located_burnouts_(!c.vehicle.burnouts_known()), ec_(error_control(false)),
      ec_after_boosters_(error_control(true)) {}

std::vector<TimeEvent> FlightRun::time_events() const {
  const Vehicle& veh = c_.vehicle;
  // Every event below: one allocation instead of the growth steps (booster, 4 stage, time limit).
  constexpr std::size_t kNonPitchEvents = 6;
  const std::size_t throttle_events = (veh.stage1 ? veh.stage1->throttle_events.size() : 0) +
                                      (veh.stage2 ? veh.stage2->throttle_events.size() : 0);
  std::vector<TimeEvent> ev;
  ev.reserve(kNonPitchEvents + 2 * pitch_events_.size() + 2 * throttle_events);
  if (veh.boosters) ev.push_back({veh.boosters->burn_time_s(), TimeEventKind::BoosterBurnout, 0});
  // A stage's throttle events while it burns: each starts its level and ends back at the stage's
  // own (a change at or after the stage's burnout is none).
  const auto add_throttle_events = [&](int stage, const CoreStage& st, double burnout_s) {
    for (int k = 0; k < static_cast<int>(st.throttle_events.size()); ++k) {
      const ThrottleEvent& e = st.throttle_events[std::size_t(k)];
      if (e.start_s < burnout_s) ev.push_back({e.start_s, TimeEventKind::ThrottleChange, throttle_change_index(stage, k + 1)});
      if (e.end_s() < burnout_s) ev.push_back({e.end_s(), TimeEventKind::ThrottleChange, throttle_change_index(stage, 0)});
    }
  };
  // A located burnout (burnout_located) is no time event, nor are its stage's throttle changes
  // (state events), nor stage 2's ignition at a located stage-1 burnout (apply_located_burnout).
  if (veh.stage1 && !burnout_located(1)) {
    const double burnout_s = veh.stage1->burn_time_s();
    ev.push_back({burnout_s, TimeEventKind::Stage1Burnout, 0});
    add_throttle_events(1, *veh.stage1, burnout_s);
  }
  if (veh.stage2) {
    const double t_ign = veh.stage2_ignition_s();
    if (t_ign > 0) ev.push_back({t_ign, TimeEventKind::Stage2Ignition, 0});
    if (!burnout_located(2)) {
      const double burnout_s = t_ign + veh.stage2->burn_time_s(t_ign);
      ev.push_back({burnout_s, TimeEventKind::Stage2Burnout, 0});
      add_throttle_events(2, *veh.stage2, burnout_s);
    }
  }
  for (int i = 0; i < static_cast<int>(pitch_events_.size()); ++i) {
    ev.push_back({pitch_events_[i].start_s, TimeEventKind::PitchStart, i});
    ev.push_back({pitch_events_[i].end_s(), TimeEventKind::PitchEnd, i});
  }
  ev.push_back({c_.max_flight_time_s, TimeEventKind::TimeLimit, 0});
  // Time, then kind (the order simultaneous events apply in), then index: a total order, so
  // std::sort needs no stability (stable_sort's buffer allocation was 0.7 % of a sweep).
  std::sort(ev.begin(), ev.end(), [](const TimeEvent& a, const TimeEvent& b) {
    if (a.t_s != b.t_s) return a.t_s < b.t_s;
    if (a.kind != b.kind) return a.kind < b.kind;
    return a.index < b.index;
  });
  return ev;
}

ode::ErrorControl<kStateSize, idx::fed_back> FlightRun::error_control(bool after_boosters) const {
  const IntegratorOptions& opt = c_.integrator;
  ode::ErrorControl<kStateSize, idx::fed_back> ec;
  ec.rtol = after_boosters ? opt.relative_tolerance_after_boosters.value_or(opt.relative_tolerance)
                           : opt.relative_tolerance;
  ec.atol.segment<3>(idx::r).setConstant(opt.position_tolerance_m);
  ec.atol.segment<3>(idx::v).setConstant(opt.velocity_tolerance_m_s);
  ec.atol[idx::mass] = opt.mass_tolerance_kg;
  return ec;
}

void FlightRun::sample(double t, const FlightStateVector& y) {
  if (!history_) return;
  // One sample per instant and mode: a discontinuity gives exactly two rows (before, after).
  if (!history_->samples.empty() && history_->samples.back().time_s == t &&
      s_.sampled_mode_version == s_.mode_version) {
    return;
  }
  s_.sampled_mode_version = s_.mode_version;
  // Evaluated afresh with the boosters' curves themselves: a sample inside a step is not a stage
  // of it, and reports the curves, not the step's projection of them.
  FlightPoint p;
  dyn_.evaluate(t, y, s_.mode, s_.cursors, p);
  history_->samples.push_back(make_sample(p, y, s_.mode, c_.planet, s_.start_r_m, s_.history_events));
  s_.history_events = 0;
}

StepMaxima<kExtremeCount>::Values FlightRun::limit_quantities(const FlightPoint& p) const {
  const double abs_alpha = std::abs(p.alpha_rad);
  return {p.dynamic_pressure_pa, s_.below_alpha_ceiling ? abs_alpha : 0.0, p.dynamic_pressure_pa * abs_alpha,
          p.heating_w_m2};
}

StepMaxima<kExtremeCount>::Values FlightRun::limit_rates(const FlightPoint& p, const KinematicRates& r) const {
  const double abs_alpha = std::abs(p.alpha_rad);
  return {r.dynamic_pressure_pa_s, s_.below_alpha_ceiling ? r.abs_alpha_rad_s : 0.0,
          r.dynamic_pressure_pa_s * abs_alpha + p.dynamic_pressure_pa * r.abs_alpha_rad_s,
          r.heating_w_m2_s};
}

void FlightRun::track_extremes(const ode::DenseStep<kStateSize>& d, const FlightStateVector& y_end) {
  if (!s_.mode.lifted_off) return;
  // The mode is constant on the step, so every evaluation below is the one-sided limit from inside.
  // The end rates come in closed form from the full points there: the cached one at the end, the
  // segment's first at a start the tracker evaluates afresh.
  s_.extremes.add_step(
      d.t_begin, d.t_end,
      [&](double t) {
        if (t == d.t_end) return limit_quantities(point(t, y_end));
        if (t == s_.segment_start_t_s) return limit_quantities(s_.segment_start);
        return limit_quantities(kinematic_point(t, d.at(t)));
      },
      [&](double t, const StepMaxima<kExtremeCount>::Values&, double) {
        if (t != d.t_end) return limit_rates(s_.segment_start, s_.segment_start_rates);
        const FlightPoint& p = point(t, y_end);
        return limit_rates(p, cache_rates());
      });
}

double FlightRun::axial_inside(const ode::DenseStep<kStateSize>& d, const FlightMode& mode, FlightCursors cursors,
                               double t) {
  dyn_.evaluate(t, d.at(t), mode, cursors, axial_scratch_);
  return axial_acceleration_g(axial_scratch_);
}

void FlightRun::track_axial_acceleration(const ode::DenseStep<kStateSize>& d, const FlightStateVector& y_end) {
  if (!s_.mode.lifted_off) return;
  // The load factor reads thrust and drag, which a kinematics-only point lacks: the step's end is
  // the cached full point (where the boosters' step projection equals their curves), a segment's
  // start the full point kept there (segment_start), and a value inside a step, where a peak is
  // searched (at the end of the flight: DeferredPeak), a full evaluation (axial_inside). The mode
  // is constant on the step: every value is the one-sided limit from inside, so at a burnout or a
  // throttle change it is the load factor just before it. The tracker starts afresh only after a
  // discontinuity of the right-hand side (a pitch event's start leaves the load factor
  // continuous: its slope only kinks there, at a step end). Its start rate is then a one-sided
  // difference over kDerivativeStepFraction of the first step, one full evaluation, taken only
  // where that step can matter: where an end comes within kAxialStartSearchFraction of the running
  // peak (after a staging or a throttle-down the load factor restarts far below it).
  const double a = d.t_begin, b = d.t_end;
  const double q_end = axial_acceleration_g(point(b, y_end));
  double q_start = kNaN, rate_start = kNaN;
  if (!s_.axial_peak.continuous()) {
    q_start = a == s_.segment_start_t_s ? axial_acceleration_g(s_.segment_start) : axial_inside(d, s_.mode, s_.cursors, a);
    const double near_peak = (1.0 - kAxialStartSearchFraction) * s_.axial_peak.value();
    if (std::max(q_start, q_end) >= near_peak) {
      const double inside_s = kDerivativeStepFraction * (b - a);
      rate_start = (axial_inside(d, s_.mode, s_.cursors, a + inside_s) - q_start) / inside_s;
    } else {
      rate_start = (q_end - q_start) / (b - a);  // the chord: a cubic without an interior peak
    }
    s_.axial_slopes.start(a, q_start, rate_start);
  }
  s_.axial_peak.add_step(a, b, q_start, rate_start, q_end, s_.axial_slopes.slope_at(b, q_end),
                         [&] { return AxialStep{d, s_.mode, s_.cursors}; });
  s_.axial_slopes.advance(b, q_end);
}

double FlightRun::witness_in_flight(int k, double altitude_m, double heating_w_m2, double alpha_rad) const {
  switch (k) {
    case kPhase: return s_.mode.realigning ? realignment_witness(alpha_rad) : 1.0;
    case kJettison: return s_.mode.shroud_attached ? heating_w_m2 - c_.shroud.jettison_heating_w_m2 : 1.0;
    case kGroundImpact: return altitude_m + 0.01;  // 1 cm below the pad
    default: {
      // The alpha limit's region (thesis §3.2.3): crossing the ceiling either way is an event.
      const double above_ceiling_m = altitude_m - c_.limits.angle_of_attack_ceiling_m;
      return s_.below_alpha_ceiling ? -above_ceiling_m : above_ceiling_m;
    }
  }
}

double FlightRun::witness_value(double t, const FlightStateVector& y, int k) {
  if (k == kThrottle) [[unlikely]] {
    const FlightPoint& p = kinematic_point(t, y);  // the Mach number and q as `witness` reads them
    return throttle_witness(p.mach, p.dynamic_pressure_pa);
  }
  if (k == kPhase && s_.mode.attitude == Attitude::Guided) [[unlikely]] return cutoff_witness(y);
  if (!s_.mode.lifted_off || cached(t, y)) {
    std::array<double, kWitnessCount> g;
    witness<kWitnessCount>(t, y, g);
    return g[k];
  }
  // Only the quantity g_k reads is computed (witness_in_flight ignores the others).
  if (k == kPhase && s_.mode.realigning) return realignment_witness(kinematic_point(t, y).alpha_rad);
  const bool reads_heating = k == kJettison && s_.mode.shroud_attached;
  const bool reads_altitude = k == kGroundImpact || k == kAlphaCeiling;
  return witness_in_flight(k, reads_altitude ? dyn_.altitude_m(y) : kNaN,
                           reads_heating ? dyn_.heating_w_m2(y, s_.mode, s_.cursors) : kNaN, kNaN);
}

void FlightRun::apply(const TimeEvent& e, double pitch_now_rad, double alpha_after_rad) {
  const Vehicle& veh = c_.vehicle;
  FlightMode& mode = s_.mode;
  FlightResult& out = s_.out;
  const double t = s_.t_s;
  switch (e.kind) {
    // An element is dropped at its burnout when another one flies on; the last one's inert mass
    // stays with the payload (the burnout record's mass is what reaches the orbit).
    case TimeEventKind::BoosterBurnout:
      mode.boosters_attached = false;
      if (veh.stage1 || veh.stage2) {
        s_.y[idx::mass] -= veh.boosters->count * veh.boosters->motor.inert_mass_kg;
        out.booster_separation_s = t;
      }
      break;
    case TimeEventKind::Stage1Burnout:
      mode.stage1_burning = false;
      if (veh.stage2 || mode.boosters_attached) {
        s_.y[idx::mass] -= veh.stage1->inert_mass_kg;
        out.stage_separation_s = t;
      }
      break;
    case TimeEventKind::Stage2Ignition:
      mode.stage2_burning = true;
      if (burnout_located(2)) begin_located_burn(2);
      break;
    case TimeEventKind::Stage2Burnout: mode.stage2_burning = false; break;
    case TimeEventKind::ThrottleChange:
      (throttle_change_stage(e.index) == 1 ? mode.stage1_throttle : mode.stage2_throttle) =
          throttle_change_throttle(e.index);
      break;
    case TimeEventKind::PitchEnd:
      if (mode.attitude == Attitude::Guided) break;  // guidance steers: the program's events are over
      if (e.index == 0) {
        mode.pitch_in_launch_plane = false;
        out.primary_pitch_end_s = t;
      }
      if (c_.pitch.realignment_rate_rad_s > 0.0 && alpha_after_rad != 0.0) {
        // Toward the velocity at the realignment rate from delta now, in v_rel's vertical plane,
        // until alpha is 0 (witness kPhase).
        const double rate = c_.pitch.realignment_rate_rad_s;
        mode.start_pitch(t, pitch_now_rad, alpha_after_rad > 0.0 ? -rate : rate);
        mode.realigning = true;
      } else {
        mode.attitude = Attitude::GravityTurn;
      }
      break;
    case TimeEventKind::PitchStart: {
      if (mode.attitude == Attitude::Guided) break;
      const PitchEvent& ev = pitch_events_[e.index];
      mode.start_pitch(t, pitch_now_rad, ev.rate_rad_s);  // delta is continuous at an event start
      if (e.index == 0) out.primary_pitch_start_s = t;
      break;
    }
    case TimeEventKind::TimeLimit: break;
  }
}

int FlightRun::history_event(const TimeEvent& e) const {
  switch (e.kind) {
    // A burnout is a separation where the element is dropped (apply): another one flies on.
    case TimeEventKind::BoosterBurnout: return s_.out.booster_separation_s == e.t_s ? kEventBoosterSeparation : 0;
    case TimeEventKind::Stage1Burnout: return s_.out.stage_separation_s == e.t_s ? kEventStageSeparation : 0;
    case TimeEventKind::Stage2Ignition: return kEventStage2Ignition;
    case TimeEventKind::ThrottleChange: return kEventThrottleChange;
    // A pitch event under guidance is not flown (apply): not marked.
    case TimeEventKind::PitchEnd: return s_.mode.attitude == Attitude::Guided ? 0 : kEventPitchEnd;
    case TimeEventKind::PitchStart: return s_.mode.attitude == Attitude::Guided ? 0 : kEventPitchStart;
    case TimeEventKind::Stage2Burnout:  // the final burnout: the history's last row
    case TimeEventKind::TimeLimit: return 0;
  }
  return 0;
}

bool FlightRun::keeps_rhs_continuous(const TimeEvent& e) {
  // A pitch event starts from delta now (start_pitch), in the plane the body axis lies in: the
  // launch plane from the vertical rise, v_rel's own plane from a gravity turn (body axis = v_rel's
  // direction) or from the pitching before. So the body axis, and with it the thrust and alpha, is
  // continuous there; only its rate jumps (a kink, which the segment end lands on). The primary's
  // end changes the plane (launch azimuth to v_rel's), and a pitch event's end into a gravity turn
  // swings the body axis onto v_rel (alpha jumps to 0); those are discontinuous.
  return e.kind == TimeEventKind::PitchStart || (e.kind == TimeEventKind::PitchEnd && e.index != 0);
}

void FlightRun::start() {  // on a fresh run: s_ is default-constructed
  const Vehicle& veh = c_.vehicle;
  FlightResult& out = s_.out;
  out.glow_kg = veh.glow_kg();
  out.liftoff_time_s = out.primary_pitch_start_s = out.primary_pitch_end_s = kNaN;
  out.booster_separation_s = out.stage_separation_s = out.shroud_jettison_s = kNaN;
  out.guidance_start_s = out.guidance_cutoff_s = kNaN;
  out.status = FlightStatus::Burnout;
  if (c_.guidance.closed_loop()) {
    out.guidance_status = GuidanceStatus::NotEngaged;
    if (c_.guidance.start == GuidanceStart::Time) s_.guidance.next_cycle_s = c_.guidance.start_s;
  }

  FlightMode& mode = s_.mode;
  mode.boosters_attached = veh.boosters.has_value();
  mode.stage1_burning = veh.stage1.has_value();
  mode.stage2_burning = veh.stage2 && veh.stage2_ignition_s() <= 0.0;  // none (NaN) after a located stage 1
  mode.shroud_attached = veh.shroud_mass_kg > 0;

  const EciState start = start_state(c_);
  s_.start_r_m = start.r;
  s_.y.segment<3>(idx::r) = start.r;
  s_.y.segment<3>(idx::v) = start.v;
  s_.y[idx::mass] = out.glow_kg;
  const double t = s_.t_s = 0.0;
  const FlightStateVector& y = s_.y;
  s_.below_alpha_ceiling = point(t, y).altitude_m < c_.limits.angle_of_attack_ceiling_m;
  out.stage1_dry_before_boosters =  // a located stage 1's at its burnout (apply_located_burnout)
      veh.boosters && veh.stage1 && veh.stage1->burn_time_s() < veh.boosters->burn_time_s();
  if (mode.stage1_burning && burnout_located(1)) {
    begin_located_burn(1);
  } else if (mode.stage2_burning && burnout_located(2)) {
    begin_located_burn(2);
  }
  // Thrust over apparent weight on the pad at ignition (NaN for a flight that starts in the air).
  const double thrust_n = point(t, y).thrust_n;
  out.liftoff_thrust_to_weight =
      c_.initial_state ? kNaN : thrust_n / (thrust_n + dyn_.pad_weight_minus_thrust_n(point(t, y)));
  if (c_.initial_state) {
    // In the air from t = 0: no pad, no lift-off event (liftoff_time_s stays NaN).
    mode.lifted_off = true;
    mode.attitude = Attitude::GravityTurn;
    mode.pitch_in_launch_plane = false;
    set_mode_changed();
  } else if (dyn_.pad_weight_minus_thrust_n(point(t, y)) <= 0.0) {
    mode.lifted_off = true;
    out.liftoff_time_s = 0.0;
    s_.history_events |= kEventLiftoff;
    set_mode_changed();
  }
  if (history_) s_.next_sample_t_s = 0.0;
  sample(t, y);
  if (history_) s_.next_sample_t_s = history_->interval_s;
}

void FlightRun::apply_state_event(int event) {
  if (event == kAlphaCeiling) {  // no change of the dynamics: only the alpha limit's region
    s_.below_alpha_ceiling = !s_.below_alpha_ceiling;
    s_.extremes.break_continuity();
    return;
  }
  sample(s_.t_s, s_.y);
  if (event == kThrottle) {
    const FlightPoint& p = point(s_.t_s, s_.y);
    const double mach = p.mach, q_pa = p.dynamic_pressure_pa;
    const bool started = !s_.burn.inside;
    apply_throttle_change();
    // An end already passed at the located start: a window narrower than the location's tolerance.
    if (started && throttle_witness(mach, q_pa) < 0.0) apply_throttle_change();
    apply_due_throttle_changes(mach, q_pa);
  } else if (event == kPhase && s_.mode.attitude == Attitude::Guided) {  // the target speed
    cut_off();
  } else if (event == kPhase && !s_.mode.lifted_off) {
    s_.mode.lifted_off = true;
    s_.out.liftoff_time_s = s_.t_s;
    s_.history_events |= kEventLiftoff;
  } else if (event == kPhase) {  // realigned: alpha is 0, the gravity turn goes on from here
    s_.mode.attitude = Attitude::GravityTurn;
    s_.mode.realigning = false;
    s_.history_events |= kEventRealigned;
  } else if (event == kJettison) {
    s_.history_events |= kEventShroudJettison;
    s_.mode.shroud_attached = false;
    s_.y[idx::mass] -= c_.vehicle.shroud_mass_kg;
    s_.out.shroud_jettison_s = s_.t_s;
  } else {
    s_.out.status = FlightStatus::GroundImpact;
    s_.done = true;
  }
  set_mode_changed();
  sample(s_.t_s, s_.y);
}

void FlightRun::apply_time_events() {
  const double t = s_.t_s;
  sample(t, s_.y);
  // delta before the events of this instant (a pitch event starts from it); only a pitch start
  // needs it, so it is not computed at the many thrust-curve breakpoints.
  bool pitch_starts = false, realigns = false;  // events are sorted by time: only this instant's are looked at
  for (std::size_t i = s_.next_event; i < events_.size() && events_[i].t_s <= t; ++i) {
    pitch_starts = pitch_starts || events_[i].kind == TimeEventKind::PitchStart;
    realigns = realigns || (events_[i].kind == TimeEventKind::PitchEnd && c_.pitch.realignment_rate_rad_s > 0.0);
  }
  const double pitch_now = pitch_starts || realigns ? pitch_angle_rad(point(t, s_.y)) : kNaN;
  // A pitch event's end leaves the body axis at delta in v_air's own vertical plane: alpha is
  // delta minus the air-relative flight-path angle.
  const double alpha_after = realigns ? pitch_now - air_path_angle_rad(point(t, s_.y)) : kNaN;
  bool applied = false, rhs_continuous = true;
  if (s_.burn.burnout_s <= t) {  // before the instant's time events, as a burnout time event is
    if (!s_.mode.lifted_off) {
      s_.out.status = FlightStatus::NoLiftoff;
      s_.done = true;
      return;
    }
    apply_located_burnout();
    applied = true;
    rhs_continuous = false;
  }
  while (s_.next_event < events_.size() && events_[s_.next_event].t_s <= t) {
    const TimeEvent& e = events_[s_.next_event++];
    if (!s_.mode.lifted_off) {
      s_.out.status = e.kind == TimeEventKind::PitchStart ? FlightStatus::PitchBeforeLiftoff
                                                          : FlightStatus::NoLiftoff;
      s_.done = true;
      return;
    }
    if (e.kind == TimeEventKind::TimeLimit) {
      s_.out.status = FlightStatus::TimeLimit;
      s_.done = true;
      return;
    }
    apply(e, pitch_now, alpha_after);
    if (history_) s_.history_events |= history_event(e);
    applied = true;
    rhs_continuous = rhs_continuous && keeps_rhs_continuous(e);
  }
  const Vehicle& veh = c_.vehicle;
  // (A stage 2 after a located stage 1 ignites at its burnout: its ignition is NaN here.)
  const bool propulsion_left = s_.mode.boosters_attached || s_.mode.stage1_burning ||
                               s_.mode.stage2_burning || (veh.stage2 && t < veh.stage2_ignition_s());
  if (!propulsion_left && located_burnouts_) end_until_burnout_pitch();
  if (applied) {
    if (rhs_continuous && s_.mode.attitude == Attitude::Pitching) {
      set_rates_changed();
    } else {
      set_mode_changed();
    }
  }
  if (!propulsion_left) s_.done = true;  // final burnout
  sample(t, s_.y);
}

bool FlightRun::begin_step(double t0_s, double h_s) {
  s_.step_boosters.reset();
  if (s_.mode.boosters_attached) s_.step_boosters = dyn_.booster_curve()->over_step(t0_s, h_s, s_.cursors.booster);
  return !s_.step_boosters;
}

double FlightRun::mach_knot_stop(double t, double t_limit, double rtol) {
  if (!s_.mode.lifted_off) return t_limit;
  const Aerodynamics& aero = c_.aerodynamics;
  // CL = CL_alpha(M) alpha [deg]: its kinks scale with alpha, which the pitch events make. Without
  // knots to land on (a constant or knot-free table) the Mach rate is not needed at all; the track
  // is reset at every mode change, so skipping it here changes no later prediction.
  const bool lift_knots = (s_.mode.attitude == Attitude::Pitching || s_.mode.attitude == Attitude::Guided) &&
                          !aero.lift_slope_knots().empty();
  if (aero.drag_knots().empty() && !lift_knots) return t_limit;
  MachTrack& track = s_.mach_track;
  if (t != track.t_s) {
    // A new step start: the point there is the integrator's k1, cached (a step starts where the
    // last one ended, or where the segment's first derivative was evaluated).
    const FlightPoint& p = s_.cache;
    if (!(s_.cache_valid && s_.cache_t_s == t)) return t_limit;
    if (!(p.air.speed_of_sound_m_s > 0.0) || !(p.airspeed_m_s > kMovingSpeed_m_s)) return t_limit;
    track.previous_t_s = track.t_s, track.previous_mach = track.mach;
    track.t_s = t, track.mach = p.mach;
    track.rate_1_s = dyn_.mach_rate_1_s(p, s_.cursors);
    // The parabola M + rate tau + curvature tau^2 through the step start before: the Mach number
    // of a climbing, accelerating flight bends up, and a prediction from the rate alone ends the
    // steps past the knots they aim at, which fails their error tests.
    const double since_s = t - track.previous_t_s;  // NaN after an event
    track.curvature_1_s2 =
        since_s > 0.0 ? (track.previous_mach - p.mach + track.rate_1_s * since_s) / (since_s * since_s) : 0.0;
    track.kink_m_s3 = std::abs(track.rate_1_s) * p.dynamic_pressure_pa * p.reference_area_m2 * p.inverse_mass_1_kg;
    track.speed_m_s = p.v.norm();
    track.abs_alpha_deg = std::abs(p.alpha_rad) * units::kDegPerRad;
  }
  const double rate = track.rate_1_s, curvature = track.curvature_1_s2, mach = track.mach;
  if (rate == 0.0 && curvature == 0.0) return t_limit;
  const double h_s = t_limit - t;
  // The Mach numbers the step would pass (the parabola's ends and its vertex inside the step); only
  // the knots among them are looked at (most steps pass none).
  const auto mach_at = [&](double tau_s) { return mach + tau_s * (rate + tau_s * curvature); };
  double mach_low = std::min(mach, mach_at(h_s)), mach_high = std::max(mach, mach_at(h_s));
  const double vertex_s = curvature != 0.0 ? -rate / (2.0 * curvature) : kNaN;
  if (vertex_s > 0.0 && vertex_s < h_s) {
    mach_low = std::min(mach_low, mach_at(vertex_s)), mach_high = std::max(mach_high, mach_at(vertex_s));
  }
  // The kink J = |slope change| x kink_m_s3 matters when J h^2 / 8 reaches
  // kKnotLandingFactor (atol + rtol |v|).
  const double allowed_m_s = c_.integrator.velocity_tolerance_m_s + rtol * track.speed_m_s;
  const double kink_scale = track.kink_m_s3 * h_s * h_s / (8.0 * kKnotLandingFactor * allowed_m_s);
  double stop = t_limit;
  const auto scan = [&](const std::vector<MachKnot>& knots, double coefficient_scale) {
    const auto below = [](const MachKnot& k, double m) { return k.mach < m; };
    for (auto k = std::lower_bound(knots.begin(), knots.end(), mach_low, below);
         k != knots.end() && k->mach <= mach_high; ++k) {
      const double dt_s = first_positive_root(curvature, rate, mach - k->mach);
      if (!(dt_s > kKnotLeadFraction * h_s && t + dt_s < stop)) continue;
      if (std::abs(k->slope_change) * coefficient_scale * kink_scale >= 1.0) stop = t + dt_s;
    }
  };
  scan(aero.drag_knots(), 1.0);
  if (lift_knots) scan(aero.lift_slope_knots(), track.abs_alpha_deg);
  return stop;
}

bool FlightRun::fly_on(bool pause_after_step, double pause_before_events_at_s) {
  while (!s_.done) {
    // A located burnout (+infinity for none) is landed on as the time events are.
    const double t_target =
        std::min(std::min(events_[s_.next_event].t_s, s_.guidance.next_cycle_s), s_.burn.burnout_s);
    if (!s_.inside_segment) {
      // The integrator evaluates the start point anyway (cached): keep it where the tracker will
      // need it after the first step (whose end point then holds the cache).
      s_.segment_start_t_s = s_.extremes.continuous() ? kNaN : s_.t_s;
      if (!s_.extremes.continuous()) {
        s_.segment_start = point(s_.t_s, s_.y);
        s_.segment_start_rates = cache_rates();  // the tracker's rate there (and the witness slopes')
      }
    }
    s_.inside_segment = false;
    ode::SegmentResult<kWitnessCount> seg;
    if (located_burnouts_) [[unlikely]] {
      const auto throttled = fly_segment<kWitnessCountWithThrottle>(t_target, pause_after_step);
      seg.end = throttled.end, seg.event = throttled.event;
    } else {
      seg = fly_segment<kWitnessCount>(t_target, pause_after_step);
    }
    switch (seg.end) {
      case ode::SegmentEnd::NonFinite:
        s_.out.status = FlightStatus::NonFinite;
        s_.done = true;
        continue;
      case ode::SegmentEnd::StepFailure:
        s_.out.status = FlightStatus::IntegratorFailure;
        s_.done = true;
        continue;
      case ode::SegmentEnd::StateEvent:
        apply_state_event(seg.event);
        engage_guidance_if_due();
        continue;
      case ode::SegmentEnd::Paused: s_.inside_segment = true; return true;
      case ode::SegmentEnd::ReachedEnd: break;
    }
    if (s_.t_s >= pause_before_events_at_s) {
      // Flying on integrates the empty segment to this instant and applies its events, with no
      // segment-start bookkeeping before them (as when they are applied now).
      s_.inside_segment = true;
      return true;
    }
    if (events_[s_.next_event].t_s <= s_.t_s || s_.burn.burnout_s <= s_.t_s) {
      apply_time_events();
      engage_guidance_if_due();
    }
    if (!s_.done && s_.guidance.next_cycle_s <= s_.t_s) guidance_cycle();
  }
  return false;
}

FlightResult FlightRun::run() {
  start();
  fly_on();
  return finish();
}

FlightResult FlightRun::finish() {
  const double t = s_.t_s;
  const FlightStateVector& y = s_.y;
  FlightResult out = s_.out;
  out.rhs_evaluations = s_.stepper.rhs_evaluations;
  out.steps = s_.stepper.accepted_steps;
  const FlightPoint& p = point(t, y);
  const FlightSample s = make_sample(p, y, s_.mode, c_.planet, s_.start_r_m);
  out.time_s = t;
  out.altitude_m = s.altitude_m;
  out.latitude_rad = s.latitude_rad;
  out.geodetic_altitude_m = s.geodetic_altitude_m;
  out.geodetic_latitude_rad = s.geodetic_latitude_rad;
  out.longitude_rad = s.longitude_rad;
  out.relative_speed_m_s = s.relative_speed_m_s;
  out.inertial_speed_m_s = s.inertial_speed_m_s;
  out.relative_fpa_rad = s.relative_fpa_rad;
  out.inertial_fpa_rad = s.inertial_fpa_rad;
  out.relative_azimuth_rad = s.relative_azimuth_rad;
  out.mass_kg = p.mass_kg;
  if (s_.guidance.engaged && out.guidance_status == GuidanceStatus::NotEngaged) {
    // Engaged without a cutoff: to final burnout (too little dV), or ended otherwise.
    out.guidance_status = out.status == FlightStatus::Burnout ? GuidanceStatus::Depleted : GuidanceStatus::Interrupted;
  }
  // What is left above the final dry mass: payload, the last element's inert mass, the shroud if
  // still on (every other element is dropped at its burnout by then).
  out.propellant_remaining_kg =
      out.status == FlightStatus::Burnout
          ? p.mass_kg - (c_.vehicle.payload_mass_kg + c_.vehicle.final_stage_inert_mass_kg() +
                         (s_.mode.shroud_attached ? c_.vehicle.shroud_mass_kg : 0.0))
          : kNaN;
  if (out.guidance_status == GuidanceStatus::Depleted) out.propellant_remaining_kg = -guidance_shortfall_kg(p);

  const double gm = c_.planet.gm_m3_s2();
  const OrbitElements el = orbit_elements(p.r, p.v, gm);
  const double req = c_.planet.constants().equatorial_radius_m;
  out.semi_major_axis_m = el.semi_major_axis_m;
  out.eccentricity = el.eccentricity;
  out.inclination_rad = el.inclination_rad;
  out.perigee_altitude_m = el.periapsis_radius_m - req;
  out.apogee_altitude_m = el.apoapsis_radius_m - req;

  const StepMaxima<kExtremeCount>& extremes = s_.extremes;
  out.max_dynamic_pressure_pa = extremes.value(kMaxQ);
  out.max_dynamic_pressure_time_s = extremes.time(kMaxQ);
  out.max_alpha_rad = extremes.value(kMaxAlpha);
  out.max_alpha_time_s = extremes.time(kMaxAlpha);
  out.max_q_alpha_pa_rad = extremes.value(kMaxQAlpha);
  out.max_q_alpha_time_s = extremes.time(kMaxQAlpha);
  out.max_heating_w_m2 = extremes.value(kMaxHeating);
  out.max_heating_time_s = extremes.time(kMaxHeating);
  s_.axial_peak.finish([this](const AxialStep& st, double t) { return axial_inside(st.dense, st.mode, st.cursors, t); });
  out.max_axial_acceleration_g = s_.axial_peak.value();
  out.max_axial_acceleration_time_s = s_.axial_peak.time();

  const StructuralLimits& lim = c_.limits;
  out.dynamic_pressure_margin_pa = lim.max_dynamic_pressure_pa - out.max_dynamic_pressure_pa;
  out.alpha_margin_rad = lim.max_angle_of_attack_rad - out.max_alpha_rad;
  out.q_alpha_margin_pa_rad = lim.max_q_alpha_pa_rad - out.max_q_alpha_pa_rad;
  out.dynamic_pressure_ok = out.dynamic_pressure_margin_pa >= 0;
  out.alpha_ok = out.alpha_margin_rad >= 0;
  out.q_alpha_ok = out.q_alpha_margin_pa_rad >= 0;
  out.axial_acceleration_margin_g =
      lim.max_axial_acceleration_g.value_or(std::numeric_limits<double>::infinity()) - out.max_axial_acceleration_g;
  out.axial_acceleration_ok = out.axial_acceleration_margin_g >= 0;

  // Target (thesis §2.5.1): altitude, circular speed at the target altitude, zero inertial FPA.
  const double r_target = target_radius_m(p.r);
  out.target_altitude_m = c_.target.altitude_m;
  out.target_speed_m_s = circular_speed_m_s(gm, r_target);
  out.altitude_miss_m = out.altitude_m - out.target_altitude_m;
  out.speed_miss_m_s = out.inertial_speed_m_s - out.target_speed_m_s;
  out.fpa_miss_rad = out.inertial_fpa_rad;
  const TargetMiss miss{out.altitude_miss_m, out.target_altitude_m, out.speed_miss_m_s,
                        out.target_speed_m_s, out.fpa_miss_rad};
  out.normalized_miss = normalized_miss(miss, c_.tolerances);
  out.target_class = classify_target(miss, out.status, c_.tolerances);
  out.worst_miss_fraction = worst_miss_fraction(miss, c_.tolerances);
  out.success_at_tolerance_edge =
      out.target_class == TargetClass::Success && out.worst_miss_fraction > kToleranceEdgeFraction;

  // Velocity budget (thesis Eq. 4.13–4.14). Along the Earth-relative velocity,
  //   dV/dt = T cos(alpha)/m - D/m + g . v_hat + (centrifugal) . v_hat   (lift, Coriolis: normal),
  // so  dV_prop = V_rel + steering + drag + gravity - centrifugal gain.  Writing V_rel = V_inertial +
  // (V_rel - V_inertial), the Earth-rotation term that closes the budget exactly is
  //   rotation = (V_rel - V_inertial) - centrifugal gain   (negative for an eastward launch).
  out.dv_propellant_m_s = y[idx::dv_prop];
  out.dv_steering_m_s = y[idx::dv_steer];
  out.dv_drag_m_s = y[idx::dv_drag];
  out.dv_gravity_m_s = y[idx::dv_gravity];
  out.dv_rotation_m_s = (out.relative_speed_m_s - out.inertial_speed_m_s) - y[idx::dv_centrifugal];
  out.dv_orbit_m_s = out.target_speed_m_s;
  out.dv_required_m_s = out.dv_orbit_m_s + out.dv_steering_m_s + out.dv_drag_m_s +
                        out.dv_gravity_m_s + out.dv_rotation_m_s;
  return out;
}

}  // namespace detail

Eigen::Vector3d pad_position(const FlightConfig& c) {
  const double lat = c.site.geocentric_latitude_rad, lon = c.site.longitude_rad;
  const double r0 = c.planet.surface_radius_m(std::sin(lat)) + c.site.altitude_m;
  return r0 * Eigen::Vector3d(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
}

EciState start_state(const FlightConfig& c) {
  if (c.initial_state) return eci_state(*c.initial_state, c.planet);
  const Eigen::Vector3d r0 = pad_position(c);
  return {r0, c.planet.angular_velocity().cross(r0)};
}

FlightResult fly(const FlightConfig& config, FlightHistory* history) {
  config.validate();
  detail::FlightRun run(config, history);
  return run.run();
}

}  // namespace theo
