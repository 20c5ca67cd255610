#pragma once
/// Running maxima of M scalar quantities Q_j(t) of a piecewise-smooth trajectory, located on the
/// dense output of each accepted integration step to integration accuracy (not at step ends).
///
/// Per step [a, b] the tracker knows Q and its one-sided time derivative at both ends (from the
/// caller's `rate`, e.g. in closed form, or by default a difference over kDerivativeStepFraction
/// of the step, inside the step). The cubic Hermite through these predicts where Q has an
/// interior maximum; only a step whose predicted maximum could beat the running maximum is
/// searched (Brent, on the true Q evaluated on the interpolated state), so the cost is the end
/// derivative per step plus a handful of evaluations per peak. A call of `break_continuity()`
/// marks an event instant: the next step's start is then evaluated afresh (the one-sided limit
/// after the event), and no Hermite or search ever spans the instant, so nothing is fitted
/// across a discontinuity.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/core/brent_maximum.hpp"

namespace theo {

/// Finite-difference step for the end derivatives, as a fraction of the step length: small enough
/// that a sign error can only happen when the peak lies within half of it from the step end (and
/// is then within Q'' (h 1e-5)^2 / 8 of the end value), large enough that rounding of the
/// interpolated state (1e-16 relative) stays far below the difference.
inline constexpr double kDerivativeStepFraction = 1e-5;
/// Steps shorter than this [s] (a state event just after a step end) get no interior search:
/// their end values are the maxima to well below integration accuracy.
inline constexpr double kMinimumSearchStep_s = 1e-6;
/// A candidate is searched when its Hermite estimate, with its rise above the step's ends taken
/// this many times, could beat the running maximum (the Hermite's error is a fraction of the rise).
inline constexpr double kCandidateRiseFactor = 2.0;
/// Time tolerance of the peak search [s]. Near a peak Q = Q_max (1 - (dt / tau)^2 / 2) with a
/// curvature time scale tau >= 10 s for an ascent's q, alpha and heating, so 0.1 ms leaves the value
/// exact to 5e-11 relative; the peak's time is itself only defined to ~tau sqrt(2 rtol) (1 ms at
/// rtol 1e-8) by the integration, so a tighter search would buy nothing.
inline constexpr double kPeakTimeTolerance_s = 1e-4;
/// Relative slack of the hull rejection: the root-based test evaluates the cubic with rounding of
/// a few ulps, so the hull bound only rejects below the running maximum by more than this.
inline constexpr double kHullRounding = 1e-12;
/// Evaluation cap of one peak search (Brent converges in about 10 from the Hermite guess).
inline constexpr int kMaximumPeakEvaluations = 60;

template <int M>
class StepMaxima {
 public:
  using Values = std::array<double, M>;

  /// The next step begins at an event instant (or the first step of the trajectory).
  void break_continuity() { continuous_ = false; }
  /// False when the next step's start will be evaluated afresh (eval(a), rate(a)).
  bool continuous() const { return continuous_; }

  /// One accepted step on [a, b]. `eval(t)` returns every quantity at t in [a, b] from this
  /// step's interpolant and mode (at a and b: the one-sided limits from inside the step). The end
  /// derivatives are one-sided differences over kDerivativeStepFraction of the step.
  template <class Eval>
  void add_step(double a, double b, Eval&& eval) {
    add_step(a, b, eval, [&](double t, const Values& q, double inside_s) {
      const Values q_inside = eval(t + inside_s);
      Values rate;
      for (int j = 0; j < M; ++j) rate[j] = (q_inside[j] - q[j]) / inside_s;
      return rate;
    });
  }

  /// The same with the end derivatives from `rate(t, q, inside_s)` (t = a or b, q = eval(t)):
  /// the one-sided dQ/dt from inside the step, which lies towards t + inside_s (inside_s =
  /// +-kDerivativeStepFraction h: what a difference needs; a closed form ignores it).
  template <class Eval, class Rate>
  void add_step(double a, double b, Eval&& eval, Rate&& rate) {
    const double h = b - a;
    if (!(h > 0)) return;
    const Values qb = eval(b);
    Values db{};
    if (h < kMinimumSearchStep_s) {
      if (!continuous_) qa_ = eval(a), consider(qa_, a);
      for (int j = 0; j < M; ++j) db[j] = (qb[j] - qa_[j]) / h;
      consider(qb, b);
      qa_ = qb, da_ = db, continuous_ = true;
      return;
    }
    const double eps = kDerivativeStepFraction * h;
    db = rate(b, qb, -eps);
    if (!continuous_) {
      qa_ = eval(a);
      da_ = rate(a, qa_, eps);
      consider(qa_, a);
    }
    consider(qb, b);
    for (int j = 0; j < M; ++j) search(j, a, b, qa_[j], da_[j], qb[j], db[j], eval);
    qa_ = qb, da_ = db, continuous_ = true;
  }

