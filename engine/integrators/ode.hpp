#pragma once
/// Ordinary-differential-equation integration with exact event handling (Drake-style witness
/// functions). One driver serves every stepper (one file per method):
///  - adaptive: Dormand–Prince 5(4) with Hairer's 4th-order continuous extension, and, for a
///    step forced short by a time event, the cheaper RK4(3) when it meets the same error test
///    (`IntegratorOptions::low_order_forced_steps`, classical_rk4.hpp),
///  - fixed-step classical RK4 with cubic Hermite dense output.
/// A segment is integrated from t0 to a known time event t_end, landing on every stop the caller
/// names on the way (a kink of f) as on t_end: hit exactly, never stepped over;
/// state events are sign changes of witness functions g_k(t, y) from > 0 to <= 0, located on the
/// dense output by Illinois regula falsi, so no discontinuity is smeared across a step.
/// Header-only so the right-hand side inlines; everything here is per-task state.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <limits>
#include <optional>

#include "engine/integrators/classical_rk4.hpp"
#include "engine/integrators/dense_step.hpp"
#include "engine/integrators/dormand_prince45.hpp"
#include "engine/integrators/error_control.hpp"
#include "engine/integrators/integrator_options.hpp"
#include "engine/integrators/interior_peak.hpp"

namespace theo::ode {

/// A located event's bracket is at most this wide, relative to max(1 s, |t|) [-].
inline constexpr double kEventTimeTolerance = 1e-10;
/// An adaptive step of at least this fraction of the time left to a known time event is stretched
/// onto the event [-]. The controller proposes steps with the margin kSafetyFactor below the one
/// its error estimate allows, so a step lengthened by up to 1 / kSafetyFactor still expects to
/// pass (if it does not, the error test rejects it as any other).
/// It must not exceed kSafetyFactor: a rejected step (error norm > 1) is retried with
/// kSafetyFactor err^(-1/5) < kSafetyFactor times its length (inverse_root approaches the root from
/// below), so the retry is never stretched back onto the same event and rejected again, forever. With
/// 0.8 here, flights ran into the step limit (bench/README.md, round e00ff41).
inline constexpr double kStretchToEventFraction = kSafetyFactor;
static_assert(kStretchToEventFraction <= kSafetyFactor,
              "a rejected stretched step would be retried unchanged (see kStretchToEventFraction)");
/// Cap on the witness evaluations of one event location (a Table 2.4 flight's take ~15 each).
inline constexpr int kMaxEventIterations = 60;

/// Mutable stepper state carried across segments of one trajectory.
template <int N>
struct StepperState {
  double next_h = 0.0;  ///< proposed next adaptive step [s] (0: use the initial step)
  /// Longest forced step RK4(3) is expected to take within tolerance [s], from its last attempt
  /// whose step factor was not clamped at the maximum (0: not known yet, so the next forced step
  /// tries it).
  double low_order_h = 0.0;
  /// dy/dt at the end of the last segment. A caller whose event left the right-hand side
  /// continuous there keeps it valid, saving one evaluation (FSAL; a kink such as a thrust-curve
  /// breakpoint is better a `stop` inside the segment); any discontinuity (staging, pitch edge,
  /// jettison) must clear `derivative_valid`.
  Vec<N> derivative = Vec<N>::Zero();
  bool derivative_valid = false;
  long rhs_evaluations = 0;
  long accepted_steps = 0;
  long rejected_steps = 0;
  long low_order_attempts = 0;  ///< forced steps tried with RK4(3) (accepted or, then, rejected)
  /// The latest time at which a time event would have changed one of the step attempts so far
  /// (landed on, or the attempt stretched onto it): the largest attempt start plus the step it
  /// wanted over kStretchToEventFraction [s]. A flight whose first event comes later took the
  /// same steps (SharedRise).
  double step_reach_s = 0.0;
  /// The last accepted Dormand–Prince step [s] and its error norm (floored at
  /// kPredictiveErrorFloor) since the last discontinuity, for predictive_step_factor (h 0: none).
  double accepted_h = 0.0;
  double accepted_error_norm = 0.0;
};

enum class SegmentEnd {
  ReachedEnd,
  StateEvent,
  NonFinite,
  StepFailure,
  /// After an accepted step, when asked to pause (`pause_after_each_step`): the state is the step's
  /// end, and integrating on from it to the same t_end takes the steps the segment would have taken.
  Paused,
};

/// The default `stops` of integrate_segment: none.
struct NoStops {
  double operator()(double, double t_limit) const { return t_limit; }
};

/// Tells a right-hand side with a `begin_step(t0, h)` member which step [t0, t0 + h] its next
/// evaluations belong to, and returns what it answers: true where f over the step is f itself,
/// false where f replaced a kink inside the step by a smooth projection (BoosterStepCurve), whose
/// solution is exact at the step's ends only. A plain right-hand side: true.
template <class Rhs>
bool begin_step(Rhs& f, double t0, double h) {
  if constexpr (requires { f.begin_step(t0, h); }) {
    return f.begin_step(t0, h);
  } else {
    return true;
  }
}

template <int K>
struct SegmentResult {
  SegmentEnd end = SegmentEnd::ReachedEnd;
  int event = -1;  ///< index of the witness that fired (StateEvent)
};

/// Witnesses that give their slopes dg/dt (see integrate_segment).
template <class Witness, int N, int K>
concept WitnessWithSlopes = requires(Witness& w, double t, const Vec<N>& y, std::array<double, K>& g) {
  w.slopes(t, y, y, g);
};

/// Witnesses that give one function g_k alone (`value(t, y, k)`), equal bit for bit to component
/// k of the full call: locating an event or searching a dip needs only the witness it follows.
template <class Witness, int N>
concept WitnessWithValue = requires(Witness& w, double t, const Vec<N>& y, int k) {
  { w.value(t, y, k) } -> std::convertible_to<double>;
};

/// Where witness k, positive at both ends of the step [t0, t1] (values g0, g1, slopes gd0, gd1
/// [1/s]), dips to zero or below inside it: the time of its lowest point (searched by
/// interior_peak on -g, evaluated on the dense output by `g_at(t)`) and g there, or nullopt.
/// Inline into the integrator (called once per step and witness; when the compiler chose to call
/// it, a flight cost +1.6 % instructions, bench/README.md issue 26).
template <class GAt>
[[gnu::always_inline]] inline std::optional<BrentMaximum> witness_dip(double t0, double t1, double g0, double gd0, double g1, double gd1,
                                        GAt&& g_at) {
  const auto minus_g = [&](double t) { return -g_at(t); };
  std::optional<BrentMaximum> lowest = interior_peak(t0, t1, -g0, -gd0, -g1, -gd1, 0.0, minus_g);
  if (!lowest || lowest->value < 0.0) return std::nullopt;
  return lowest;
}

/// Integrates dy/dt = f(t, y) from (t, y) to t_end or to the first state event.
/// `f(t, y, dydt)`: right-hand side. `witness(t, y, g)`: fills std::array<double, K> g. A witness
/// with a `slopes(t, y, dydt, gdot)` member also gives dg/dt along the flow (NaN where it has
/// none): then a witness positive at both ends of a step that dips to zero or below inside it
/// (a grazing crossing, out and back within one step) is found too (witness_dip), where a sign
/// test of the step's ends misses it. A witness with a `value(t, y, k)` member (WitnessWithValue)
/// is asked for g_k alone inside a step.
/// `on_step(const DenseStep<N>&)`: called for every accepted (possibly truncated) step.
/// `stops(t, t_limit)`: at each step's start, the first time in (t, t_limit) at which the step must
/// end although f is continuous there (a kink of f: its derivative jumps), or t_limit for none;
/// t_limit is as far as the step could reach. A stop is landed on exactly, as t_end is, and the
/// segment runs on (first-same-as-last derivative, step proposal). A right-hand side with a
/// `begin_step` member is told each step before its evaluations (ode::begin_step).
/// With `pause_after_each_step`, returns Paused after each accepted step short of t_end.
/// On return, t and y hold the end point (the event instant for StateEvent).
template <int N, int K, class Rhs, class Witness, class OnStep, int F, class Stops = NoStops>
SegmentResult<K> integrate_segment(Rhs& f, Witness& witness, OnStep& on_step, double& t,
                                   Vec<N>& y, double t_end, const IntegratorOptions& opt,
                                   const ErrorControl<N, F>& ec, StepperState<N>& st,
                                   Stops&& stops = Stops{}, bool pause_after_each_step = false) {
  SegmentResult<K> result;
  if (!(t_end > t)) return result;
  DenseStep<N> d;
  d.r3.setZero();  // used by the Dormand–Prince form only
  d.r4.setZero();
  d.r5.setZero();
  Vec<N> k1;
  StepAttempt<N> a;
  if (st.derivative_valid) {
    k1 = st.derivative;
  } else {
    f(t, y, k1);
    ++st.rhs_evaluations;
    st.accepted_h = 0.0;  // a discontinuity: the error's trend starts anew
  }
  st.derivative_valid = false;
  constexpr bool kSlopes = WitnessWithSlopes<Witness, N, K>;
  std::array<double, K> g0{}, g1{}, gd0{}, gd1{};
  witness(t, y, g0);
  if constexpr (kSlopes) witness.slopes(t, y, k1, gd0);
  const bool adaptive = opt.method == IntegratorMethod::DormandPrince45;
  double h = adaptive ? (st.next_h > 0 ? st.next_h : opt.initial_step_s) : opt.fixed_step_s;

  while (t < t_end) {
    if (st.accepted_steps + st.rejected_steps >= opt.max_steps) {
      result.end = SegmentEnd::StepFailure;
      return result;
    }
    // Land exactly on the next stop or t_end (known time events), never step over them. An
    // adaptive step that would end within its controller's safety margin short of one is
    // stretched onto it (kStretchToEventFraction): the sliver left otherwise would cost a whole step.
    const double h_wanted = std::min(h, opt.max_step_s);
    const double reach_s = t + (adaptive ? h_wanted / kStretchToEventFraction : h_wanted);
    st.step_reach_s = std::max(st.step_reach_s, reach_s);  // every attempt's, a rejected one's too
    const double reach = std::min(t_end, reach_s);
    const double t_stop = stops(t, reach);
    const double t_land = t_stop < reach ? t_stop : t_end;
    const double remaining = t_land - t;
    const bool stretched = adaptive && h_wanted >= kStretchToEventFraction * remaining &&
                           remaining <= opt.max_step_s;
    const bool clipped = stretched || h_wanted >= remaining * (1.0 - 1e-12);
    const double t_new = clipped ? t_land : t + h_wanted;
    const double hs = t_new - t;
    const bool exact_inside = begin_step(f, t, hs);

    if (adaptive) {
      // A forced step RK4(3) is expected to manage: try it first (4 evaluations instead of 6); if
      // its error test fails, the Dormand–Prince step below is taken instead.
      bool accepted = false;
      if (clipped && opt.low_order_forced_steps && (st.low_order_h == 0.0 || hs <= st.low_order_h)) {
        classical_rk4_step(f, t, y, k1, hs, &ec, a, d);
        st.rhs_evaluations += a.evaluations;
        ++st.low_order_attempts;
        const double factor = std::isfinite(a.error_norm) ? step_factor(a.error_norm, a.error_order)
                                                          : kMinStepFactor;
        // A saturated factor (an error far below tolerance, as on a short step) only says that
        // longer steps pass too: it must not lower the estimate a longer step gave, nor turn "not
        // known yet" (0) into a bound.
        if (factor < kMaxStepFactor) {
          st.low_order_h = hs * factor;
        } else if (st.low_order_h > 0.0) {
          st.low_order_h = std::max(st.low_order_h, hs * factor);
        }
        accepted = a.error_norm <= 1.0;  // false for NaN; h (Dormand–Prince's proposal) stays as it was
        if (!accepted) ++st.rejected_steps;
      }
      if (!accepted) {
        dormand_prince45_step(f, t, y, k1, hs, ec, a, d);
        st.rhs_evaluations += a.evaluations;
        const double enorm = a.error_norm;
        if (!std::isfinite(enorm)) {
          if (hs < 1e-9) {
            result.end = SegmentEnd::NonFinite;
            return result;
          }
          h = 0.25 * hs;
          ++st.rejected_steps;
          continue;
        }
        double factor = step_factor(enorm, a.error_order);
        if (enorm > 1.0) {
          h = hs * std::min(factor, 1.0);
          ++st.rejected_steps;
          if (h < 1e-10) {
            result.end = SegmentEnd::StepFailure;
            return result;
          }
          continue;
        }
        // Accepted: the smaller of the plain and the predictive factor, once an accepted step before
        // gives the error's trend (below kSaturatedErrorNorm the step is far inside the tolerance
        // anyway). A step shortened to land on a stop or t_end says nothing against the longer one wanted.
        if (st.accepted_h > 0.0 && enorm >= kSaturatedErrorNorm) {
          factor = std::min(factor, predictive_step_factor(hs, st.accepted_h, enorm, st.accepted_error_norm,
                                                           a.error_order));
        }
        st.accepted_h = hs;
        st.accepted_error_norm = std::max(kPredictiveErrorFloor, enorm);
        h = clipped ? std::max(hs * factor, h_wanted) : hs * factor;
      }
    } else {
      classical_rk4_step<N, F>(f, t, y, k1, hs, nullptr, a, d);
      st.rhs_evaluations += a.evaluations;
    }
    const Vec<N>& ynew = a.y1;
    const Vec<N>& f_new = a.f1;
    if (!ynew.allFinite() || !f_new.allFinite()) {
      result.end = SegmentEnd::NonFinite;
      return result;
    }
    ++st.accepted_steps;
    d.t0 = t;
    d.h = hs;
    d.y0 = y;
    d.y1 = ynew;
    d.f0 = k1;
    d.f1 = f_new;
    d.t_begin = t;
    d.t_end = t_new;

    witness(t_new, ynew, g1);
    if constexpr (kSlopes) witness.slopes(t_new, ynew, f_new, gd1);
    int fired = -1;
    double t_event = t_new;
    const auto witness_inside = [&](double tt, int k) -> double {  // g_k on the dense output
      if constexpr (WitnessWithValue<Witness, N>) {
        return witness.value(tt, d.at(tt), k);
      } else {
        std::array<double, K> g;
        witness(tt, d.at(tt), g);
        return g[k];
      }
    };
    for (int k = 0; k < K; ++k) {
      if (!(g0[k] > 0.0)) continue;
      double ta = t, tb = t_new, ga = g0[k], gb = g1[k];
      if (!(g1[k] <= 0.0)) {
        // Positive at both ends: a crossing out and back inside the step brackets its first
        // root between the step start and the lowest point.
        if constexpr (kSlopes) {
          const auto dip = witness_dip(t, t_new, g0[k], gd0[k], g1[k], gd1[k],
                                       [&](double tt) { return witness_inside(tt, k); });
          if (!dip) continue;
          tb = dip->argument, gb = -dip->value;
        } else {
          continue;
        }
      }
      // Illinois regula falsi on g_k(dense(t)) over [ta, tb], until the bracket is narrower
      // than kEventTimeTolerance. Regula falsi closes in on the root from one side: once its
      // estimate stops moving (by less than the tolerance), the next point is put just across
      // it, which closes the bracket at once instead of after further Illinois cycles.
      int side = 0;
      double t_previous = std::numeric_limits<double>::quiet_NaN();
      double t_across = std::numeric_limits<double>::quiet_NaN();
      for (int it = 0; it < kMaxEventIterations; ++it) {
        const double tol = kEventTimeTolerance * std::max(1.0, std::abs(tb));
        if (!(tb - ta > tol)) break;
        double tm = std::isnan(t_across) ? (ta * gb - tb * ga) / (gb - ga) : t_across;
        t_across = std::numeric_limits<double>::quiet_NaN();
        if (!(tm > ta && tm < tb)) tm = 0.5 * (ta + tb);
        const double gk = witness_inside(tm, k);
        if (gk > 0.0) {
          ta = tm;
          ga = gk;
          if (side == -1) gb *= 0.5;
          side = -1;
        } else {
          tb = tm;
          gb = gk;
          if (side == 1) ga *= 0.5;
          side = 1;
        }
        if (std::abs(tm - t_previous) < tol) t_across = gk > 0.0 ? tm + 0.5 * tol : tm - 0.5 * tol;
        t_previous = tm;
      }
      if (tb < t_event) {  // earliest event wins
        t_event = tb;
        fired = k;
      }
    }
    if (fired >= 0) {
      d.t_end = t_event;
      Vec<N> y_event = (t_event == t_new) ? ynew : d.at(t_event);
      if (t_event < t_new && !exact_inside) {
        // The dense output follows f's projection over the step, exact at its ends only: the
        // event's state comes from a step of its own (a shorter step of the same smooth kind as
        // the accepted one).
        begin_step(f, t, t_event - t);
        StepAttempt<N> to_event;
        DenseStep<N> unused;
        if (adaptive) {
          dormand_prince45_step(f, t, y, k1, t_event - t, ec, to_event, unused);
        } else {
          classical_rk4_step<N, F>(f, t, y, k1, t_event - t, nullptr, to_event, unused);
        }
        st.rhs_evaluations += to_event.evaluations;
        y_event = to_event.y1;
      }
      on_step(d);
      t = t_event;
      y = y_event;
      st.next_h = adaptive ? h : st.next_h;
      result.end = SegmentEnd::StateEvent;
      result.event = fired;
      return result;
    }
    on_step(d);
    t = t_new;
    y = ynew;
    k1 = f_new;
    g0 = g1;
    gd0 = gd1;
    if (!adaptive) h = opt.fixed_step_s;
    if (pause_after_each_step && t < t_end) {
      result.end = SegmentEnd::Paused;  // carries the step proposal and derivative on, as at t_end
      break;
    }
  }
  if (adaptive) st.next_h = h;
  st.derivative = k1;
  st.derivative_valid = true;
  return result;
}

}  // namespace theo::ode
