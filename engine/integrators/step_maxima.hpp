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
#include <array>
#include <limits>
#include <optional>

#include "engine/integrators/interior_peak.hpp"

namespace theo {

/// Finite-difference step for the end derivatives, as a fraction of the step length: small enough
/// that a sign error can only happen when the peak lies within half of it from the step end (and
/// is then within Q'' (h 1e-5)^2 / 8 of the end value), large enough that rounding of the
/// interpolated state (1e-16 relative) stays far below the difference.
inline constexpr double kDerivativeStepFraction = 1e-5;
/// Steps shorter than this [s] (a state event just after a step end) get no interior search:
/// their end values are the maxima to well below integration accuracy.
inline constexpr double kMinimumSearchStep_s = 1e-6;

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

  template <class Eval>
  void search(int j, double a, double b, double qa, double dqa, double qb, double dqb, Eval& eval) {
    const std::optional<BrentMaximum> m =
        interior_peak(a, b, qa, dqa, qb, dqb, best_[j], [&](double t) { return eval(t)[j]; });
    if (!m) return;
    ++searches_;
    if (m->value > best_[j]) best_[j] = m->value, best_t_[j] = m->argument;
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