  /// Largest value of quantity j so far (0 if it was never positive).
  double value(int j) const { return best_[j]; }
  /// When it occurred (NaN if never positive).
  double time(int j) const { return best_t_[j]; }
  /// Peak searches run so far (for cost accounting).
  long searches() const { return searches_; }

 private:
  void consider(const Values& q, double t) {
    for (int j = 0; j < M; ++j) {
      if (q[j] > best_[j]) best_[j] = q[j], best_t_[j] = t;
    }
  }

  /// Interior maximum of the cubic Hermite through (0, qa, ma), (1, qb, mb) in s = (t - a) / h,
  /// with slopes ma = h Q'(a), mb = h Q'(b). Returns false if it has none; `other` is its other
  /// critical point (an interior minimum) or NaN.
  static bool hermite_maximum(double qa, double ma, double qb, double mb, double& s_max, double& other) {
    // p'(s) = A s^2 + B s + C.
    const double A = 6.0 * (qa - qb) + 3.0 * (ma + mb);
    const double B = 6.0 * (qb - qa) - 4.0 * ma - 2.0 * mb;
    const double C = ma;
    other = std::numeric_limits<double>::quiet_NaN();
    double roots[2];
    int n = 0;
    const double scale = std::abs(B) + std::abs(C);
    if (std::abs(A) <= 1e-12 * scale) {
      if (B == 0.0) return false;
      roots[n++] = -C / B;
    } else {
      const double disc = B * B - 4.0 * A * C;
      if (disc < 0) return false;
      // Numerically stable pair.
      const double qq = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      roots[n++] = qq / A;
      if (qq != 0.0) roots[n++] = C / qq;
    }
    bool found = false;
    for (int i = 0; i < n; ++i) {
      const double s = roots[i];
      if (!(s > 0.0 && s < 1.0)) continue;
      const double curvature = 2.0 * A * s + B;  // p''(s)
      if (curvature < 0.0) {
        s_max = s;
        found = true;
      } else {
        other = s;
      }
    }
    return found;
  }

  static double hermite(double qa, double ma, double qb, double mb, double s) {
    const double s1 = 1.0 - s;
    return (1 + 2 * s) * s1 * s1 * qa + s * s1 * s1 * ma + s * s * (3 - 2 * s) * qb - s * s * s1 * mb;
  }

  template <class Eval>
  void search(int j, double a, double b, double qa, double dqa, double qb, double dqb, Eval& eval) {
    const double h = b - a;
    // Quick rejection without roots: the cubic lies inside the convex hull of its Bernstein
    // control points (qa, qa + ma/3, qb - mb/3, qb), so the candidate test below cannot pass when
    // it fails for their maximum (the test is increasing in the predicted value). Same decisions,
    // a fraction of the cost on the many steps far below the running maximum.
    const double ends = std::max(qa, qb);
    const double hull = std::max({ends, qa + h * dqa / 3.0, qb - h * dqb / 3.0});
    const double margin = kHullRounding * std::abs(best_[j]);
    if (!(hull + (kCandidateRiseFactor - 1.0) * (hull - ends) > best_[j] - margin)) return;
    double s_max, s_min;
    if (!hermite_maximum(qa, h * dqa, qb, h * dqb, s_max, s_min)) return;
    const double predicted = hermite(qa, h * dqa, qb, h * dqb, s_max);
    const double rise = predicted - std::max(qa, qb);
    if (!(rise > 0.0) || !(predicted + (kCandidateRiseFactor - 1.0) * rise > best_[j])) return;
    // Bracket: the step, cut at the Hermite's interior minimum on the far side of the maximum.
    double lo = a, f_lo = qa, hi = b, f_hi = qb;
    const auto qj = [&](double t) { return eval(t)[j]; };
    if (std::isfinite(s_min)) {
      const double t_min = a + s_min * h;
      if (s_min < s_max) lo = t_min, f_lo = qj(t_min);
      else hi = t_min, f_hi = qj(t_min);
    }
    ++searches_;
    const BrentMaximum m = brent_maximum(qj, lo, f_lo, hi, f_hi, a + s_max * h, kPeakTimeTolerance_s,
                                         kMaximumPeakEvaluations);
    if (m.value > best_[j]) best_[j] = m.value, best_t_[j] = m.argument;
  }

  Values qa_{}, da_{};  ///< Q and Q' at the start of the next step (when continuous_)
  bool continuous_ = false;
  Values best_{};
  Values best_t_ = filled(std::numeric_limits<double>::quiet_NaN());
  long searches_ = 0;

  static Values filled(double v) {
    Values out;
    out.fill(v);
    return out;
  }
};

}  // namespace theo
