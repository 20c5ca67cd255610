/// BoosterStepCurve, the booster curves' projection over one integration step: the curves' values at
/// both ends, their integrals against 1 and t over the step (closed forms of a piecewise-linear
/// curve), and the curves themselves on a step inside one segment.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>

#include "engine/core/units.hpp"
#include "engine/models/propulsion.hpp"

namespace {

using namespace theo;

/// Thrust [N] of the test motor at motor time t [s] (the curve below, linear between its nodes).
double curve_thrust_n(double t) {
  if (t <= 10.0) return 1.0e7 + 2.0e5 * t;            // 1.0e7 -> 1.2e7
  if (t <= 14.0) return 1.2e7 - 1.0e6 * (t - 10.0);   // 1.2e7 -> 8.0e6
  return 8.0e6 - 5.0e5 * (t - 14.0);                   // 8.0e6 -> 0 at 30 s
}

/// Integral of the piecewise-linear curve times t^k over [a, b] (k = 0, 1), by its pieces: the
/// trapezoid rule and, for t times a line, Simpson's rule, both exact there.
double curve_moment(double a, double b, int k) {
  const std::array<double, 5> nodes{a, 10.0, 14.0, b, 0.0};
  double sum = 0.0;
  for (int i = 0; i + 1 < 4; ++i) {
    const double lo = std::max(a, nodes[i]), hi = std::min(b, nodes[i + 1]);
    if (!(hi > lo)) continue;
    const double m = 0.5 * (lo + hi);
    const auto f = [&](double t) { return curve_thrust_n(t) * (k == 0 ? 1.0 : t); };
    sum += (hi - lo) / 6.0 * (f(lo) + 4.0 * f(m) + f(hi));
  }
  return sum;
}

/// Integral of the cubic over [a, b] times t^k by 3-point Gauss-Legendre (exact to degree 5).
template <class F>
double gauss_moment(const F& f, double a, double b, int k) {
  const double x = std::sqrt(0.6), half = 0.5 * (b - a), mid = 0.5 * (a + b);
  const std::array<double, 3> nodes{-x, 0.0, x}, weights{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double t = mid + half * nodes[i];
    sum += weights[i] * f(t) * (k == 0 ? 1.0 : t);
  }
  return half * sum;
}

BoosterSet test_boosters() {
  SolidMotorSpec motor;
  motor.name = "test motor";
  motor.vacuum_thrust_n = Table1D({0.0, 10.0, 14.0, 30.0}, {1.0e7, 1.2e7, 8.0e6, 0.0}, "test curve");
  motor.vacuum_isp_s = 250.0;
  motor.nozzle_exit_area_m2 = 5.0;
  BoosterSet b;
  b.motor = motor;
  b.count = 1;
  return b;
}

}  // namespace

TEST_CASE("booster step curve: the curves' ends and integrals over a step across breakpoints", "[propulsion]") {
  const BoosterCurve curve(test_boosters());
  // Steps across one breakpoint (10 s), across two (10 s, 14 s), and across 14 s from inside a segment.
  const auto [t0, h] = GENERATE(std::pair{8.5, 3.0}, std::pair{9.0, 6.5}, std::pair{11.0, 3.5});
  INFO("step from " << t0 << " s, " << h << " s long");
  std::size_t cursor = 0;
  const std::optional<BoosterStepCurve> step = curve.over_step(t0, h, cursor);
  REQUIRE(step.has_value());
  const double t1 = t0 + h;
  const double ve = 250.0 * units::kStandardGravity_m_s2;
  const auto thrust = [&](double t) { return step->at(t, 0.0).thrust_n; };
  const auto flow = [&](double t) { return step->at(t, 0.0).mass_flow_kg_s; };
  // Pinned ends: the curves' own values (the right-hand side is continuous from step to step).
  CHECK(thrust(t0) == Approx(curve_thrust_n(t0)).epsilon(1e-14));
  CHECK(thrust(t1) == Approx(curve_thrust_n(t1)).epsilon(1e-14));
  CHECK(flow(t0) == Approx(curve_thrust_n(t0) / ve).epsilon(1e-14));
  // The impulse and propellant over the step, and their first moment, are the curves'.
  for (int k = 0; k < 2; ++k) {
    INFO("moment " << k);
    CHECK(gauss_moment(thrust, t0, t1, k) == Approx(curve_moment(t0, t1, k)).epsilon(1e-13));
    CHECK(gauss_moment(flow, t0, t1, k) == Approx(curve_moment(t0, t1, k) / ve).epsilon(1e-13));
  }
  // The ambient-pressure loss is subtracted after the projection, as from the curve.
  CHECK(step->at(t0 + 0.5 * h, 4.0e4).thrust_n == Approx(thrust(t0 + 0.5 * h) - 4.0e4 * 5.0).epsilon(1e-14));
}

TEST_CASE("booster step curve: none on a step inside one segment, which reads the curve itself", "[propulsion]") {
  const BoosterCurve curve(test_boosters());
  std::size_t cursor = 0;
  CHECK_FALSE(curve.over_step(2.0, 5.0, cursor).has_value());
  CHECK_FALSE(curve.over_step(10.0, 4.0, cursor).has_value());  // from one breakpoint to the next
  CHECK_FALSE(curve.over_step(11.0, 3.0, cursor).has_value());  // ending on one
  CHECK(curve.over_step(10.0, 4.5, cursor).has_value());
}
