/// Extrema located on the dense output (issue 7 §1): StepMaxima on functions with closed-form
/// maxima, then through the Dormand–Prince integrator (a ballistic arc and a harmonic oscillator,
/// whose maxima fall inside long steps), then on flights: values independent of max_step_s, a
/// maximum that falls mid-step, the alpha-limit ceiling located as an event.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/flight/flight.hpp"
#include "engine/integrators/ode.hpp"
#include "engine/integrators/step_maxima.hpp"
#include "io/study/study.hpp"

namespace {

using theo::StepMaxima;
constexpr double kPi = theo::units::kPi;

/// Feeds `q` to a tracker over the step ends `ends` (one smooth piece), exact evaluation.
/// Value error of a peak located to kPeakTimeTolerance_s where Q'' = curvature: Q'' dt^2 / 2.
double peak_value_error(double curvature) {
  return 0.5 * std::abs(curvature) * theo::kPeakTimeTolerance_s * theo::kPeakTimeTolerance_s;
}

template <class Q>
StepMaxima<1> track(const std::vector<double>& ends, Q q) {
  StepMaxima<1> m;
  for (std::size_t i = 1; i < ends.size(); ++i) {
    m.add_step(ends[i - 1], ends[i], [&](double t) { return std::array<double, 1>{q(t)}; });
  }
  return m;
}

}  // namespace

TEST_CASE("step maxima: interior peaks of closed-form functions, to the search tolerance", "[extrema]") {
  SECTION("a Gaussian peak inside a long step") {
    // 2 exp(-(t - 3.3)^2): maximum 2 at 3.3, inside the step [2.5, 6].
    const auto m = track({0.0, 1.1, 2.5, 6.0, 9.0}, [](double t) { return 2.0 * std::exp(-(t - 3.3) * (t - 3.3)); });
    CHECK(m.value(0) == Approx(2.0).margin(peak_value_error(-4.0)));
    CHECK(m.value(0) <= 2.0);
    CHECK(m.time(0) == Approx(3.3).margin(theo::kPeakTimeTolerance_s));
  }
  SECTION("a maximum and a minimum in one step whose end slopes are both positive") {
    // t^3 - 3t on [-1.8, 1.9]: Q' = 6.72 and 7.83 at the ends, yet a local maximum 2 at t = -1
    // lies inside (ends: -0.432, 1.159). The sign of Q' at the ends alone would miss it.
    const auto m = track({-1.8, 1.9}, [](double t) { return t * t * t - 3.0 * t; });
    CHECK(m.value(0) == Approx(2.0).margin(peak_value_error(-6.0)));
    CHECK(m.time(0) == Approx(-1.0).margin(theo::kPeakTimeTolerance_s));
  }
  SECTION("a peak in the last step of a piece, where the samples still rise") {
    // sin t on steps ending at 1.5 and 1.6: sin(1.6) > sin(1.5) but the peak is at pi/2 = 1.5708.
    const auto m = track({0.0, 0.7, 1.5, 1.6}, [](double t) { return std::sin(t); });
    CHECK(m.value(0) == Approx(1.0).margin(peak_value_error(-1.0)));
    CHECK(m.time(0) == Approx(kPi / 2).margin(theo::kPeakTimeTolerance_s));
  }
}

TEST_CASE("step maxima: nothing is fitted across an event; one-sided limits count", "[extrema]") {
  // Q = t up to the event at t = 5, then 0 (alpha dropping to zero at a pitch-event end). The
  // maximum is the left limit 5 at t = 5 exactly; a parabola through samples at 3, 5 and 8 would
  // have reported more (and a different time).
  StepMaxima<1> m;
  const auto before = [](double t) { return std::array<double, 1>{t}; };
  const auto after = [](double) { return std::array<double, 1>{0.0}; };
  m.add_step(0.0, 3.0, before);
  m.add_step(3.0, 5.0, before);
  m.break_continuity();
  m.add_step(5.0, 8.0, after);
  CHECK(m.value(0) == 5.0);
  CHECK(m.time(0) == 5.0);
}

