#pragma once
/// One classical Runge–Kutta 4 step, with the end derivative f1 = f(t + h, y1) evaluated for the
/// next step (first-same-as-last) and the cubic Hermite dense output: 4 new evaluations.
///
/// Two uses:
///  - fixed step (thesis §5.2's integrator, `IntegratorMethod::FixedRk4`): no error test;
///  - error-controlled "RK4(3)" for steps that a time event forces short
///    (`IntegratorOptions::low_order_forced_steps`): the FSAL stage gives an embedded 3rd-order
///    solution y^ = y + h/6 (k1 + 2 k2 + 2 k3 + f1), whose weights (1/6, 1/3, 1/3, 0, 1/6) on
///    the nodes (0, 1/2, 1/2, 1, 1) satisfy the four 3rd-order conditions (sum b = 1,
///    sum b c = 1/2, sum b c^2 = 1/3, sum b a c = 1/6); so y1 - y^ = h/6 (k4 - f1) is an O(h^4)
///    estimate of the local error, at no extra evaluation.
/// Why the second use: a solid motor's thrust curve has a breakpoint every 1–4 s (59 for the
/// RSRM), each a forced step end, so in the booster phase most steps are far shorter than the
/// tolerance would allow Dormand–Prince 5(4); many of them pass the same error test with this
/// 4th-order step at 4 evaluations instead of 6.
#include "engine/integrators/error_control.hpp"
#include "engine/integrators/step_attempt.hpp"

namespace theo::ode {

namespace classical_rk4 {
inline constexpr int kEvaluations = 4;
/// The embedded estimate's order (the controller's exponent is 1/4).
inline constexpr int kErrorOrder = 3;
}  // namespace classical_rk4

/// Takes the step (t, y) -> t + h given k1 = f(t, y); fills `out` (with the RK4(3) error norm
/// when `ec` is given, NaN otherwise) and `d`'s form.
template <int N, int F, class Rhs>
void classical_rk4_step(Rhs& f, double t, const Vec<N>& y, const Vec<N>& k1, double h,
                        const ErrorControl<N, F>* ec, StepAttempt<N>& out, DenseStep<N>& d) {
  Vec<N> k2, k3, k4;
  Vec<N> ys = y;  // stage state: only its first F components change (set_stage_state)
  set_stage_state<N, F>(ys, y, (0.5 * h) * k1);
  f(t + 0.5 * h, ys, k2);
  set_stage_state<N, F>(ys, y, (0.5 * h) * k2);
  f(t + 0.5 * h, ys, k3);
  set_stage_state<N, F>(ys, y, h * k3);
  f(t + h, ys, k4);
  out.y1 = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  f(t + h, out.y1, out.f1);
  out.evaluations = classical_rk4::kEvaluations;
  out.error_order = classical_rk4::kErrorOrder;
  out.error_norm = ec ? error_norm(Vec<F>(((h / 6.0) * (k4 - out.f1)).template head<F>()), y, out.y1, *ec)
                      : std::numeric_limits<double>::quiet_NaN();
  d.form = DenseForm::Hermite;
}

}  // namespace theo::ode
