#pragma once
/// atan2(s, c) for s >= 0 (an angle in [0, pi] from its sine and cosine, e.g. the angle of attack
/// between two unit vectors), to the accuracy of std::atan2 at a third of its cost for the angles
/// below 67.5 deg that an ascent's angle of attack has; larger angles fall back to std::atan2.
///
/// Method (Cody & Waite-style argument reduction): for s <= c tan(pi/8), atan(x) with x = s/c;
/// for c tan(pi/8) < s <= c tan(3pi/8), pi/4 + atan(x) with x = (s - c)/(s + c); both have
/// |x| <= tan(pi/8), where atan(x) = x P(x^2) with P the degree-11 Chebyshev fit of atan(x)/x on
/// u = x^2 in [0, tan^2(pi/8)] (mpmath.chebyfit at 40 digits: maximum error 1.3e-18, below a
/// hundredth of an ulp), so the result is within ~1 ulp of the exact angle (tested against
/// std::atan2 in tests/test_angle_from_sine_cosine.cpp).
#include <cmath>
#include <numbers>

namespace theo {

namespace angle_detail {
/// tan(pi/8) and tan(3pi/8): the reduction's breakpoints.
inline constexpr double kTanPiOver8 = 0.41421356237309503;
inline constexpr double kTan3PiOver8 = 2.414213562373095;
/// atan(x)/x = P(x^2), highest power first.
inline constexpr double kAtanOverX[] = {
    -0.017805397205419446, 0.03796525745386593,  -0.05035102456601552, 0.05846878297330872,
    -0.06662951813629191,  0.07692045330902225,  -0.09090896809064027, 0.11111110744919658,
    -0.14285714279250245,  0.19999999999940893,  -0.3333333333333312,  1.0,
};
/// x P(x^2) = x + x u Q(u) with u = x^2, Q by Estrin's scheme (pairs, then pairs of pairs, with
/// u^2, u^4, u^8): four levels of dependent multiply-adds after u instead of Horner's eleven, since
/// the angle of attack lies on the right-hand side's chain of dependent operations into the lift.
/// Adding the correction x u Q to x last rounds once at full precision (tested to 2 ulp).
inline double atan_reduced(double x) {
  const double u = x * x, u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
  const auto c = [](int power) { return kAtanOverX[11 - power]; };  // coefficient of u^power in P
  const double q12 = c(1) + c(2) * u, q34 = c(3) + c(4) * u, q56 = c(5) + c(6) * u;
  const double q78 = c(7) + c(8) * u, q9a = c(9) + c(10) * u;
  const double q = ((q12 + q34 * u2) + (q56 + q78 * u2) * u4) + (q9a + c(11) * u2) * u8;
  return x + (x * u) * q;
}
}  // namespace angle_detail

/// The angle in [0, pi] whose sine is proportional to s >= 0 and cosine to c (not both 0).
inline double angle_from_sine_cosine(double s, double c) {
  using namespace angle_detail;
  if (c > 0.0) {
    if (s <= c * kTanPiOver8) return atan_reduced(s / c);
    if (s <= c * kTan3PiOver8) return std::numbers::pi / 4 + atan_reduced((s - c) / (s + c));
  }
  return std::atan2(s, c);
}

}  // namespace theo