namespace {

/// Integrates y' = f with DP45 from t = 0 to t_end with long steps, tracking the maximum of
/// component `j` of y on the dense output.
template <int N, class F>
StepMaxima<1> integrate_tracking(F f, theo::ode::Vec<N> y, double t_end, int j, double max_step_s,
                                 long* steps = nullptr) {
  theo::IntegratorOptions opt;
  opt.relative_tolerance = 1e-10;
  opt.max_step_s = max_step_s;
  opt.initial_step_s = max_step_s;
  theo::ode::ErrorControl<N> ec;
  ec.rtol = opt.relative_tolerance;
  ec.atol.setConstant(1e-10);
  theo::ode::StepperState<N> st;
  StepMaxima<1> m;
  auto no_witness = [](double, const theo::ode::Vec<N>&, std::array<double, 1>& g) { g[0] = 1.0; };
  auto on_step = [&](const theo::ode::DenseStep<N>& d) {
    m.add_step(d.t_begin, d.t_end, [&](double t) { return std::array<double, 1>{d.at(t)[j]}; });
  };
  double t = 0.0;
  theo::ode::integrate_segment<N, 1>(f, no_witness, on_step, t, y, t_end, opt, ec, st);
  if (steps) *steps = st.accepted_steps;
  return m;
}

}  // namespace

TEST_CASE("step maxima through the integrator: a ballistic arc's apex inside a step", "[extrema]") {
  // h' = v, v' = -g: apex h* = v0^2 / (2 g) at t* = v0 / g = 10.194 s, steps of up to 7 s.
  constexpr double g = 9.80665, v0 = 100.0;
  auto f = [](double, const theo::ode::Vec<2>& y, theo::ode::Vec<2>& dy) { dy << y[1], -g; };
  long steps = 0;
  const auto m = integrate_tracking<2>(f, theo::ode::Vec<2>(0.0, v0), 20.0, 0, 7.0, &steps);
  CHECK(steps <= 4);  // the apex cannot be a step end by construction: steps are this long
  // DP45 integrates the quadratic exactly; what remains is the search tolerance.
  CHECK(m.value(0) == Approx(v0 * v0 / (2 * g)).margin(peak_value_error(g) + 1e-12));
  CHECK(m.time(0) == Approx(v0 / g).margin(1e-4));
}

TEST_CASE("step maxima through the integrator: harmonic oscillator peaks to integration accuracy", "[extrema]") {
  // x'' = -x, x(0) = 0, x'(0) = 1: x = sin t, maximum 1 at pi/2 over [0, 4] (steps up to 2 s).
  auto f = [](double, const theo::ode::Vec<2>& y, theo::ode::Vec<2>& dy) { dy << y[1], -y[0]; };
  const auto m = integrate_tracking<2>(f, theo::ode::Vec<2>(0.0, 1.0), 4.0, 0, 2.0);
  CHECK(m.value(0) == Approx(1.0).margin(1e-8));  // rtol 1e-10 per step over a few steps
  CHECK(m.time(0) == Approx(kPi / 2).margin(1e-3));
}

namespace {

theo::FlightResult fly_study(const char* file, double max_step_s, double ceiling_m = NAN) {
  static const theo::Study validation =
      theo::load_study(std::string(THEO_SOURCE_DIR) + "/studies/validation/validation.toml");
  static const theo::Study config_a =
      theo::load_study(std::string(THEO_SOURCE_DIR) + "/studies/configurations/config_a_upgraded.toml");
  theo::FlightConfig cfg = (std::string(file) == "validation" ? validation : config_a).flight;
  if (max_step_s > 0) cfg.integrator.max_step_s = max_step_s;
  if (std::isfinite(ceiling_m)) cfg.limits.angle_of_attack_ceiling_m = ceiling_m;
  return theo::fly(cfg);
}

constexpr double kDeg = theo::units::kDegPerRad;

}  // namespace

TEST_CASE("flight extrema do not depend on max_step_s (issue 7: 0.1 % in q, 0.05 deg in alpha)", "[extrema][flight]") {
  const char* study = GENERATE("validation", "config_a");
  INFO(study);
  const theo::FlightResult fine = fly_study(study, 0.1);
  for (double max_step : {1.0, -1.0 /* the study's default */}) {
    INFO("max_step_s " << max_step);
    const theo::FlightResult r = fly_study(study, max_step);
    // The acceptance bounds, and the integration accuracy actually reached (1e-5).
    CHECK(std::abs(r.max_dynamic_pressure_pa / fine.max_dynamic_pressure_pa - 1) < 1e-3);
    CHECK(std::abs(r.max_dynamic_pressure_pa / fine.max_dynamic_pressure_pa - 1) < 1e-5);
    CHECK(std::abs(r.max_alpha_rad - fine.max_alpha_rad) * kDeg < 0.05);
    CHECK(std::abs(r.max_alpha_rad - fine.max_alpha_rad) * kDeg < 1e-4);
    // q*alpha peaks at 3.5 deg of alpha: its relative error is alpha's (~1e-7 rad of 0.06 rad).
    CHECK(std::abs(r.max_q_alpha_pa_rad / fine.max_q_alpha_pa_rad - 1) < 1e-4);
    CHECK(std::abs(r.max_heating_w_m2 / fine.max_heating_w_m2 - 1) < 1e-5);
    CHECK(r.max_dynamic_pressure_time_s == Approx(fine.max_dynamic_pressure_time_s).margin(0.01));
    CHECK(r.max_alpha_time_s == Approx(fine.max_alpha_time_s).margin(0.01));
    CHECK(r.alpha_ok == fine.alpha_ok);
    CHECK(r.dynamic_pressure_ok == fine.dynamic_pressure_ok);
  }
}

