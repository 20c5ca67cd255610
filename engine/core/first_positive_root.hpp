#pragma once
/// The first time a quadratic motion reaches a value: the smallest root tau > 0 of
/// a tau^2 + b tau + c (FlightRun's Mach-knot stops: M + rate tau + curvature tau^2 = knot).
#include <algorithm>
#include <cmath>
#include <limits>

namespace theo {

/// The smallest root tau > 0 of a tau^2 + b tau + c, or NaN for none (no real root, none positive,
/// or a = b = 0). Each root comes from the form that does not cancel (q = -(b + sign(b) sqrt(disc)) / 2,
/// roots q / a and c / q), so a small a (nearly linear motion) loses no digits.
inline double first_positive_root(double a, double b, double c) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (a == 0.0) return (b != 0.0 && -c / b > 0.0) ? -c / b : kNaN;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return kNaN;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double r1 = q / a, r2 = q != 0.0 ? c / q : r1;
  const double lo = std::min(r1, r2), hi = std::max(r1, r2);
  if (lo > 0.0) return lo;
  return hi > 0.0 ? hi : kNaN;
}

}  // namespace theo
