/// Thrust in vacuum without gravity: dv/dt = T/m, dm/dt = -mdot integrated to burnout must give
/// Tsiolkovsky's dV = Isp g0 ln(m0/mf) (thesis §4.2.4), for a LiquidCluster and for a BoosterSet
/// with a non-constant thrust curve, thrust factor k and burn-time scale s.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>

#include "engine/integrators/ode.hpp"
#include "engine/models/propulsion.hpp"
#include "engine/core/units.hpp"

namespace {

using namespace theo;
using State = ode::Vec<2>;  // speed [m/s], mass [kg]

struct NoWitness {
  void operator()(double, const State&, std::array<double, 0>&) const {}
};

ode::ErrorControl<2> control() {
  ode::ErrorControl<2> ec;
  ec.rtol = 1e-13;
  ec.atol << 1e-9, 1e-9;
  return ec;
}

IntegratorOptions options(IntegratorMethod m) {
  IntegratorOptions o;
  o.method = m;
  o.fixed_step_s = 0.05;
  o.max_step_s = 5.0;
  return o;
}

const char* name(IntegratorMethod m) {
  return m == IntegratorMethod::DormandPrince45 ? "DormandPrince45" : "FixedRk4";
}

}  // namespace

TEST_CASE("rocket equation: a liquid cluster burning to depletion gives Isp g0 ln(m0/mf)", "[rocket]") {
  const auto m = GENERATE(IntegratorMethod::DormandPrince45, IntegratorMethod::FixedRk4);
  INFO(name(m));
  LiquidCluster c;
  c.engine = {"test engine", 2.0e6, 452.0, 1.8};
  c.engine_count = 3;
  c.throttle = 0.85;
  // Closed forms of the cluster itself (thesis Eq. 4.6 in vacuum; mdot = T / (Isp g0)).
  CHECK(c.thrust_n(0.0) == Approx(3 * 0.85 * 2.0e6).epsilon(1e-15));
  CHECK(c.mass_flow_kg_s() == Approx(3 * 0.85 * 2.0e6 / (452.0 * 9.80665)).epsilon(1e-15));
  // Back-pressure loss p_a A_e per engine, not scaled by the throttle.
  CHECK(c.thrust_n(101325.0) == Approx(3 * (0.85 * 2.0e6 - 101325.0 * 1.8)).epsilon(1e-15));

  const double thrust = c.thrust_n(0.0), mdot = c.mass_flow_kg_s();
  const double m_prop = 400000.0, m_dry = 95000.0, m0 = m_dry + m_prop;
  const double t_burn = m_prop / mdot;
  auto f = [&](double, const State& y, State& dy) {
    dy[0] = thrust / y[1];
    dy[1] = -mdot;
  };
  NoWitness w;
  auto on_step = [](const ode::DenseStep<2>&) {};
  ode::StepperState<2> st;
  double t = 0.0;
  State y(0.0, m0);
  const auto res = ode::integrate_segment<2, 0>(f, w, on_step, t, y, t_burn, options(m), control(), st);
  REQUIRE(res.end == ode::SegmentEnd::ReachedEnd);
  const double dv_expected = 452.0 * units::kStandardGravity_m_s2 * std::log(m0 / m_dry);
  // 1e-9 relative: DP45 at rtol 1e-13; RK4 at 0.05 s over ~350 s: the 5th derivative of
  // ln(m0 - mdot t) gives a global error ~ t h^4 max|v^(5)|/120 ~ 1e-11 relative.
  CHECK(y[0] == Approx(dv_expected).epsilon(1e-9));
  CHECK(y[1] == Approx(m_dry).epsilon(1e-12));
}

