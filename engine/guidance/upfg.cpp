#include "engine/guidance/upfg.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/units.hpp"
#include "engine/guidance/conic_propagation.hpp"

namespace theo {

namespace {

/// Phases the law models at most (a core stage and the one after it, with margin).
constexpr std::size_t kMaxBurns = 4;

Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& w) {
  const double n = w.norm();
  return n > 0.0 ? Eigen::Vector3d(w / n) : Eigen::Vector3d::Zero();
}

/// The burn's thrust integrals over the time to go (Equation Document 24's constant-thrust forms):
/// L = int a, J = int a t, S = int int a, Q = int int a t, P and H the second-order terms of the
/// turning thrust, with a the thrust acceleration and t from now.
struct ThrustIntegrals {
  double l = 0, j = 0, s = 0, q = 0, p = 0, h = 0;
  double t_go_s = 0;
};

ThrustIntegrals thrust_integrals(std::span<const GuidedBurn> burns, double v_go_m_s) {
  ThrustIntegrals out;
  double l_left = v_go_m_s;  // velocity still to come from the phases after the ones counted
  double t_before = 0.0;     // time to go at the start of the phase [s]
  const std::size_t n = std::min(burns.size(), kMaxBurns);
  for (std::size_t i = 0; i < n; ++i) {
    const GuidedBurn& b = burns[i];
    const double ve = b.thrust_n / b.mass_flow_kg_s;        // exhaust velocity [m/s]
    const double tau = b.start_mass_kg / b.mass_flow_kg_s;  // time to burn the whole mass [s]
    const double l_phase = -ve * std::log1p(-b.burn_time_s / tau);
    const bool last = i + 1 == n;
    double li, tb;
    if (l_left <= l_phase || last) {  // cutoff in this phase: its burn time from what is left (past
      // its propellant in the last phase when it has too little: the flight then runs dry, status depleted)
      li = l_left;
      tb = tau * -std::expm1(-li / ve);
    } else {
      li = l_phase;
      tb = b.burn_time_s;
    }
    double ji = tau * li - ve * tb;
    double si = -ji + tb * li;
    double qi = si * (tau + t_before) - 0.5 * ve * tb * tb;
    double pi = qi * (tau + t_before) - 0.5 * ve * tb * tb * (tb / 3.0 + t_before);
    ji += li * t_before;
    si += out.l * tb;
    qi += out.j * tb;
    pi += out.h * tb;
    out.l += li, out.j += ji, out.s += si, out.q += qi, out.p += pi;
    t_before += tb;
    out.h = out.j * t_before - out.q;
    l_left -= li;
    if (l_left <= 0.0) break;
  }
  out.t_go_s = t_before;
  return out;
}

bool finite(const Eigen::Vector3d& w) { return w.allFinite(); }

}  // namespace

std::optional<Eigen::Vector3d> plane_normal_of_inclination(const Eigen::Vector3d& r, double inclination_rad,
                                                           const Eigen::Vector3d& h_now) {
  // h = (sin i sin W, -sin i cos W, cos i) for the ascending node's right ascension W; h . r = 0
  // gives rho sin(W - psi) sin i = -z cos i with rho, psi the polar form of r's x, y.
  const double si = std::sin(inclination_rad), ci = std::cos(inclination_rad);
  const double rho = std::hypot(r.x(), r.y()), psi = std::atan2(r.y(), r.x());
  const double s = -r.z() * ci / (rho * si);
  if (!(std::abs(s) <= 1.0)) return std::nullopt;
  std::optional<Eigen::Vector3d> best;
  for (const double node : {psi + std::asin(s), psi + units::kPi - std::asin(s)}) {
    const Eigen::Vector3d h(si * std::sin(node), -si * std::cos(node), ci);
    if (!best || -best->dot(h_now) < h.dot(h_now)) best = -h;
  }
  return best;
}

UpfgMemory upfg_first_guess(const UpfgTarget& target, double t_s, const Eigen::Vector3d& r_m,
                            const Eigen::Vector3d& v_m_s, double range_angle_rad) {
  const Eigen::Vector3d& iy = target.plane_normal;
  const Eigen::Vector3d ix0 = r_m.normalized();
  const Eigen::Vector3d iz0 = ix0.cross(iy).normalized();  // downrange in the plane
  UpfgMemory m;
  m.t_s = t_s;
  m.v_m_s = v_m_s;
  m.r_desired_m = target.radius_m * (std::cos(range_angle_rad) * ix0 + std::sin(range_angle_rad) * iz0);
  const Eigen::Vector3d ix = m.r_desired_m.normalized(), iz = ix.cross(iy);
  const Eigen::Vector3d v_desired =
      target.speed_m_s * (std::sin(target.flight_path_angle_rad) * ix + std::cos(target.flight_path_angle_rad) * iz);
  m.v_go_m_s = v_desired - v_m_s;
  m.r_predicted_m = m.r_desired_m;
  return m;
}

