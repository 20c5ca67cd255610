#pragma once
/// Brent's derivative-free search for a local maximum of a function on a bracket (Brent 1973,
/// "Algorithms for Minimization without Derivatives", ch. 5, procedure localmin, applied to -f),
/// seeded with a first guess and the two bracket ends, so the first step is already a parabola
/// through three known points instead of a golden-section probe. Header-only: the callable inlines;
/// no allocation, so it is cheap enough to run inside an integration step.
#include <cmath>
#include <limits>

namespace theo {

struct BrentMaximum {
  double argument = 0;   ///< where the maximum is
  double value = 0;      ///< f there
  int evaluations = 0;   ///< calls of f made by the search
};

/// Local maximum of `f` on [lo, hi], starting from `guess` in (lo, hi); f_lo, f_hi are f at the ends
/// (already known to the caller). Stops when the bracket around the best point is narrower than
/// about 2 (sqrt(eps) |x| + abs_tolerance / 3), or after max_evaluations calls. The result is the
/// best point visited, ends included.
template <class F>
BrentMaximum brent_maximum(F&& f, double lo, double f_lo, double hi, double f_hi, double guess,
                           double abs_tolerance, int max_evaluations) {
  constexpr double kGolden = 0.3819660112501051;  // (3 - sqrt 5) / 2
  const double kSqrtEps = std::sqrt(std::numeric_limits<double>::epsilon());
  double a = lo, b = hi;
  // Minimise g = -f. x: best so far, w: second best, v: previous w.
  double x = guess, fx = -f(guess);
  int evaluations = 1;
  double w = lo, fw = -f_lo, v = hi, fv = -f_hi;
  if (fw > fv) std::swap(w, v), std::swap(fw, fv);
  double d = 0.0, e = b - a;  // e: the step before last; large so the first parabola is tried
  BrentMaximum best{x, -fx, evaluations};
  if (-fw > best.value) best = {w, -fw, evaluations};
  if (-fv > best.value) best = {v, -fv, evaluations};
  while (evaluations < max_evaluations) {
    const double xm = 0.5 * (a + b);
    const double tol1 = kSqrtEps * std::abs(x) + abs_tolerance / 3.0, tol2 = 2.0 * tol1;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > tol1) {
      // Parabola through (v, fv), (w, fw), (x, fx).
      double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      const double e_prev = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * e_prev) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = xm >= x ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = (x >= xm) ? a - x : b - x;
      d = kGolden * e;
    }
    const double u = x + (std::abs(d) >= tol1 ? d : (d > 0 ? tol1 : -tol1));
    const double fu = -f(u);
    ++evaluations;
    if (fu <= fx) {
      (u >= x ? a : b) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  if (-fx >= best.value) best = {x, -fx, evaluations};
  best.evaluations = evaluations;
  return best;
}

}  // namespace theo