TEST_CASE("validation study: the issue's converged extrema (an independent integration of the same model)",
          "[extrema][flight]") {
  // Issue 7: max q ~30,606 Pa at ~62.5 s, max alpha below 100 km ~17.07 deg at ~190.8 s; with the
  // primary pitch starting at 9.7 s ~15.4 deg. Bounds: the rounding.
  const theo::FlightResult r = fly_study("validation", -1);
  CHECK(r.max_dynamic_pressure_pa == Approx(30606).margin(1.0));
  CHECK(r.max_dynamic_pressure_time_s == Approx(62.5).margin(0.05));
  CHECK(r.max_alpha_rad * kDeg == Approx(17.07).margin(0.005));
  CHECK(r.max_alpha_time_s == Approx(190.8).margin(0.05));
  CHECK(r.dynamic_pressure_margin_pa ==
        Approx(800 * theo::units::kPascalPerPsf - r.max_dynamic_pressure_pa).epsilon(1e-14));
  CHECK(r.alpha_margin_rad * kDeg == Approx(6.0 - 17.07).margin(0.005));

  static const theo::Study validation =
      theo::load_study(std::string(THEO_SOURCE_DIR) + "/studies/validation/validation.toml",
                       {"pitch.primary.start_s=9.7"});
  const theo::FlightResult late = theo::fly(validation.flight);
  CHECK(late.max_alpha_rad * kDeg == Approx(15.4).margin(0.05));
}

TEST_CASE("a flight whose maximum q falls mid-step is located to integration accuracy", "[extrema][flight]") {
  // Steps of up to 25 s around max q: at step ends alone the peak would be missed by up to
  // q'' (12.5 s)^2 / 2 ~ 10 % (q'' ~ 2 q / (20 s)^2); on the dense output it agrees with the
  // 0.1 s run to 1e-5.
  const theo::FlightResult fine = fly_study("validation", 0.1);
  const theo::FlightResult coarse = fly_study("validation", 25.0);
  CHECK(coarse.steps < 150);
  CHECK(std::abs(coarse.max_dynamic_pressure_pa / fine.max_dynamic_pressure_pa - 1) < 1e-5);
  CHECK(coarse.max_dynamic_pressure_time_s == Approx(fine.max_dynamic_pressure_time_s).margin(0.01));
}

TEST_CASE("the alpha-limit region ends at the located ceiling crossing", "[extrema][flight]") {
  // On the validation flight alpha still grows when the vehicle climbs through 100 km, so the
  // maximum below the ceiling is the one-sided value at the crossing: lowering the ceiling
  // lowers the maximum and moves its time to the new crossing, by the climb rate.
  const theo::FlightResult at_100 = fly_study("validation", -1, 100000.0);
  const theo::FlightResult at_99 = fly_study("validation", -1, 99000.0);
  CHECK(at_99.max_alpha_rad < at_100.max_alpha_rad);
  CHECK(at_99.max_alpha_time_s < at_100.max_alpha_time_s);
  // Climb rate there: about 1 km per 1.5-2.5 s at 190 s (the history: 104.5 km at 200 s).
  const double dt = at_100.max_alpha_time_s - at_99.max_alpha_time_s;
  CHECK(dt > 0.5);
  CHECK(dt < 5.0);
  // The same time from a fine run: the crossing is an event, not a sample.
  const theo::FlightResult fine = fly_study("validation", 0.1, 99000.0);
  CHECK(at_99.max_alpha_time_s == Approx(fine.max_alpha_time_s).margin(1e-3));
  CHECK(at_99.max_alpha_rad * kDeg == Approx(fine.max_alpha_rad * kDeg).margin(1e-5));
}
