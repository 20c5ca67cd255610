#pragma once
/// sin(x) and cos(x) together, to the accuracy of glibc's sincos at about a quarter of its cost,
/// for the pitch law's angles (|x| below a few radians; any |x| < kReducedRange_rad is served,
/// larger or non-finite x fall back to std::sin / std::cos). glibc's sincos was 5 % of all
/// instructions of a Table 2.4 sweep (about 180 instructions per call, bench/README.md).
///
/// Method (fdlibm's, Sun Microsystems 1993, the kernels of s_sin.c/k_sin.c/k_cos.c):
///  - reduction: n = nearest integer to x 2/pi, r = x - n pi/2 with pi/2 split Cody–Waite-style
///    into a 33-bit head (n * head is exact for |n| < 2^20) and a tail, giving r + r_tail;
///  - kernels on |r| <= pi/4: sin r = r + r^3 S(r^2), cos r = 1 - r^2/2 + r^4 C(r^2), with
///    fdlibm's minimax coefficients (relative error of the polynomials < 2^-58) and r_tail's
///    first-order correction;
///  - quadrant n mod 4 picks (±sin r, ±cos r).
/// Error: within 1 ulp of the exact values away from the zeros of sin and cos, and within
/// 2^-53 absolute at them (tested against std::sin / std::cos in tests/test_sine_cosine.cpp).
#include <cmath>
#include <numbers>

namespace theo {

struct SineCosine {
  double sin;
  double cos;
};

namespace sine_cosine_detail {
inline constexpr double kTwoOverPi = 6.36619772367581382433e-01;
/// pi/2 = kPiOver2Head + kPiOver2Tail; the head has 33 significant bits.
inline constexpr double kPiOver2Head = 1.57079632673412561417e+00;
inline constexpr double kPiOver2Tail = 6.07710050650619224932e-11;
/// |x| below which the two-part reduction is exact enough: |n| < 2^19, so n * head is exact and
/// the tail's product loses nothing that matters at the 1-ulp level.
inline constexpr double kReducedRange_rad = 8.0e5;
inline constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                        S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                        S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
inline constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                        C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                        C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;

/// sin(r + t) for |r| <= pi/4, |t| tiny against ulp(r) (fdlibm __kernel_sin with iy = 1).
inline double kernel_sin(double r, double t) {
  const double z = r * r, v = z * r;
  const double p = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  return r - ((z * (0.5 * t - v * p) - t) - v * S1);
}

/// cos(r + t) for |r| <= pi/4 (fdlibm __kernel_cos: 1 - r^2/2 is split so that no bits are lost
/// to the subtraction when r^2/2 is not small).
inline double kernel_cos(double r, double t) {
  const double z = r * r;
  const double p = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + (z * p - r * t));
}
}  // namespace sine_cosine_detail

/// sin(x) and cos(x) [-] of x [rad].
inline SineCosine sine_cosine(double x) {
  using namespace sine_cosine_detail;
  if (!(std::abs(x) < kReducedRange_rad)) return {std::sin(x), std::cos(x)};
  const double n = std::nearbyint(x * kTwoOverPi);
  const double head = x - n * kPiOver2Head;  // exact: n * head has 53 bits, the difference cancels
  const double tail_product = n * kPiOver2Tail;
  const double r = head - tail_product;
  const double t = (head - r) - tail_product;  // what r lost of head - tail_product
  const double s = kernel_sin(r, t), c = kernel_cos(r, t);
  switch (static_cast<long>(n) & 3) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

/// sin and cos [-] of a + b [rad] from sin a, cos a (`a_sc`) and |b| <= pi/4 by the addition
/// formulas on b's kernels, without a reduction: about half of sine_cosine's cost, for the pitch
/// law, whose angle moves from a known start by rate * elapsed time. Within 2^-51 absolute of
/// sin(a + b) and cos(a + b) (a_sc's and the kernels' 1 ulp, the products' and the sum's roundings;
/// measured 2.5e-16). A larger |b| (or NaN) falls back to sine_cosine(a + b), so `a` [rad] is
/// needed too.
inline SineCosine sine_cosine_of_sum(double a, const SineCosine& a_sc, double b) {
  using namespace sine_cosine_detail;
  constexpr double kKernelRange_rad = std::numbers::pi / 4;
  if (!(std::abs(b) <= kKernelRange_rad)) return sine_cosine(a + b);
  const double s = kernel_sin(b, 0.0), c = kernel_cos(b, 0.0);
  return {a_sc.sin * c + a_sc.cos * s, a_sc.cos * c - a_sc.sin * s};
}

}  // namespace theo
