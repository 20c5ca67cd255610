#include "engine/flight/flight.hpp"

#include <algorithm>
#include <cmath>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/models/orbit_elements.hpp"
#include "engine/integrators/step_maxima.hpp"
#include "engine/flight/target_check.hpp"

namespace theo {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Time events in the order they are applied when simultaneous. (Thrust-curve breakpoints are
/// not events: nothing changes there; they are the integrator's stops, FlightRun::breakpoints_s_.)
enum class TimeEventKind : int {
  BoosterBurnout, Stage1Burnout, Stage2Ignition, Stage2Burnout, PitchEnd, PitchStart, TimeLimit,
};
struct TimeEvent {
  double t_s;
  TimeEventKind kind;
  int index;
};

enum Witness : int { kLiftoff = 0, kJettison = 1, kGroundImpact = 2, kAlphaCeiling = 3, kWitnessCount = 4 };

/// The quantities whose maxima the flight reports, in StepMaxima order.
enum Extreme : int { kMaxQ = 0, kMaxAlpha = 1, kMaxQAlpha = 2, kMaxHeating = 3, kExtremeCount = 4 };

/// Mutable state of one flight plus the callbacks the integrator needs.
class FlightRun {
 public:
  FlightRun(const FlightConfig& c, FlightHistory* history)
      : c_(c), dyn_(c), history_(history),
        pitch_events_(c.initial_state ? std::vector<PitchEvent>{}
                                      : c.pitch.events(c.vehicle.final_burnout_s())),
        breakpoints_s_(booster_breakpoints_s(c.vehicle)) {}

  FlightResult run();

 private:
  /// The point at (t, y), cached: the integrator asks for each point several times (right-hand
  /// side, witnesses, extremes).
  const FlightPoint& point(double t, const FlightStateVector& y) {
    if (!cached(t, y)) {
      dyn_.evaluate(t, y, mode_, cursors_, cache_);
      cache_t_ = t;
      cache_y_ = y.head<idx::fed_back>();
      cache_valid_ = true;
    }
    return cache_;
  }
  /// The point at (t, y) for a reader of what `evaluate_kinematics` fills only (witnesses after
  /// lift-off, the extremum search): the cached point if it is this one, else a kinematics-only
  /// evaluation into scratch_, which is not cached (the next right-hand side is elsewhere).
  const FlightPoint& kinematic_point(double t, const FlightStateVector& y) {
    if (cached(t, y)) return cache_;
    dyn_.evaluate_kinematics(t, y, mode_, cursors_, scratch_);
    return scratch_;
  }
  /// The cache holds the point at (t, y). A point depends on t and the fed-back components only
  /// (r, v, mass: the budget quadratures are never read), so only they are compared, bit for
  /// bit, as one OR of their XORs (a branch per component was 2.6 % of all instructions, a
  /// memcmp call 1.8 %); values equal but differently signed zeros only miss.
  bool cached(double t, const FlightStateVector& y) const {
    if (!(cache_valid_ && t == cache_t_)) return false;
    std::uint64_t differing_bits = 0;
    for (int i = 0; i < idx::fed_back; ++i) {
      differing_bits |= std::bit_cast<std::uint64_t>(y[i]) ^ std::bit_cast<std::uint64_t>(cache_y_[i]);
    }
    return differing_bits == 0;
  }
  /// The right-hand side changed discontinuously: drop the cached point and derivative.
  void set_mode_changed() {
    ++mode_version_;
    cache_valid_ = false;
    stepper_.derivative_valid = false;
    extremes_.break_continuity();
  }
  /// The boosters' thrust-curve breakpoints inside their burn, in mission time [s], ascending.
  static std::vector<double> booster_breakpoints_s(const Vehicle& veh);
  std::vector<TimeEvent> time_events() const;
  void sample(double t, const FlightStateVector& y);
  StepMaxima<kExtremeCount>::Values limit_quantities(const FlightPoint& p) const;
  /// d/dt of limit_quantities at a full point (one filled by `evaluate`).
  StepMaxima<kExtremeCount>::Values limit_rates(const FlightPoint& p);
  void track_extremes(const ode::DenseStep<kStateSize>& d, const FlightStateVector& y_end);
  void apply(const TimeEvent& e, double t, FlightStateVector& y, double pitch_now_rad,
             FlightResult& out);
  void finish(double t, const FlightStateVector& y, FlightResult& out);

  const FlightConfig& c_;
  FlightDynamics dyn_;
  FlightHistory* history_;
  /// Primary first, in time order; an `until_burnout` event ends at this vehicle's final burnout.
  const std::vector<PitchEvent> pitch_events_;
  /// Steps end exactly on these (f's time derivative jumps there), within one integration
  /// segment: the right-hand side and the mode stay as they are.
  const std::vector<double> breakpoints_s_;
  std::size_t next_breakpoint_row_ = 0;  ///< the first breakpoint the history has no row for yet
  FlightMode mode_;
  FlightCursors cursors_;
  FlightPoint cache_;
  double cache_t_ = 0;
  ode::Vec<idx::fed_back> cache_y_;  ///< the fed-back components of the cached point's state
  bool cache_valid_ = false;
  ode::StepperState<kStateSize> stepper_;
  StepMaxima<kExtremeCount> extremes_;
  FlightPoint scratch_;             ///< off-cache kinematics-only evaluations (kinematic_point)
  bool below_alpha_ceiling_ = true; ///< the alpha limit applies (changed only at the located crossing)
  /// Start of the current integration segment [s] and its full point, kept where the tracker
  /// evaluates that start afresh (after an event instant); NaN otherwise.
  double segment_start_t_ = kNaN;
  FlightPoint segment_start_;
  double next_sample_t_ = 0;
  int mode_version_ = 0;            ///< counts discrete changes, so each instant is sampled once per mode
  int sampled_mode_version_ = -1;   ///< mode_version_ of the last sample
};

std::vector<double> FlightRun::booster_breakpoints_s(const Vehicle& veh) {
  if (!veh.boosters) return {};
  std::vector<double> t = veh.boosters->breakpoints_s();
  const double t_end = veh.boosters->burn_time_s();
  std::erase_if(t, [&](double x) { return !(x > 0 && x < t_end); });
  return t;
}

std::vector<TimeEvent> FlightRun::time_events() const {
  const Vehicle& veh = c_.vehicle;
  // Every event below: one allocation instead of the growth steps (booster, 4 stage, time limit).
  constexpr std::size_t kNonPitchEvents = 6;
  std::vector<TimeEvent> ev;
  ev.reserve(kNonPitchEvents + 2 * pitch_events_.size());
  if (veh.boosters) ev.push_back({veh.boosters->burn_time_s(), TimeEventKind::BoosterBurnout, 0});
  if (veh.stage1) ev.push_back({veh.stage1->burn_time_s(), TimeEventKind::Stage1Burnout, 0});
  if (veh.stage2) {
    const double t_ign = veh.stage2_ignition_s();
    if (t_ign > 0) ev.push_back({t_ign, TimeEventKind::Stage2Ignition, 0});
    ev.push_back({t_ign + veh.stage2->burn_time_s(), TimeEventKind::Stage2Burnout, 0});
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

void FlightRun::sample(double t, const FlightStateVector& y) {
  if (!history_) return;
  // One sample per instant and mode: a discontinuity gives exactly two rows (before, after).
  if (!history_->samples.empty() && history_->samples.back().time_s == t &&
      sampled_mode_version_ == mode_version_) {
    return;
  }
  sampled_mode_version_ = mode_version_;
  const FlightPoint& p = point(t, y);
  history_->samples.push_back(make_sample(p, y, mode_, c_.planet));
}

StepMaxima<kExtremeCount>::Values FlightRun::limit_quantities(const FlightPoint& p) const {
  const double abs_alpha = std::abs(p.alpha_rad);
  return {p.dynamic_pressure_pa, below_alpha_ceiling_ ? abs_alpha : 0.0, p.dynamic_pressure_pa * abs_alpha,
          p.heating_w_m2};
}

StepMaxima<kExtremeCount>::Values FlightRun::limit_rates(const FlightPoint& p) {
  const KinematicRates r = dyn_.kinematic_rates(p, mode_, cursors_);
  const double abs_alpha = std::abs(p.alpha_rad);
  return {r.dynamic_pressure_pa_s, below_alpha_ceiling_ ? r.abs_alpha_rad_s : 0.0,
          r.dynamic_pressure_pa_s * abs_alpha + p.dynamic_pressure_pa * r.abs_alpha_rad_s,
          r.heating_w_m2_s};
}

void FlightRun::track_extremes(const ode::DenseStep<kStateSize>& d, const FlightStateVector& y_end) {
  if (!mode_.lifted_off) return;
  // The mode is constant on the step, so every evaluation below is the one-sided limit from inside.
  // The end rates come in closed form from the full points there: the cached one at the end, the
  // segment's first at a start the tracker evaluates afresh.
  extremes_.add_step(
      d.t_begin, d.t_end,
      [&](double t) {
        if (t == d.t_end) return limit_quantities(point(t, y_end));
        if (t == segment_start_t_) return limit_quantities(segment_start_);
        return limit_quantities(kinematic_point(t, d.at(t)));
      },
      [&](double t, const StepMaxima<kExtremeCount>::Values&, double) {
        return limit_rates(t == d.t_end ? point(t, y_end) : segment_start_);
      });
}

void FlightRun::apply(const TimeEvent& e, double t, FlightStateVector& y, double pitch_now_rad,
                      FlightResult& out) {
  const Vehicle& veh = c_.vehicle;
  switch (e.kind) {
    case TimeEventKind::BoosterBurnout:
      mode_.boosters_attached = false;
      y[idx::mass] -= veh.boosters->count * veh.boosters->motor.inert_mass_kg;
      out.booster_separation_s = t;
      break;
    case TimeEventKind::Stage1Burnout:
      mode_.stage1_burning = false;
      y[idx::mass] -= veh.stage1->inert_mass_kg;
      out.stage_separation_s = t;
      break;
    case TimeEventKind::Stage2Ignition: mode_.stage2_burning = true; break;
    case TimeEventKind::Stage2Burnout: mode_.stage2_burning = false; break;
    case TimeEventKind::PitchEnd:
      mode_.attitude = Attitude::GravityTurn;
      if (e.index == 0) {
        mode_.pitch_in_launch_plane = false;
        out.primary_pitch_end_s = t;
      }
      break;
    case TimeEventKind::PitchStart: {
      const PitchEvent& ev = pitch_events_[e.index];
      mode_.start_pitch(t, pitch_now_rad, ev.rate_rad_s);  // delta is continuous at an event start
      if (e.index == 0) out.primary_pitch_start_s = t;
      break;
    }
    case TimeEventKind::TimeLimit: break;
  }
  set_mode_changed();
}

FlightResult FlightRun::run() {
  const Vehicle& veh = c_.vehicle;
  FlightResult out;
  out.glow_kg = veh.glow_kg();
  out.liftoff_time_s = out.primary_pitch_start_s = out.primary_pitch_end_s = kNaN;
  out.booster_separation_s = out.stage_separation_s = out.shroud_jettison_s = kNaN;
  extremes_ = StepMaxima<kExtremeCount>{};

  mode_.boosters_attached = veh.boosters.has_value();
  mode_.stage1_burning = veh.stage1.has_value();
  mode_.stage2_burning = veh.stage2 && !(veh.stage2_ignition_s() > 0);
  mode_.shroud_attached = veh.shroud_mass_kg > 0;

  FlightStateVector y = FlightStateVector::Zero();
  const EciState start = start_state(c_);
  y.segment<3>(idx::r) = start.r;
  y.segment<3>(idx::v) = start.v;
  y[idx::mass] = out.glow_kg;
  double t = 0.0;
  below_alpha_ceiling_ = point(t, y).altitude_m < c_.limits.angle_of_attack_ceiling_m;
  out.stage1_dry_before_boosters =
      veh.boosters && veh.stage1 && veh.stage1->burn_time_s() < veh.boosters->burn_time_s();
  // Thrust over apparent weight on the pad at ignition (NaN for a flight that starts in the air).
  const double thrust_n = point(t, y).thrust_n;
  out.liftoff_thrust_to_weight =
      c_.initial_state ? kNaN : thrust_n / (thrust_n + dyn_.pad_weight_minus_thrust_n(point(t, y)));
  if (c_.initial_state) {
    // In the air from t = 0: no pad, no lift-off event (liftoff_time_s stays NaN).
    mode_.lifted_off = true;
    mode_.attitude = Attitude::GravityTurn;
    mode_.pitch_in_launch_plane = false;
    set_mode_changed();
  } else if (dyn_.pad_weight_minus_thrust_n(point(t, y)) <= 0.0) {
    mode_.lifted_off = true;
    out.liftoff_time_s = 0.0;
    set_mode_changed();
  }
  if (history_) next_sample_t_ = 0.0;
  sample(t, y);
  if (history_) next_sample_t_ = history_->interval_s;

  const IntegratorOptions& opt = c_.integrator;
  ode::ErrorControl<kStateSize, idx::fed_back> ec;  // the budget quadratures ride along uncontrolled
  ec.rtol = opt.relative_tolerance;
  ec.atol.segment<3>(idx::r).setConstant(opt.position_tolerance_m);
  ec.atol.segment<3>(idx::v).setConstant(opt.velocity_tolerance_m_s);
  ec.atol[idx::mass] = opt.mass_tolerance_kg;
  ode::StepperState<kStateSize>& st = stepper_;

  auto rhs = [this](double tt, const FlightStateVector& yy, FlightStateVector& dydt) {
    dyn_.derivative(point(tt, yy), mode_, dydt);
  };
  auto witness = [this](double tt, const FlightStateVector& yy, std::array<double, kWitnessCount>& g) {
    // Before lift-off the pad balance needs thrust and gravity; after it, every witness reads
    // kinematic quantities only (heating, altitude), so event location costs no forces.
    const FlightPoint& p = mode_.lifted_off ? kinematic_point(tt, yy) : point(tt, yy);
    g[kLiftoff] = mode_.lifted_off ? 1.0 : dyn_.pad_weight_minus_thrust_n(p);
    g[kJettison] = (mode_.lifted_off && mode_.shroud_attached)
                       ? p.heating_w_m2 - c_.shroud_jettison_heating_w_m2 : 1.0;
    g[kGroundImpact] = mode_.lifted_off ? p.altitude_m + 0.01 : 1.0;  // 1 cm below the pad
    // The alpha limit's region (thesis §3.2.3): crossing the ceiling either way is an event.
    const double above_ceiling_m = p.altitude_m - c_.limits.angle_of_attack_ceiling_m;
    g[kAlphaCeiling] = below_alpha_ceiling_ ? -above_ceiling_m : above_ceiling_m;
  };
  auto on_step = [this](const ode::DenseStep<kStateSize>& d) {
    if (history_) {
      while (next_sample_t_ <= d.t_end) {
        if (next_sample_t_ > d.t_begin) sample(next_sample_t_, d.at(next_sample_t_));
        next_sample_t_ += history_->interval_s;
      }
    }
    const bool whole_step = d.t_end == d.t0 + d.h;
    const FlightStateVector& y_end = whole_step ? d.y1 : d.at(d.t_end);
    if (history_) {  // a row at each breakpoint, as at every event instant
      for (; next_breakpoint_row_ < breakpoints_s_.size() && breakpoints_s_[next_breakpoint_row_] <= d.t_end;
           ++next_breakpoint_row_) {
        if (breakpoints_s_[next_breakpoint_row_] == d.t_end) sample(d.t_end, y_end);
      }
    }
    track_extremes(d, y_end);
  };

  const std::vector<TimeEvent> events = time_events();
  std::size_t next = 0;
  out.status = FlightStatus::Burnout;
  bool done = false;
  while (!done) {
    const double t_target = events[next].t_s;
    // The integrator evaluates the start point anyway (cached): keep it where the tracker will
    // need it after the first step (whose end point then holds the cache).
    segment_start_t_ = extremes_.continuous() ? kNaN : t;
    if (!extremes_.continuous()) segment_start_ = point(t, y);
    const auto seg = ode::integrate_segment<kStateSize, kWitnessCount>(rhs, witness, on_step, t, y,
                                                                       t_target, opt, ec, st, breakpoints_s_);
    switch (seg.end) {
      case ode::SegmentEnd::NonFinite: out.status = FlightStatus::NonFinite; done = true; continue;
      case ode::SegmentEnd::StepFailure:
        out.status = FlightStatus::IntegratorFailure;
        done = true;
        continue;
      case ode::SegmentEnd::StateEvent:
        if (seg.event == kAlphaCeiling) {  // no change of the dynamics: only the alpha limit's region
          below_alpha_ceiling_ = !below_alpha_ceiling_;
          extremes_.break_continuity();
          continue;
        }
        sample(t, y);
        if (seg.event == kLiftoff) {
          mode_.lifted_off = true;
          out.liftoff_time_s = t;
        } else if (seg.event == kJettison) {
          mode_.shroud_attached = false;
          y[idx::mass] -= veh.shroud_mass_kg;
          out.shroud_jettison_s = t;
        } else {
          out.status = FlightStatus::GroundImpact;
          done = true;
        }
        set_mode_changed();
        sample(t, y);
        continue;
      case ode::SegmentEnd::ReachedEnd: break;
    }
    // Apply every time event at this instant, in kind order.
    sample(t, y);
    // delta before the events of this instant (a pitch event starts from it); only a pitch start
    // needs it, so it is not computed at the many thrust-curve breakpoints.
    bool pitch_starts = false;  // events are sorted by time: only this instant's are looked at
    for (std::size_t i = next; i < events.size() && events[i].t_s <= t; ++i) {
      pitch_starts = pitch_starts || events[i].kind == TimeEventKind::PitchStart;
    }
    const double pitch_now = pitch_starts ? pitch_angle_rad(point(t, y)) : kNaN;
    while (next < events.size() && events[next].t_s <= t) {
      const TimeEvent& e = events[next++];
      if (!mode_.lifted_off) {
        out.status = e.kind == TimeEventKind::PitchStart ? FlightStatus::PitchBeforeLiftoff
                                                         : FlightStatus::NoLiftoff;
        done = true;
        break;
      }
      if (e.kind == TimeEventKind::TimeLimit) {
        out.status = FlightStatus::TimeLimit;
        done = true;
        break;
      }
      apply(e, t, y, pitch_now, out);
    }
    if (done) break;
    const bool propulsion_left = mode_.boosters_attached || mode_.stage1_burning ||
                                 mode_.stage2_burning ||
                                 (veh.stage2 && t < veh.stage2_ignition_s());
    if (!propulsion_left) done = true;  // final burnout
    sample(t, y);
  }
  out.rhs_evaluations = st.rhs_evaluations;
  out.steps = st.accepted_steps;
  finish(t, y, out);
  return out;
}

void FlightRun::finish(double t, const FlightStateVector& y, FlightResult& out) {
  const FlightPoint& p = point(t, y);
  const FlightSample s = make_sample(p, y, mode_, c_.planet);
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

  const double gm = c_.planet.gm_m3_s2();
  const OrbitElements el = orbit_elements(p.r, p.v, gm);
  const double req = c_.planet.constants().equatorial_radius_m;
  out.semi_major_axis_m = el.semi_major_axis_m;
  out.eccentricity = el.eccentricity;
  out.inclination_rad = el.inclination_rad;
  out.perigee_altitude_m = el.periapsis_radius_m - req;
  out.apogee_altitude_m = el.apoapsis_radius_m - req;

  out.max_dynamic_pressure_pa = extremes_.value(kMaxQ);
  out.max_dynamic_pressure_time_s = extremes_.time(kMaxQ);
  out.max_alpha_rad = extremes_.value(kMaxAlpha);
  out.max_alpha_time_s = extremes_.time(kMaxAlpha);
  out.max_q_alpha_pa_rad = extremes_.value(kMaxQAlpha);
  out.max_q_alpha_time_s = extremes_.time(kMaxQAlpha);
  out.max_heating_w_m2 = extremes_.value(kMaxHeating);
  out.max_heating_time_s = extremes_.time(kMaxHeating);

  const StructuralLimits& lim = c_.limits;
  out.dynamic_pressure_margin_pa = lim.max_dynamic_pressure_pa - out.max_dynamic_pressure_pa;
  out.alpha_margin_rad = lim.max_angle_of_attack_rad - out.max_alpha_rad;
  out.q_alpha_margin_pa_rad = lim.max_q_alpha_pa_rad - out.max_q_alpha_pa_rad;
  out.dynamic_pressure_ok = out.dynamic_pressure_margin_pa >= 0;
  out.alpha_ok = out.alpha_margin_rad >= 0;
  out.q_alpha_ok = out.q_alpha_margin_pa_rad >= 0;

  // Target (thesis §2.5.1): altitude, circular speed at the target altitude, zero inertial FPA.
  const double r_target = c_.planet.surface_radius_m(p.r.z() / p.r.norm()) + c_.target.altitude_m;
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
}

}  // namespace

Eigen::Vector3d pad_position(const FlightConfig& c) {
  const double lat = c.site.geocentric_latitude_rad, lon = c.site.longitude_rad;
  const double r0 = c.planet.surface_radius_m(std::sin(lat));
  return r0 * Eigen::Vector3d(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
}

EciState start_state(const FlightConfig& c) {
  if (c.initial_state) return eci_state(*c.initial_state, c.planet);
  const Eigen::Vector3d r0 = pad_position(c);
  return {r0, c.planet.angular_velocity().cross(r0)};
}

FlightResult fly(const FlightConfig& config, FlightHistory* history) {
  FlightRun run(config, history);
  return run.run();
}

}  // namespace theo
