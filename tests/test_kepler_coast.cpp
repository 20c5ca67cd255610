/// A thrust-free, drag-free coast integrated with ode::integrate_segment on (r, v) under
/// Planet::gravity, compared with an independent two-body Kepler propagation (J2 = 0), and the
/// J2 nodal regression against the first-order secular rate -1.5 n J2 (R/p)^2 cos i.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "engine/integrators/ode.hpp"
#include "engine/models/planet.hpp"
#include "tests/kepler_orbit.hpp"

namespace {

using namespace theo;
using theo::test::Elements;
using theo::test::kepler_state;
constexpr double kPi = std::numbers::pi;
using State = ode::Vec<6>;

struct Coast {
  const Planet& planet;
  void operator()(double, const State& y, State& dy) const {
    dy.head<3>() = y.tail<3>();
    dy.tail<3>() = planet.gravity(y.head<3>());
  }
};

struct NoWitness {
  void operator()(double, const State&, std::array<double, 0>&) const {}
};

ode::ErrorControl<6> coast_control(double rtol) {
  ode::ErrorControl<6> ec;
  ec.rtol = rtol;
  ec.atol << 1e-6, 1e-6, 1e-6, 1e-9, 1e-9, 1e-9;
  return ec;
}

}  // namespace

TEST_CASE("kepler coast: integrated two-body coast matches Kepler's equation after 5 hours",
          "[kepler]") {
  const auto method = GENERATE(IntegratorMethod::DormandPrince45, IntegratorMethod::FixedRk4);
  INFO((method == IntegratorMethod::DormandPrince45 ? "DormandPrince45" : "FixedRk4"));
  const Planet planet(non_rotating(without_j2(spherical(wgs84_constants()))), GravityModelKind::CentralJ2);
  const double mu = planet.gm_m3_s2();
  // Elliptic orbit: a = 8000 km, e = 0.15 (perigee radius 6800 km, above the surface).
  const Elements el0{8000e3, 0.15, 51.6 * kPi / 180, 30.0 * kPi / 180, 40.0 * kPi / 180, 10.0 * kPi / 180};
  REQUIRE(el0.a * (1 - el0.e) > planet.constants().equatorial_radius_m);
  Eigen::Vector3d r0, v0;
  kepler_state(el0, mu, r0, v0);

  const double t_end = 5.0 * 3600.0;  // ~2.5 periods (period 7121 s)
  Coast f{planet};
  NoWitness w;
  auto on_step = [](const ode::DenseStep<6>&) {};
  IntegratorOptions o;
  o.method = method;
  o.fixed_step_s = 1.0;
  o.max_step_s = 300.0;
  ode::StepperState<6> st;
  double t = 0.0;
  State y;
  y << r0, v0;
  const auto res = ode::integrate_segment<6, 0>(f, w, on_step, t, y, t_end, o, coast_control(1e-12), st);
  REQUIRE(res.end == ode::SegmentEnd::ReachedEnd);
  REQUIRE(t == t_end);

  Elements el = el0;
  el.mean_anomaly += std::sqrt(mu / (el0.a * el0.a * el0.a)) * t_end;
  Eigen::Vector3d r_k, v_k;
  kepler_state(el, mu, r_k, v_k);
  const double dr = (y.head<3>() - r_k).norm(), dv = (y.tail<3>() - v_k).norm();
  INFO("position error " << dr << " m, velocity error " << dv << " m/s");
  // Bounds: DP45 at rtol 1e-12 keeps the global error to ~1e-12 |r| per step over ~500 steps and
  // the along-track error grows linearly (energy error -> period error): < 1e-9 |r| ~ 1 cm is
  // generous and still 4 orders below what a wrong gravity sign/scale or a mis-stepped state
  // would give. RK4 at 1 s: phase error per revolution ~ (n h)^4 n T / 120 ~ 1e-13, i.e. well
  // under the same bound. Velocity: the same relative bound times |v| (~7.7 km/s): 1e-5 m/s.
  CHECK(dr < 1e-2);
  CHECK(dv < 1e-5);
  // The counters agree with what was integrated.
  CHECK(st.accepted_steps > 0);
}

TEST_CASE("kepler coast: J2 regresses the node at -1.5 n J2 (R/p)^2 cos i", "[kepler]") {
  PlanetConstants c = wgs84_constants();
  c.rotation_rate_rad_s = 0.0;  // gravity is inertial; rotation plays no part
  const Planet planet(c, GravityModelKind::CentralJ2);
  const double mu = planet.gm_m3_s2(), R = c.equatorial_radius_m, J2 = c.j2;
  const Elements el0{7000e3, 0.001, 51.6 * kPi / 180, 30.0 * kPi / 180, 0.0, 0.0};
  Eigen::Vector3d r0, v0;
  kepler_state(el0, mu, r0, v0);

  Coast f{planet};
  NoWitness w;
  auto on_step = [](const ode::DenseStep<6>&) {};
  IntegratorOptions o;
  o.max_step_s = 60.0;
  ode::StepperState<6> st;
  double t = 0.0;
  State y;
  y << r0, v0;
  // Sample the osculating node every 60 s over one day and fit a straight line: the short-period
  // J2 terms (amplitude ~ J2 (R/a)^2 ~ 1e-3 rad) average out over the ~15 revolutions.
  double s_t = 0, s_o = 0, s_tt = 0, s_to = 0, n_pts = 0, raan_prev = el0.raan, unwrap = 0;
  double i_min = 10, i_max = -10, a_sum = 0;
  for (int k = 0; k <= 1440; ++k) {
    if (k > 0) {
      const auto res = ode::integrate_segment<6, 0>(f, w, on_step, t, y, 60.0 * k, o, coast_control(1e-11), st);
      REQUIRE(res.end == ode::SegmentEnd::ReachedEnd);
    }
    const Eigen::Vector3d r = y.head<3>(), v = y.tail<3>();
    const Eigen::Vector3d h = r.cross(v);
    double raan = std::atan2(h.x(), -h.y());
    if (raan - raan_prev > kPi) unwrap -= 2 * kPi;
    if (raan - raan_prev < -kPi) unwrap += 2 * kPi;
    raan_prev = raan;
    raan += unwrap;
    const double inc = std::acos(h.z() / h.norm());
    i_min = std::min(i_min, inc);
    i_max = std::max(i_max, inc);
    a_sum += 1.0 / (2.0 / r.norm() - v.squaredNorm() / mu);
    s_t += t, s_o += raan, s_tt += t * t, s_to += t * raan, n_pts += 1;
  }
  const double rate = (n_pts * s_to - s_t * s_o) / (n_pts * s_tt - s_t * s_t);
  const double a = a_sum / n_pts;  // mean of the osculating semi-major axis
  const double e = el0.e, p = a * (1 - e * e), n = std::sqrt(mu / (a * a * a));
  const double i_mean = 0.5 * (i_min + i_max);
  const double expected = -1.5 * n * J2 * (R / p) * (R / p) * std::cos(i_mean);
  INFO("fitted " << rate << " rad/s, secular " << expected << " rad/s");
  // Tolerance 1 %: the first-order secular rate neglects O(J2) corrections (relative ~J2 (R/a)^2
  // times factors of a few, ~0.3 %) and the osculating/mean element difference of a; a wrong
  // J2 factor (e.g. J2/2, or a missing 3/2) or sign would miss by >= 30 %.
  CHECK(rate == Approx(expected).epsilon(0.01));
  // J2 has no secular effect on the inclination: it only oscillates (short period, ~1e-4 rad).
  CHECK(i_max - i_min < 1e-3);
}
