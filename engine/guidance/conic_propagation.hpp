#pragma once
/// Two-body (conic) propagation of a state over a time interval in a central field of parameter
/// mu, by the universal-variable form of Kepler's equation (Bate, Mueller & White, Fundamentals of
/// Astrodynamics, 1971, §4.4; the Lagrange f and g coefficients with the Stumpff functions C and
/// S): one form for ellipses, parabolas and hyperbolas alike, so a guidance prediction from a
/// sub-orbital state (an ellipse through the Earth) or an escaping one needs no case of its own.
#include <Eigen/Core>

namespace theo {

struct ConicState {
  Eigen::Vector3d r_m;    ///< position [m], inertial axes
  Eigen::Vector3d v_m_s;  ///< velocity [m/s], inertial axes
  /// The universal anomaly chi [sqrt(m)] that solved Kepler's equation: the next propagation over
  /// a similar interval starts its Newton iteration from it (a guidance cycle's warm start).
  double universal_anomaly_sqrt_m = 0.0;
  /// Kepler's equation was solved to round-off (Newton converged within its iteration limit).
  bool converged = false;
};

/// The state reached from (r0, v0) after dt [s] under mu [m^3/s^2] alone. `anomaly_guess`: a
/// universal anomaly to start from (0: the classical first guess sqrt(mu) |alpha| dt, alpha =
/// 2/|r0| - |v0|^2/mu). Converged to |d chi| <= 1e-13 |chi| (or 1e-12 sqrt(m)) in at most 50
/// Newton steps; `converged` false otherwise (the state is then the last iterate's).
ConicState propagate_conic(const Eigen::Vector3d& r0_m, const Eigen::Vector3d& v0_m_s, double dt_s, double mu_m3_s2,
                           double anomaly_guess_sqrt_m = 0.0);

/// The Stumpff functions C(z) = (1 - cos sqrt z)/z and S(z) = (sqrt z - sin sqrt z)/sqrt(z)^3 (and
/// their hyperbolic forms for z < 0), by their series near z = 0 where the closed forms cancel.
struct Stumpff {
  double c, s;
};
Stumpff stumpff(double z);

}  // namespace theo