UpfgCycle upfg_cycle(std::span<const GuidedBurn> burns, const UpfgTarget& target, const GuidanceGravity& gravity,
                     double t_s, const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& g,
                     UpfgMemory& m) {
  UpfgCycle out;
  // 1. The velocity thrust gave since the last cycle: the change of v less gravity's (trapezoid).
  const double dt = t_s - m.t_s;
  if (dt > 0.0) m.v_go_m_s -= (v - m.v_m_s) - 0.5 * (g + m.gravity_m_s2) * dt;

  // 2. Burn time and thrust integrals for |v_go|.
  const ThrustIntegrals ti = thrust_integrals(burns, m.v_go_m_s.norm());
  const double t_go = ti.t_go_s;

  // 3. Steering: lambda along v_go; lambda_dot turns the thrust so the burn's position integral
  // reaches the desired cutoff position, its downrange component left free (range-free ascent).
  const Eigen::Vector3d& iy = target.plane_normal;
  const Eigen::Vector3d lambda = m.v_go_m_s.normalized();
  if (m.t_go_s > 0.0) m.r_gravity_m *= (t_go / m.t_go_s) * (t_go / m.t_go_s);
  Eigen::Vector3d r_go = m.r_desired_m - (r + v * t_go + m.r_gravity_m);
  const Eigen::Vector3d iz = m.r_desired_m.cross(iy).normalized();
  const Eigen::Vector3d r_go_xy = r_go - iz.dot(r_go) * iz;
  const double r_go_z = (ti.s - lambda.dot(r_go_xy)) / lambda.dot(iz);
  r_go = r_go_xy + r_go_z * iz + m.r_bias_m;
  const double j_over_l = ti.j / ti.l;
  const Eigen::Vector3d lambda_dot = (r_go - ti.s * lambda) / (ti.q - ti.s * j_over_l);
  out.steering = {lambda, lambda_dot, t_s + j_over_l};

  // The thrust integrals of the turning direction (its angle phi from lambda, closing at rate
  // phi_dot): the velocity and position thrust gives.
  const Eigen::Vector3d i_f = (lambda - lambda_dot * j_over_l).normalized();
  const double phi = std::acos(std::clamp(i_f.dot(lambda), -1.0, 1.0));
  const double phi_dot = -phi / j_over_l;
  const Eigen::Vector3d turn = unit_or_zero(lambda_dot);
  const Eigen::Vector3d v_thrust = (ti.l - 0.5 * ti.l * phi * phi - ti.j * phi * phi_dot - 0.5 * ti.h * phi_dot * phi_dot) * lambda -
                                   (ti.l * phi + ti.j * phi_dot) * turn;
  const Eigen::Vector3d r_thrust = (ti.s - 0.5 * ti.s * phi * phi - ti.q * phi * phi_dot - 0.5 * ti.p * phi_dot * phi_dot) * lambda -
                                   (ti.s * phi + ti.q * phi_dot) * turn;
  const Eigen::Vector3d v_bias = m.v_go_m_s - v_thrust;
  m.r_bias_m = r_go - r_thrust;

  // 4. Gravity over the burn: a conic from the state offset so that it passes the thrust-free
  // path's mean (the document's 0.1, 1/30 and 1.2 weights), or the uniform field.
  Eigen::Vector3d v_grav, r_grav;
  if (gravity.mu_m3_s2 > 0.0) {
    const Eigen::Vector3d rc1 = r - 0.1 * r_thrust - (1.0 / 30.0) * v_thrust * t_go;
    const Eigen::Vector3d vc1 = v + 1.2 * r_thrust / t_go - 0.1 * v_thrust;
    const ConicState c2 = propagate_conic(rc1, vc1, t_go, gravity.mu_m3_s2, m.anomaly_sqrt_m);
    v_grav = c2.v_m_s - vc1;
    r_grav = c2.r_m - rc1 - vc1 * t_go;
    m.anomaly_sqrt_m = c2.converged ? c2.universal_anomaly_sqrt_m : 0.0;
  } else {
    v_grav = gravity.uniform_m_s2 * t_go;
    r_grav = 0.5 * gravity.uniform_m_s2 * t_go * t_go;
  }
  m.r_gravity_m = r_grav;

  // 5. Targeting: the desired cutoff point under the predicted one, in the target plane, and the
  // velocity to be gained to the desired velocity there.
  const Eigen::Vector3d r_p = r + v * t_go + r_grav + r_thrust;
  m.r_predicted_m = r_p;
  m.r_desired_m = target.radius_m * (r_p - r_p.dot(iy) * iy).normalized();
  const Eigen::Vector3d ix = m.r_desired_m.normalized(), iz_d = ix.cross(iy);
  const Eigen::Vector3d v_desired =
      target.speed_m_s * (std::sin(target.flight_path_angle_rad) * ix + std::cos(target.flight_path_angle_rad) * iz_d);
  m.v_go_m_s = v_desired - v - v_grav + v_bias;

  m.t_s = t_s;
  m.v_m_s = v;
  m.gravity_m_s2 = g;
  m.t_go_s = t_go;
  out.t_go_s = t_go;
  out.valid = t_go > 0.0 && std::isfinite(t_go) && finite(lambda) && finite(lambda_dot) && std::isfinite(j_over_l) &&
              finite(m.v_go_m_s) && finite(m.r_bias_m) && finite(m.r_desired_m);
  return out;
}

}  // namespace theo
