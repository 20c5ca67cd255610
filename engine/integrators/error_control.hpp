#pragma once
/// Local-error measurement and step-size control shared by the error-controlled methods.
#include <algorithm>
#include <cmath>

#include "engine/integrators/dense_step.hpp"

namespace theo::ode {

/// Error weights: components whose tolerance is infinite are not error-controlled (quadratures).
template <int N>
struct ErrorControl {
  double rtol = 1e-9;
  Vec<N> atol;
  Vec<N> controlled;  ///< 1 for error-controlled components, 0 otherwise
};

/// Step-size controller constants (Hairer, Nørsett & Wanner I, §II.4): the next step is
/// h · clamp(kSafetyFactor · err^(-1/(q+1)), kMinStepFactor, kMaxStepFactor) for an error
/// estimate of order q.
inline constexpr double kSafetyFactor = 0.9;
inline constexpr double kMinStepFactor = 0.2;
inline constexpr double kMaxStepFactor = 5.0;

/// Root-mean-square of the local error estimate `err` in units of the allowed error
/// atol + rtol max(|y|, |y_new|), over all components (uncontrolled ones contribute 0):
/// <= 1 means the step is accepted.
template <int N>
double error_norm(const Vec<N>& err, const Vec<N>& y, const Vec<N>& y_new, const ErrorControl<N>& ec) {
  double norm2 = 0.0;
  for (int i = 0; i < N; ++i) {
    const double sc = ec.atol[i] + ec.rtol * std::max(std::abs(y[i]), std::abs(y_new[i]));
    const double e = ec.controlled[i] * err[i] / sc;
    norm2 += e * e;
  }
  return std::sqrt(norm2 / N);
}

/// Factor by which the step that produced `enorm` (error estimate of order q, exponent
/// 1 / (q + 1)) may be scaled for the next one.
inline double step_factor(double enorm, double exponent) {
  if (enorm == 0.0) return kMaxStepFactor;
  return std::clamp(kSafetyFactor * std::pow(enorm, -exponent), kMinStepFactor, kMaxStepFactor);
}

}  // namespace theo::ode
