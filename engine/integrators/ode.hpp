#pragma once
/// Ordinary-differential-equation integration with exact event handling (Drake-style witness
/// functions). One driver serves both steppers:
///  - Dormand–Prince 5(4) with Hairer's 4th-order continuous extension (dense output),
///  - fixed-step classical RK4 with cubic Hermite dense output.
/// A segment is integrated from t0 to a known time event t_end (hit exactly, never stepped over);
/// state events are sign changes of witness functions g_k(t, y) from > 0 to <= 0, located on the
/// dense output by Illinois regula falsi, so no discontinuity is smeared across a step.
/// Header-only so the right-hand side inlines; everything here is per-task state.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/integrators/integrator_options.hpp"

namespace theo::ode {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

/// A polynomial valid on [t0, t0 + h] representing one accepted step, evaluated on a
/// (possibly shortened) interval [t_begin, t_end].
template <int N>
struct DenseStep {
  IntegratorMethod method{};
  double t0 = 0, h = 0;           ///< the step the polynomial belongs to
  double t_begin = 0, t_end = 0;  ///< the part of it the trajectory used
  Vec<N> y0, y1, f0, f1;          ///< end states and derivatives (Hermite) …
  Vec<N> r3, r4, r5;              ///< … and Dormand–Prince continuous-extension coefficients

