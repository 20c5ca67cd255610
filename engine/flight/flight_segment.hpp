#pragma once
/// One integration segment of a flight (FlightRun::fly_segment) with its right-hand side, witnesses
/// and per-step tracking, for K witnesses: internal to engine/flight. flight.cpp instantiates it
/// for the kWitnessCount witnesses of every flight; flight_throttle.cpp, a translation unit
/// of its own, for the kWitnessCountWithThrottle of a state-throttled vehicle's flights, so that the
/// second instantiation leaves the compiler's inlining of the first as it was (both in flight.cpp,
/// with the located-burn code, cost every flight +6.6 % instructions: point(), the witness dip
/// search and parts of the extremum tracker were called instead of inlined; bench/README.md, issue 26).
#include <array>
#include <limits>

#include "engine/flight/flight_run.hpp"

namespace theo::detail {

/// The right-hand side the integrator calls: dy/dt, and the step its stages belong to.
struct FlightRun::Rhs {
  FlightRun& run;
  void operator()(double t, const FlightStateVector& y, FlightStateVector& dydt) {
    run.dyn_.derivative(run.point(t, y), run.s_.mode, dydt);
  }
  bool begin_step(double t0_s, double h_s) { return run.begin_step(t0_s, h_s); }
};

/// The witness functions the integrator calls, and their slopes (ode::integrate_segment).
template <int K>
struct FlightRun::Witnesses {
  FlightRun& run;
  void operator()(double t, const FlightStateVector& y, std::array<double, K>& g) { run.witness<K>(t, y, g); }
  double value(double t, const FlightStateVector& y, int k) { return run.witness_value(t, y, k); }
  void slopes(double t, const FlightStateVector& y, const FlightStateVector&, std::array<double, K>& gdot) {
    run.witness_slopes<K>(t, y, gdot);
  }
};

// Inline into the integrator as the lambdas they replace were (out of line: +0.9 % instructions).
[[gnu::always_inline]] inline void FlightRun::on_step(const ode::DenseStep<kStateSize>& d) {
  if (history_) {
    while (s_.next_sample_t_s <= d.t_end) {
      if (s_.next_sample_t_s > d.t_begin) sample(s_.next_sample_t_s, d.at(s_.next_sample_t_s));
      s_.next_sample_t_s += history_->interval_s;
    }
  }
  const bool whole_step = d.t_end == d.t0 + d.h;
  const FlightStateVector& y_end = whole_step ? d.y1 : d.at(d.t_end);
  track_extremes(d, y_end);
  track_axial_acceleration(d, y_end);
}

template <int K>
[[gnu::always_inline]] inline void FlightRun::witness(double t, const FlightStateVector& y, std::array<double, K>& g) {
  // Before lift-off the pad balance needs thrust and gravity; after it, every witness reads
  // kinematic quantities only (heating, altitude, Mach number, q), so event location costs no forces.
  const bool lifted_off = s_.mode.lifted_off;
  const FlightPoint& p = lifted_off ? kinematic_point(t, y) : point(t, y);
  for (int k = 0; k < kWitnessCount; ++k) g[k] = witness_in_flight(k, p.altitude_m, p.heating_w_m2, p.alpha_rad);
  if constexpr (K > kThrottle) g[kThrottle] = throttle_witness(p.mach, p.dynamic_pressure_pa);
  if (s_.mode.attitude == Attitude::Guided) [[unlikely]] g[kPhase] = cutoff_witness(y);
  if (!lifted_off) {
    g[kPhase] = dyn_.pad_weight_minus_thrust_n(p);
    g[kJettison] = g[kGroundImpact] = 1.0;  // no heating or fall on the pad
  }
}

template <int K>
void FlightRun::witness_slopes(double t, const FlightStateVector& y, std::array<double, K>& gdot) {
  if (!s_.mode.lifted_off) {
    gdot.fill(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const FlightPoint& p = point(t, y);
  const double altitude_rate_m_s = dyn_.altitude_rate_m_s(p);
  // Alpha while realigning (d|alpha|/dt signed as alpha), else the constant 1.
  gdot[kPhase] = s_.mode.realigning ? realignment_witness(std::copysign(cache_rates().abs_alpha_rad_s, p.alpha_rad))
                 : s_.mode.attitude == Attitude::Guided ? cutoff_witness_rate(p)
                                                         : 0.0;
  gdot[kJettison] = s_.mode.shroud_attached ? cache_rates().heating_w_m2_s : 0.0;
  gdot[kGroundImpact] = altitude_rate_m_s;
  gdot[kAlphaCeiling] = s_.below_alpha_ceiling ? -altitude_rate_m_s : altitude_rate_m_s;
  if constexpr (K > kThrottle) gdot[kThrottle] = throttle_witness_rate(p);
}

template <int K>
ode::SegmentResult<K> FlightRun::fly_segment(double t_target, bool pause_after_step) {
  Rhs rhs{*this};
  Witnesses<K> witness_fn{*this};
  auto on_step_fn = [this](const ode::DenseStep<kStateSize>& d) { on_step(d); };
  const auto& ec = s_.out.booster_separation_s <= s_.t_s ? ec_after_boosters_ : ec_;
  const auto knot_stop = [this, &ec](double t, double t_limit) { return mach_knot_stop(t, t_limit, ec.rtol); };
  return ode::integrate_segment<kStateSize, K>(rhs, witness_fn, on_step_fn, s_.t_s, s_.y, t_target, c_.integrator,
                                               ec, s_.stepper, knot_stop, pause_after_step);
}

/// Instantiated in flight_throttle.cpp only.
extern template ode::SegmentResult<kWitnessCountWithThrottle>
FlightRun::fly_segment<kWitnessCountWithThrottle>(double t_target, bool pause_after_step);

}  // namespace theo::detail
