#pragma once
/// The dense output of one accepted integration step: a polynomial valid on [t0, t0 + h],
/// evaluated on the part [t_begin, t_end] the trajectory used (a step cut short by an event).
#include <Eigen/Core>

namespace theo::ode {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

/// Which interpolant a step carries.
enum class DenseForm {
  /// Cubic Hermite on (y0, f0, y1, f1): 3rd order, for classical RK4 steps.
  Hermite,
  /// Hairer's 4th-order continuous extension of Dormand–Prince 5(4) (dopri5.f, CONTD5).
  DormandPrince,
};

template <int N>
struct DenseStep {
  DenseForm form = DenseForm::Hermite;
  double t0 = 0, h = 0;           ///< the step the polynomial belongs to [s]
  double t_begin = 0, t_end = 0;  ///< the part of it the trajectory used [s]
  Vec<N> y0, y1, f0, f1;          ///< end states and derivatives (Hermite) …
  Vec<N> r3, r4, r5;              ///< … and Dormand–Prince continuous-extension coefficients

  Vec<N> at(double t) const {
    const double th = (t - t0) / h, th1 = 1.0 - th;
    if (form == DenseForm::DormandPrince) {
      const Vec<N> r2 = y1 - y0;
      return y0 + th * (r2 + th1 * (r3 + th * (r4 + th1 * r5)));
    }
    const double h00 = (1 + 2 * th) * th1 * th1, h10 = th * th1 * th1;
    const double h01 = th * th * (3 - 2 * th), h11 = -th * th * th1;
    return h00 * y0 + (h10 * h) * f0 + h01 * y1 + (h11 * h) * f1;
  }
};

}  // namespace theo::ode