  Vec<N> at(double t) const {
    const double th = (t - t0) / h, th1 = 1.0 - th;
    if (method == IntegratorMethod::DormandPrince45) {
      const Vec<N> r2 = y1 - y0;
      return y0 + th * (r2 + th1 * (r3 + th * (r4 + th1 * r5)));
    }
    // Cubic Hermite on (y0, f0, y1, f1).
    const double h00 = (1 + 2 * th) * th1 * th1, h10 = th * th1 * th1;
    const double h01 = th * th * (3 - 2 * th), h11 = -th * th * th1;
    return h00 * y0 + (h10 * h) * f0 + h01 * y1 + (h11 * h) * f1;
  }
};

/// Mutable stepper state carried across segments of one trajectory.
template <int N>
struct StepperState {
  double next_h = 0.0;  ///< proposed next adaptive step [s] (0: use the initial step)
  /// dy/dt at the end of the last segment. A caller whose event left the right-hand side
  /// continuous there (a thrust-curve breakpoint) keeps it valid, saving one evaluation (FSAL);
  /// any discontinuity (staging, pitch edge, jettison) must clear `derivative_valid`.
  Vec<N> derivative;
  bool derivative_valid = false;
  long rhs_evaluations = 0;
  long accepted_steps = 0;
  long rejected_steps = 0;
};

enum class SegmentEnd { ReachedEnd, StateEvent, NonFinite, StepFailure };

template <int K>
struct SegmentResult {
  SegmentEnd end = SegmentEnd::ReachedEnd;
  int event = -1;  ///< index of the witness that fired (StateEvent)
};

/// Error weights: components whose tolerance is infinite are not error-controlled (quadratures).
template <int N>
struct ErrorControl {
  double rtol = 1e-9;
  Vec<N> atol;
  Vec<N> controlled;  ///< 1 for error-controlled components, 0 otherwise
};

namespace detail {

// Dormand–Prince 5(4) tableau (Dormand & Prince 1980; Hairer, Nørsett & Wanner, Table II.5.2).
inline constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
inline constexpr double a21 = 1.0 / 5;
inline constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
inline constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
inline constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                        a54 = -212.0 / 729;
inline constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                        a64 = 49.0 / 176, a65 = -5103.0 / 18656;
inline constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192,
                        b5 = -2187.0 / 6784, b6 = 11.0 / 84;
inline constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                        e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
// Hairer's continuous extension (dopri5.f, CONTD5).
inline constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                        d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                        d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

}  // namespace detail

/// Integrates dy/dt = f(t, y) from (t, y) to t_end or to the first state event.
/// `f(t, y, dydt)`: right-hand side. `witness(t, y, g)`: fills std::array<double, K> g.
/// `on_step(const DenseStep<N>&)`: called for every accepted (possibly truncated) step.
/// On return, t and y hold the end point (the event instant for StateEvent).
template <int N, int K, class Rhs, class Witness, class OnStep>
SegmentResult<K> integrate_segment(Rhs& f, Witness& witness, OnStep& on_step, double& t,
                                   Vec<N>& y, double t_end, const IntegratorOptions& opt,
                                   const ErrorControl<N>& ec, StepperState<N>& st) {
  using namespace detail;
  SegmentResult<K> result;
  if (!(t_end > t)) return result;
  DenseStep<N> d;
  d.method = opt.method;
  d.r3.setZero();  // used by Dormand–Prince only
  d.r4.setZero();
  d.r5.setZero();
  Vec<N> k1, k2, k3, k4, k5, k6, k7, ynew;
  if (st.derivative_valid) {
    k1 = st.derivative;
  } else {
    f(t, y, k1);
    ++st.rhs_evaluations;
  }
  st.derivative_valid = false;
  std::array<double, K> g0{}, g1{};
  witness(t, y, g0);
  const bool adaptive = opt.method == IntegratorMethod::DormandPrince45;
  double h = adaptive ? (st.next_h > 0 ? st.next_h : opt.initial_step_s) : opt.fixed_step_s;

  while (t < t_end) {
    if (st.accepted_steps + st.rejected_steps >= opt.max_steps) {
      result.end = SegmentEnd::StepFailure;
      return result;
    }
    // Land exactly on t_end (a known time event), never step over it.
    const double h_wanted = std::min(h, opt.max_step_s);
    const bool clipped = h_wanted >= (t_end - t) * (1.0 - 1e-12);
    const double t_new = clipped ? t_end : t + h_wanted;
    const double hs = t_new - t;

    if (adaptive) {
      f(t + c2 * hs, y + hs * (a21 * k1), k2);
      f(t + c3 * hs, y + hs * (a31 * k1 + a32 * k2), k3);
      f(t + c4 * hs, y + hs * (a41 * k1 + a42 * k2 + a43 * k3), k4);
      f(t + c5 * hs, y + hs * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4), k5);
      f(t_new, y + hs * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), k6);
      ynew = y + hs * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
      f(t_new, ynew, k7);
      st.rhs_evaluations += 6;
      const Vec<N> err = hs * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
      double norm2 = 0.0;
      for (int i = 0; i < N; ++i) {
        const double sc = ec.atol[i] + ec.rtol * std::max(std::abs(y[i]), std::abs(ynew[i]));
        const double e = ec.controlled[i] * err[i] / sc;
        norm2 += e * e;
      }
      const double enorm = std::sqrt(norm2 / N);
      if (!std::isfinite(enorm)) {
        if (hs < 1e-9) {
          result.end = SegmentEnd::NonFinite;
          return result;
        }
        h = 0.25 * hs;
        ++st.rejected_steps;
        continue;
      }
      const double factor = enorm == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(enorm, -0.2), 0.2, 5.0);
      if (enorm > 1.0) {
        h = hs * std::min(factor, 1.0);
        ++st.rejected_steps;
        if (h < 1e-10) {
          result.end = SegmentEnd::StepFailure;
          return result;
        }
        continue;
      }
      // Accepted. A step shortened to land on t_end says nothing against the longer one wanted.
      h = clipped ? std::max(hs * factor, h_wanted) : hs * factor;
      d.r3 = hs * k1 - (ynew - y);
      d.r4 = (ynew - y) - hs * k7 - d.r3;
      d.r5 = hs * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
    } else {
      f(t + 0.5 * hs, y + (0.5 * hs) * k1, k2);
      f(t + 0.5 * hs, y + (0.5 * hs) * k2, k3);
      f(t_new, y + hs * k3, k4);
      ynew = y + (hs / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      f(t_new, ynew, k7);
      st.rhs_evaluations += 4;
    }
    if (!ynew.allFinite() || !k7.allFinite()) {
      result.end = SegmentEnd::NonFinite;
      return result;
    }
    ++st.accepted_steps;
    d.t0 = t;
    d.h = hs;
    d.y0 = y;
    d.y1 = ynew;
    d.f0 = k1;
    d.f1 = k7;
    d.t_begin = t;
    d.t_end = t_new;

    witness(t_new, ynew, g1);
    int fired = -1;
    double t_event = t_new;
    for (int k = 0; k < K; ++k) {
      if (!(g0[k] > 0.0 && g1[k] <= 0.0)) continue;
      // Illinois regula falsi on g_k(dense(t)) over [t, t_new].
      double ta = t, tb = t_new, ga = g0[k], gb = g1[k];
      int side = 0;
      std::array<double, K> gm{};
      for (int it = 0; it < 60 && (tb - ta) > 1e-10 * std::max(1.0, std::abs(tb)); ++it) {
        double tm = (ta * gb - tb * ga) / (gb - ga);
        if (!(tm > ta && tm < tb)) tm = 0.5 * (ta + tb);
        witness(tm, d.at(tm), gm);
        if (gm[k] > 0.0) {
          ta = tm;
          ga = gm[k];
          if (side == -1) gb *= 0.5;
          side = -1;
        } else {
          tb = tm;
          gb = gm[k];
          if (side == 1) ga *= 0.5;
          side = 1;
        }
      }
      if (tb < t_event) {  // earliest event wins
        t_event = tb;
        fired = k;
      }
    }
    if (fired >= 0) {
      d.t_end = t_event;
      const Vec<N> y_event = (t_event == t_new) ? ynew : d.at(t_event);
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
    k1 = k7;
    g0 = g1;
    if (!adaptive) h = opt.fixed_step_s;
  }
  if (adaptive) st.next_h = h;
  st.derivative = k1;
  st.derivative_valid = true;
  return result;
}

}  // namespace theo::ode
