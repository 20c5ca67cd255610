/// Lagrange-multiplier staging (engine/analysis/optimal_staging) against closed forms and the
/// velocity-budget curve minimum.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/analysis/optimal_staging.hpp"
#include "engine/analysis/velocity_budget.hpp"
#include "engine/core/config_error.hpp"

using namespace theo::analysis;

namespace {
constexpr double kG0 = 9.81;  ///< the thesis's g0 [m/s^2]
OptimalStagingInputs table_6_1() {
  return {{SerialStage{300.0 * kG0, 0.06}, SerialStage{448.0 * kG0, 0.08}}, 10300.0, 60000.0};
}
}  // namespace

TEST_CASE("two-stage Lagrange optimum equals the budget-curve minimum", "[optimal_staging]") {
  const OptimalStaging lagrange = optimal_staging(table_6_1());
  const TwoStageBudget budget{10300.0, 60000.0, {BudgetStage{300.0, 0.06}, {448.0, 0.08}}, kG0};
  const Minimum curve = two_stage_minimum(budget);
  // Same problem, two methods: GLOW agrees to rounding; f1 only to ~sqrt(machine eps) because
  // GLOW is flat at its minimum.
  CHECK(lagrange.glow_kg == Approx(curve.value).epsilon(1e-10));
  CHECK(lagrange.stages[0].delta_v_m_s / 10300.0 == Approx(curve.argument).margin(1e-6));
  CHECK(lagrange.overall_payload_ratio == Approx(60000.0 / lagrange.glow_kg).epsilon(1e-15));
}

TEST_CASE("λ solves Eq. 6.9 and π_s follows Eq. 6.8", "[optimal_staging]") {
  const OptimalStagingInputs inputs = table_6_1();
  const OptimalStaging r = optimal_staging(inputs);
  REQUIRE(r.lagrange_multiplier_s_m < 0.0);
  double v_b = 0.0;
  for (std::size_t s = 0; s < inputs.stages.size(); ++s) {
    const double v_e = inputs.stages[s].exhaust_velocity_m_s;
    const double eps = inputs.stages[s].inert_fraction;
    const double x = 1.0 + r.lagrange_multiplier_s_m * v_e;
    v_b += -v_e * std::log(eps - eps / x);
    CHECK(r.stages[s].payload_ratio == Approx(-eps / ((1.0 - eps) * x)).epsilon(1e-12));
    // Eq. 6.4 per stage.
    CHECK(r.stages[s].delta_v_m_s ==
          Approx(-v_e * std::log(eps + (1.0 - eps) * r.stages[s].payload_ratio)).epsilon(1e-12));
    CHECK(r.stages[s].inert_kg / (r.stages[s].inert_kg + r.stages[s].propellant_kg) ==
          Approx(eps).epsilon(1e-12));
  }
  CHECK(v_b == Approx(10300.0).epsilon(1e-12));
  CHECK(r.stages[1].initial_mass_kg * r.stages[1].payload_ratio == Approx(60000.0).epsilon(1e-14));
}

TEST_CASE("identical stages split ΔV equally (closed form)", "[optimal_staging]") {
  const SerialStage stage{3500.0, 0.1};
  const double v_b = 9000.0;
  const OptimalStaging r = optimal_staging({{stage, stage, stage}, v_b, 1000.0});
  // ΔV_s = V_b / 3 and π = (exp(-ΔV_s / V_e) - ε) / (1 - ε) from Eq. 6.4.
  const double pi = (std::exp(-v_b / 3.0 / 3500.0) - 0.1) / 0.9;
  for (const auto& s : r.stages) {
    CHECK(s.delta_v_m_s == Approx(v_b / 3.0).epsilon(1e-12));
    CHECK(s.payload_ratio == Approx(pi).epsilon(1e-12));
  }
  CHECK(r.glow_kg == Approx(1000.0 / (pi * pi * pi)).epsilon(1e-12));
}

TEST_CASE("the optimum beats nearby splits", "[optimal_staging]") {
  const OptimalStaging r = optimal_staging(table_6_1());
  const TwoStageBudget budget{10300.0, 60000.0, {BudgetStage{300.0, 0.06}, {448.0, 0.08}}, kG0};
  const double f1 = r.stages[0].delta_v_m_s / 10300.0;
  for (const double df : {-0.05, -0.01, 0.01, 0.05}) {
    CHECK(*two_stage_glow_kg(budget, f1 + df) > r.glow_kg);
  }
}

TEST_CASE("no solution: beyond infinitely heavy stages, or a stage left empty", "[optimal_staging]") {
  OptimalStagingInputs inputs = table_6_1();
  const double limit = staging_velocity_limit_m_s(inputs.stages);
  CHECK(limit == Approx(-300.0 * kG0 * std::log(0.06) - 448.0 * kG0 * std::log(0.08)).epsilon(1e-14));
  inputs.burnout_velocity_m_s = limit;
  CHECK_THROWS_AS(optimal_staging(inputs), theo::ConfigError);
  CHECK_THROWS_WITH(optimal_staging(inputs), Catch::Contains("no solution"));
  inputs.burnout_velocity_m_s = 0.999 * limit;  // just below: a (very heavy) solution exists
  CHECK(std::isfinite(optimal_staging(inputs).glow_kg));
  inputs.burnout_velocity_m_s = 100.0;  // stage 1 (lower V_e) would get negative propellant
  CHECK_THROWS_WITH(optimal_staging(inputs), Catch::Contains("stage 1 no propellant"));
  inputs = table_6_1();
  inputs.stages[0].inert_fraction = 0.0;
  CHECK_THROWS_WITH(optimal_staging(inputs), Catch::Contains("stage 1 inert fraction 0 must be in (0, 1)"));
}
