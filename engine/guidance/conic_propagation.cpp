#include "engine/guidance/conic_propagation.hpp"

#include <cmath>

namespace theo {

namespace {
/// |z| below which C and S come from their series: the closed forms lose about
/// log10(1/|z|) digits to cancellation there, the series' fourth terms are below 1e-16 of the first.
constexpr double kSeriesLimit = 1e-3;
constexpr int kMaxNewtonSteps = 50;
/// |1 / semi-major axis| below which an orbit counts as parabolic for the first guess [1/m]
/// (a semi-major axis beyond 1e12 m).
constexpr double kParabolicAlpha_1_m = 1e-12;
constexpr double kRelativeTolerance = 1e-13;
constexpr double kAbsoluteTolerance_sqrt_m = 1e-12;
}  // namespace

Stumpff stumpff(double z) {
  if (std::abs(z) < kSeriesLimit) {
    return {0.5 - z * (1.0 / 24.0 - z * (1.0 / 720.0 - z / 40320.0)),
            1.0 / 6.0 - z * (1.0 / 120.0 - z * (1.0 / 5040.0 - z / 362880.0))};
  }
  if (z > 0.0) {
    const double w = std::sqrt(z);
    return {(1.0 - std::cos(w)) / z, (w - std::sin(w)) / (z * w)};
  }
  const double w = std::sqrt(-z);
  return {(std::cosh(w) - 1.0) / -z, (std::sinh(w) - w) / (-z * w)};
}

ConicState propagate_conic(const Eigen::Vector3d& r0_m, const Eigen::Vector3d& v0_m_s, double dt_s, double mu_m3_s2,
                           double anomaly_guess_sqrt_m) {
  const double r0 = r0_m.norm();
  const double sqrt_mu = std::sqrt(mu_m3_s2);
  const double radial_term = r0_m.dot(v0_m_s) / sqrt_mu;           // r0 . v0 / sqrt(mu) [sqrt(m)]
  const double alpha = 2.0 / r0 - v0_m_s.squaredNorm() / mu_m3_s2;  // 1 / semi-major axis [1/m]
  double chi = anomaly_guess_sqrt_m;
  if (chi == 0.0) {
    if (alpha > kParabolicAlpha_1_m) {
      chi = sqrt_mu * dt_s * alpha;  // an ellipse: the mean motion's share of the orbit
    } else if (alpha < -kParabolicAlpha_1_m) {
      // A hyperbola (Vallado, Fundamentals of Astrodynamics and Applications, 4th ed., Algorithm 8):
      // chi grows with the log of the time, which the elliptic guess overshoots into overflow.
      const double a = 1.0 / alpha, sign = dt_s >= 0.0 ? 1.0 : -1.0;
      chi = sign * std::sqrt(-a) *
            std::log((-2.0 * mu_m3_s2 * alpha * dt_s) /
                     (r0_m.dot(v0_m_s) + sign * std::sqrt(-mu_m3_s2 * a) * (1.0 - r0 * alpha)));
    }
    if (!(std::isfinite(chi) && chi != 0.0)) chi = sqrt_mu * dt_s / r0;  // near a parabola: first order
  }
  ConicState out;
  Stumpff cs{0.5, 1.0 / 6.0};
  double r = r0;
  for (int k = 0; k < kMaxNewtonSteps; ++k) {
    const double chi2 = chi * chi;
    cs = stumpff(alpha * chi2);
    // Kepler's equation in chi: sqrt(mu) dt = radial_term chi^2 C + (1 - alpha r0) chi^3 S + r0 chi,
    // whose derivative in chi is the radius r(chi).
    const double f = radial_term * chi2 * cs.c + (1.0 - alpha * r0) * chi2 * chi * cs.s + r0 * chi - sqrt_mu * dt_s;
    r = radial_term * chi * (1.0 - alpha * chi2 * cs.s) + (1.0 - alpha * r0) * chi2 * cs.c + r0;
    const double step = f / r;
    chi -= step;
    if (std::abs(step) <= kRelativeTolerance * std::abs(chi) + kAbsoluteTolerance_sqrt_m) {
      out.converged = true;
      break;
    }
  }
  const double chi2 = chi * chi;
  cs = stumpff(alpha * chi2);
  const double f = 1.0 - chi2 / r0 * cs.c;
  const double g = dt_s - chi2 * chi * cs.s / sqrt_mu;
  out.r_m = f * r0_m + g * v0_m_s;
  const double r1 = out.r_m.norm();
  const double f_dot = sqrt_mu / (r1 * r0) * (alpha * chi2 * chi * cs.s - chi);
  const double g_dot = 1.0 - chi2 / r1 * cs.c;
  out.v_m_s = f_dot * r0_m + g_dot * v0_m_s;
  out.universal_anomaly_sqrt_m = chi;
  return out;
}

}  // namespace theo
