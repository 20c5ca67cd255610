#pragma once
/// One Dormand–Prince 5(4) step (Dormand & Prince 1980; Hairer, Nørsett & Wanner I, Table II.5.2):
/// 7 stages, the last at the new point (first-same-as-last), so 6 new evaluations per step; the
/// 5th-order solution is propagated, the embedded 4th-order one estimates the error, and the
/// step carries Hairer's 4th-order continuous extension.
#include "engine/integrators/error_control.hpp"
#include "engine/integrators/step_attempt.hpp"

namespace theo::ode {

namespace dormand_prince45 {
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
/// The error estimate's order (the controller's exponent is 1/5).
inline constexpr int kErrorOrder = 4;
inline constexpr int kEvaluations = 6;
}  // namespace dormand_prince45

/// Attempts the step (t, y) -> t + h given k1 = f(t, y); fills `out`, and `d`'s interpolant
/// (y0, y1, f0, f1 and the continuous-extension coefficients; times are the caller's).
template <int N, int F, class Rhs>
void dormand_prince45_step(Rhs& f, double t, const Vec<N>& y, const Vec<N>& k1, double h,
                           const ErrorControl<N, F>& ec, StepAttempt<N>& out, DenseStep<N>& d) {
  using namespace dormand_prince45;
  Vec<N> k2, k3, k4, k5, k6;
  Vec<N> ys = y;  // stage state: only its first F components change (set_stage_state)
  set_stage_state<N, F>(ys, y, h * (a21 * k1));
  f(t + c2 * h, ys, k2);
  set_stage_state<N, F>(ys, y, h * (a31 * k1 + a32 * k2));
  f(t + c3 * h, ys, k3);
  set_stage_state<N, F>(ys, y, h * (a41 * k1 + a42 * k2 + a43 * k3));
  f(t + c4 * h, ys, k4);
  set_stage_state<N, F>(ys, y, h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
  f(t + c5 * h, ys, k5);
  set_stage_state<N, F>(ys, y, h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
  f(t + h, ys, k6);
  out.y1 = y + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
  f(t + h, out.y1, out.f1);
  out.evaluations = kEvaluations;
  const Vec<F> err =
      (h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * out.f1)).template head<F>();
  out.error_norm = error_norm(err, y, out.y1, ec);
  out.error_order = kErrorOrder;
  d.form = DenseForm::DormandPrince;
  d.r3 = h * k1 - (out.y1 - y);
  d.r4 = (out.y1 - y) - h * out.f1 - d.r3;
  d.r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * out.f1);
}

}  // namespace theo::ode
