#pragma once
/// What one Runge–Kutta step attempt returns to the driver (engine/integrators/ode.hpp).
#include <limits>

#include "engine/integrators/dense_step.hpp"

namespace theo::ode {

template <int N>
struct StepAttempt {
  Vec<N> y1;  ///< state at the step's end
  Vec<N> f1;  ///< f(t + h, y1): the next step's first stage (first-same-as-last)
  /// Local error estimate in units of the allowed error (<= 1: acceptable); NaN for a method
  /// without error estimate (fixed-step RK4).
  double error_norm = std::numeric_limits<double>::quiet_NaN();
  int error_order = 0;  ///< order q of the error estimate (the controller scales by err^(-1/(q+1)))
  int evaluations = 0;          ///< right-hand-side evaluations the attempt cost
};

}  // namespace theo::ode
