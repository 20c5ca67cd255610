#pragma once
/// Local-error measurement and step-size control shared by the error-controlled methods.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "engine/integrators/dense_step.hpp"

namespace theo::ode {

/// Error weights of an N-component system whose first F components are the state proper: the
/// right-hand side reads only them, and only they are error-controlled. Components F..N-1 are
/// quadratures riding along (dq/dt = g(t, y_0..F-1)): integrated with the same weights, never
/// read by f, so the steppers form stage states for the first F only.
template <int N, int F = N>
struct ErrorControl {
  static_assert(F >= 1 && F <= N);
  double rtol = 1e-9;
  Vec<F> atol;  ///< absolute tolerance of each controlled component
};

/// Step-size controller constants (Hairer, Nørsett & Wanner I, §II.4): the next step is
/// h · clamp(kSafetyFactor · err^(-1/(q+1)), kMinStepFactor, kMaxStepFactor) for an error
/// estimate of order q.
inline constexpr double kSafetyFactor = 0.9;
inline constexpr double kMinStepFactor = 0.2;
inline constexpr double kMaxStepFactor = 5.0;

/// Root-mean-square of the local error estimate `err` of the F controlled components in units of
/// the allowed error atol + rtol max(|y|, |y_new|), over all N components (the quadratures count
/// as zero error): <= 1 means the step is accepted.
template <int N, int F>
double error_norm(const Vec<F>& err, const Vec<N>& y, const Vec<N>& y_new, const ErrorControl<N, F>& ec) {
  double norm2 = 0.0;
  for (int i = 0; i < F; ++i) {
    const double sc = ec.atol[i] + ec.rtol * std::max(std::abs(y[i]), std::abs(y_new[i]));
    const double e = err[i] / sc;
    norm2 += e * e;
  }
  return std::sqrt(norm2 / N);
}

/// The stage state y + (increment's first F components), with the quadratures' entries left at
/// y's: the right-hand side never reads them (ErrorControl), so they are not formed. Forced inline
/// (Eigen's macro): out of line, its calls cost 2.3 % of a sweep's instructions.
template <int N, int F, class Increment>
EIGEN_STRONG_INLINE void set_stage_state(Vec<N>& stage, const Vec<N>& y, const Increment& increment) {
  stage.template head<F>() = y.template head<F>() + increment.template head<F>();
}

/// Newton steps of inverse_root: a step-size factor needs a few digits, not 16 (the safety factor
/// is 0.9, the error estimate itself good to a factor of ~2), so three steps (relative error
/// <= 3e-6) instead of the five that reach rounding; they lie on the chain into the next step's
/// stages, and the two saved cost 1.4 % of a sweep's wall time (bench/README.md, issue 10).
inline constexpr int kInverseRootNewtonSteps = 3;

/// x^(-1/N) [-] for finite normal x > 0, within 3e-6 relative. std::pow cost ~200 instructions
/// per step (2.6 % of a Table 2.4 sweep's); this costs a fifth of that. The start value reads
/// log2 x off the bit pattern (exponent plus mantissa: a piecewise-linear log2, within 0.09 of
/// it), so bits(y0) = bits(1) + (bits(1) - bits(x)) / N is within 8 % of the root for N = 4, 5;
/// Newton's step on y^-N = x, y <- y ((N + 1) - x y^N) / N, then about squares the relative
/// error (times (N + 1) / 2) each time: 8 % -> 2e-2 -> 1.1e-3 -> 2.6e-6 (kInverseRootNewtonSteps).
template <int N>
double inverse_root(double x) {
  static_assert(N >= 1);
  const auto one = static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(1.0));
  const auto bits = static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(x));
  double y = std::bit_cast<double>(static_cast<std::uint64_t>(one + (one - bits) / N));
  for (int i = 0; i < kInverseRootNewtonSteps; ++i) {
    double yn = y;
    for (int k = 1; k < N; ++k) yn *= y;  // unrolled: N is a constant
    y *= ((N + 1) - x * yn) * (1.0 / N);
  }
  return y;
}

/// x^(-1/(q+1)) for an error estimate of order q: inverse_root for the orders the steppers have
/// (RK4(3): q = 3, Dormand–Prince 5(4): q = 4), std::pow for any other.
inline double inverse_order_root(double x, int error_order) {
  return error_order == 3   ? inverse_root<4>(x)
         : error_order == 4 ? inverse_root<5>(x)
                            : std::pow(x, -1.0 / (error_order + 1));
}

/// Below (kSafetyFactor / kMaxStepFactor)^(q+1) >= 1.9e-4 (q <= 4) every step factor is clamped
/// to the maximum; this also keeps zero and subnormal norms out of inverse_root's domain.
inline constexpr double kSaturatedErrorNorm = 1e-4;

/// Factor by which the step that produced `enorm` (an error estimate of order `error_order` = q)
/// may be scaled for the next one: kSafetyFactor enorm^(-1/(q+1)), clamped.
inline double step_factor(double enorm, int error_order) {
  if (enorm < kSaturatedErrorNorm) return kMaxStepFactor;
  return std::clamp(kSafetyFactor * inverse_order_root(enorm, error_order), kMinStepFactor, kMaxStepFactor);
}

/// Floor of the previous step's error norm in the predictive factor: a step far inside the
/// tolerance says little about the error's trend (Hairer & Wanner's RADAU5 uses the same 1e-2).
inline constexpr double kPredictiveErrorFloor = 1e-2;

/// Gustafsson's predictive factor (ACM TOMS 20(4), 1994; the `PRED` option of Hairer & Wanner's
/// RADAU5): after an accepted step h with error norm `enorm`, following an accepted step h_previous
/// with `previous_enorm` (floored at kPredictiveErrorFloor), the error's trend per step is
/// extrapolated: kSafetyFactor (h / h_previous) (previous_enorm / enorm^2)^(1/(q+1)), clamped like
/// step_factor. The controller takes the smaller of this and step_factor: where the error
/// constant grows step by step (a stage burning down: the derivatives of T/m grow like m^-(q+2)),
/// the plain factor overshoots and every other step was rejected. For enorm >= kSaturatedErrorNorm
/// (so the ratio below is >= 1e-8, inside inverse_root's domain).
inline double predictive_step_factor(double h, double h_previous, double enorm, double previous_enorm,
                                     int error_order) {
  const double root = inverse_order_root(enorm * enorm / previous_enorm, error_order);
  return std::clamp(kSafetyFactor * (h / h_previous) * root, kMinStepFactor, kMaxStepFactor);
}

}  // namespace theo::ode