TEST_CASE("rocket equation: a booster set with a thrust curve, thrust factor and burn-time scale", "[rocket]") {
  const auto m = GENERATE(IntegratorMethod::DormandPrince45, IntegratorMethod::FixedRk4);
  INFO(name(m));
  // A made-up progressive-regressive curve (vacuum thrust [N] vs time [s]).
  SolidMotorSpec motor;
  motor.name = "test motor";
  motor.vacuum_thrust_n = Table1D({0.0, 5.0, 30.0, 80.0, 110.0, 120.0},
                                  {9.0e6, 1.2e7, 1.3e7, 9.0e6, 4.0e6, 0.0}, "test curve");
  motor.vacuum_isp_s = 268.0;
  motor.nozzle_exit_area_m2 = 0.0;
  motor.inert_mass_kg = 90000.0;
  BoosterSet b;
  b.motor = motor;
  b.count = 2;
  b.thrust_factor = 1.15;   // k
  b.burn_time_scale = 0.9;  // s

  // Impulse of the curve by the trapezoid rule (exact for the piecewise-linear interpolant),
  // computed here independently of Table1D::integral.
  const double I0 = 0.5 * (9.0e6 + 1.2e7) * 5 + 0.5 * (1.2e7 + 1.3e7) * 25 + 0.5 * (1.3e7 + 9.0e6) * 50 +
                    0.5 * (9.0e6 + 4.0e6) * 30 + 0.5 * (4.0e6 + 0.0) * 10;
  const double ve = 268.0 * units::kStandardGravity_m_s2;
  // T(t) = k T0(t/s), mdot = T / ve: the impulse and the propellant both scale with k s.
  const double prop_per_motor = 1.15 * 0.9 * I0 / ve;
  CHECK(b.propellant_mass_per_motor_kg() == Approx(prop_per_motor).epsilon(1e-14));
  CHECK(b.burn_time_s() == Approx(0.9 * 120.0).epsilon(1e-15));
  CHECK(b.loaded_mass_kg() == Approx(2 * (90000.0 + prop_per_motor)).epsilon(1e-14));
  const BoosterCurve curve(b);
  std::size_t cursor = 0;
  // Scaled curve: at mission time 0.9 * 30 s the motors are at their 30 s point; mass flow T/ve.
  const BoosterOutput at30 = curve.at(0.9 * 30.0, 0.0, cursor);
  CHECK(at30.thrust_n == Approx(2 * 1.15 * 1.3e7).epsilon(1e-14));
  CHECK(at30.mass_flow_kg_s == Approx(2 * 1.15 * 1.3e7 / ve).epsilon(1e-14));
  // Between breakpoints (motor time 17.5 s, halfway from 1.2e7 N at 5 s to 1.3e7 N at 30 s).
  const BoosterOutput mid = curve.at(0.9 * 17.5, 0.0, cursor);
  CHECK(mid.thrust_n == Approx(2 * 1.15 * 1.25e7).epsilon(1e-14));
  CHECK(mid.mass_flow_kg_s == Approx(2 * 1.15 * 1.25e7 / ve).epsilon(1e-14));
  const BoosterOutput after = curve.at(0.9 * 120.0 + 1e-6, 0.0, cursor);
  CHECK(after.thrust_n == 0.0);
  CHECK(after.mass_flow_kg_s == 0.0);

  const double payload = 250000.0;
  const double m0 = payload + b.loaded_mass_kg();
  const double mf = m0 - 2 * prop_per_motor;
  // One segment over the whole burn, its steps crossing the curve's breakpoints: over each step
  // the right-hand side reads the curves' projection (BoosterStepCurve), as fly() does.
  struct BoosterRhs {
    const BoosterCurve& curve;
    std::size_t cursor = 0;
    std::optional<BoosterStepCurve> step;
    long projected_steps = 0;
    void operator()(double tt, const State& y, State& dy) {
      const BoosterOutput out = step ? step->at(tt, 0.0) : curve.at(tt, 0.0, cursor);
      dy[0] = out.thrust_n / y[1];
      dy[1] = -out.mass_flow_kg_s;
    }
    bool begin_step(double t0, double h) {
      step = curve.over_step(t0, h, cursor);
      projected_steps += step.has_value();
      return !step;
    }
  } f{curve, 0, std::nullopt, 0};
  NoWitness w;
  auto on_step = [](const ode::DenseStep<2>&) {};
  ode::StepperState<2> st;
  double t = 0.0;
  State y(0.0, m0);
  REQUIRE(ode::integrate_segment<2, 0>(f, w, on_step, t, y, b.burn_time_s(), options(m), control(), st).end ==
          ode::SegmentEnd::ReachedEnd);
  CHECK(f.projected_steps >= 4);  // steps across each of the 4 breakpoints inside the burn
  REQUIRE(t == Approx(b.burn_time_s()).epsilon(1e-15));
  // The integrated mass flow depletes exactly the propellant the closed form promises (quadrature
  // of a linear function, or of the cubic with the curve's integral over a step across a
  // breakpoint: exact to rounding in both methods).
  CHECK(y[1] == Approx(mf).epsilon(1e-12));
  // Isp is constant, so Tsiolkovsky holds whatever the thrust history (1e-9 relative as above).
  CHECK(y[0] == Approx(ve * std::log(m0 / mf)).epsilon(1e-9));
}
