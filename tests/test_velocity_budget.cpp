/// Velocity-budget sizing (engine/analysis/velocity_budget, half_stage_budget) against the
/// thesis's printed Table 6.1 / 7.3 numbers and closed forms of the rocket equation.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "engine/analysis/half_stage_budget.hpp"
#include "engine/analysis/velocity_budget.hpp"
#include "engine/core/config_error.hpp"

using namespace theo::analysis;

namespace {

/// Table 6.1: ΔV 10,300 m/s, payload 60 t, Isp 300 / 448 s, ε 0.06 / 0.08; the thesis's g0 9.81.
TwoStageBudget table_6_1() { return {10300.0, 60000.0, {BudgetStage{300.0, 0.06}, {448.0, 0.08}}, 9.81}; }

/// Rocket-equation ΔV [m/s] of a stage burning all its propellant.
double rocket_delta_v(const StageMasses& s, double exhaust_velocity_m_s) {
  return exhaust_velocity_m_s * std::log(s.ignition_mass_kg / (s.ignition_mass_kg - s.propellant_kg));
}

HalfStageBudget half_stage_example(int boosters) {
  return {9500.0, 130000.0, BoosterSet{boosters, 501700.0, 84177.0, 268.0, 4200.0},
          CoreStage{300.0, 0.06, 8000.0}, BudgetStage{452.0, 0.08}, 9.81};
}

}  // namespace

TEST_CASE("Table 6.1 stage masses at f1 = 0.4 reproduce the printed kilograms (g0 = 9.81)",
          "[velocity_budget]") {
  const auto sized = size_two_stage(table_6_1(), 0.4);
  REQUIRE(sized);
  // The thesis prints whole kilograms: each value must round to the printed one.
  CHECK((*sized)[1].propellant_kg == Approx(252438.0).margin(0.5));
  CHECK((*sized)[1].inert_kg == Approx(21951.0).margin(0.5));
  CHECK((*sized)[0].propellant_kg == Approx(1268977.0).margin(0.5));
  CHECK((*sized)[0].inert_kg == Approx(80999.0).margin(0.5));
  CHECK((*sized)[0].ignition_mass_kg == Approx(1684365.0).margin(0.5));
}

TEST_CASE("Fig. 6.5 minimum: the thesis's 1,567,213 kg is the 0.01-grid value at f1 = 0.28",
          "[velocity_budget]") {
  const auto curve = two_stage_curve(table_6_1(), 101);
  const CurvePoint* best = &curve.front();
  for (const auto& p : curve) {
    if (p.glow_kg && (!best->glow_kg || *p.glow_kg < *best->glow_kg)) best = &p;
  }
  CHECK(best->f1 == Approx(0.28).margin(1e-12));
  CHECK(*best->glow_kg == Approx(1567213.0).margin(0.5));
  // The exact minimum lies slightly off the grid, lower by ~100 kg.
  const Minimum exact = two_stage_minimum(table_6_1());
  CHECK(exact.argument == Approx(0.28).margin(0.005));
  CHECK(exact.value < *best->glow_kg);
  CHECK(exact.value == Approx(1567213.0).epsilon(1e-3));
}

TEST_CASE("the golden-section minimum is not beaten by a dense scan", "[velocity_budget]") {
  const Minimum exact = two_stage_minimum(table_6_1());
  for (const auto& p : two_stage_curve(table_6_1(), 20001)) {
    if (p.glow_kg) CHECK(*p.glow_kg >= exact.value * (1.0 - 1e-14));
  }
}

TEST_CASE("with g0 = 9.80665 the Table 6.1 numbers move by ~0.1 %", "[velocity_budget]") {
  TwoStageBudget budget = table_6_1();
  budget.g0_m_s2 = theo::units::kStandardGravity_m_s2;
  const auto glow = two_stage_glow_kg(budget, 0.4);
  REQUIRE(glow);
  CHECK(*glow > 1684365.0 + 1000.0);  // a smaller g0 is a smaller V_e: more propellant
  CHECK(*glow == Approx(1684365.0).epsilon(2e-3));
}

TEST_CASE("inert mass follows Eq. 7.1 (Table 7.3), not the misprinted Eq. 7.2", "[velocity_budget]") {
  CHECK(inert_mass_kg(1500000.0, 0.06) == Approx(95745.0).margin(0.5));
  CHECK(inert_mass_kg(600000.0, 0.08) == Approx(52174.0).margin(0.5));
}

TEST_CASE("single stage, hand-derived from the rocket equation", "[velocity_budget]") {
  const double v_e = 3000.0;
  SECTION("ε = 0, ΔV = V_e ln 2: propellant equals the payload") {
    const auto s = size_stage(v_e * std::log(2.0), v_e, 0.0, 1000.0);
    REQUIRE(s);
    CHECK(s->propellant_kg == Approx(1000.0).epsilon(1e-14));
    CHECK(s->inert_kg == 0.0);
  }
  SECTION("ε = 0.25, ΔV = V_e ln 2: R = 2, m_p = 1.5 m_b, m_i = 0.5 m_b") {
    const auto s = size_stage(v_e * std::log(2.0), v_e, 0.25, 1000.0);
    REQUIRE(s);
    CHECK(s->propellant_kg == Approx(1500.0).epsilon(1e-14));
    CHECK(s->inert_kg == Approx(500.0).epsilon(1e-14));
    CHECK(s->ignition_mass_kg == Approx(3000.0).epsilon(1e-14));
  }
  SECTION("ΔV = 0 needs no propellant") {
    const auto s = size_stage(0.0, v_e, 0.1, 1000.0);
    REQUIRE(s);
    CHECK(s->propellant_kg == 0.0);
    CHECK(s->ignition_mass_kg == 1000.0);
  }
}

TEST_CASE("infeasible region: ε exp(ΔV / V_e) >= 1 gives no stage, just below gives a big one",
          "[velocity_budget]") {
  const double v_e = 3000.0;
  const double eps = 0.1;
  const double limit_m_s = v_e * std::log(1.0 / eps);
  CHECK_FALSE(size_stage(limit_m_s * (1.0 + 1e-9), v_e, eps, 1000.0));
  CHECK_FALSE(size_stage(2.0 * limit_m_s, v_e, eps, 1000.0));
  const auto near = size_stage(limit_m_s * (1.0 - 1e-6), v_e, eps, 1000.0);
  REQUIRE(near);
  CHECK(std::isfinite(near->ignition_mass_kg));
  CHECK(near->propellant_kg > 1e6);

  SECTION("two-stage feasible f1 range is the closed form, GLOW infeasible outside") {
    const TwoStageBudget budget = table_6_1();
    const FractionRange range = two_stage_feasible_f1(budget);
    const double limit1 = 300.0 * 9.81 * std::log(1.0 / 0.06);
    const double limit2 = 448.0 * 9.81 * std::log(1.0 / 0.08);
    CHECK(range.hi == Approx(limit1 / 10300.0).epsilon(1e-14));
    CHECK(range.lo == std::max(0.0, 1.0 - limit2 / 10300.0));
    CHECK_FALSE(two_stage_glow_kg(budget, range.hi + 1e-6));
    CHECK(two_stage_glow_kg(budget, range.hi - 1e-6));
  }
  SECTION("ΔV beyond both stages' limits is a ConfigError naming the limit") {
    TwoStageBudget budget = table_6_1();
    budget.total_delta_v_m_s = 30000.0;
    CHECK_THROWS_WITH(two_stage_minimum(budget),
                      // 9.81 (300 ln(1/0.06) + 448 ln(1/0.08)) = 19380.142 m/s
                      Catch::Contains("30000 m/s") && Catch::Contains("19380.14204372"));
  }
}

TEST_CASE("invalid budget inputs are ConfigErrors naming the quantity", "[velocity_budget]") {
  TwoStageBudget budget = table_6_1();
  budget.stages[1].inert_fraction = 1.0;
  CHECK_THROWS_AS(validate(budget), theo::ConfigError);
  CHECK_THROWS_WITH(validate(budget), Catch::Contains("stage 2 inert fraction 1 must be in [0, 1)"));
  budget = table_6_1();
  budget.payload_kg = 0.0;
  CHECK_THROWS_WITH(validate(budget), Catch::Contains("payload 0 kg must be > 0"));
}

TEST_CASE("sized stages deliver the input ΔV by the rocket equation (1e-9 relative)",
          "[velocity_budget]") {
  const TwoStageBudget budget = table_6_1();
  for (const double f1 : {0.0, 0.1, 0.28, 0.4, 0.6, 0.8}) {
    const auto sized = size_two_stage(budget, f1);
    REQUIRE(sized);
    const double dv = rocket_delta_v((*sized)[0], 300.0 * 9.81) + rocket_delta_v((*sized)[1], 448.0 * 9.81);
    CHECK(dv == Approx(10300.0).epsilon(1e-9));
    CHECK((*sized)[0].mass_above_kg == Approx((*sized)[1].ignition_mass_kg).epsilon(1e-15));
    // Eq. 7.1: each stage's inert share of its own mass is its ε (stage 1 is empty at f1 = 0).
    if (f1 > 0.0) {
      CHECK((*sized)[0].inert_kg / ((*sized)[0].inert_kg + (*sized)[0].propellant_kg) ==
            Approx(0.06).epsilon(1e-12));
    }
    CHECK((*sized)[1].inert_kg / ((*sized)[1].inert_kg + (*sized)[1].propellant_kg) ==
          Approx(0.08).epsilon(1e-12));
  }
}

TEST_CASE("flat band: GLOW = (1 + tol) x minimum at both edges, inside the thesis's 0.1..0.5",
          "[velocity_budget]") {
  const TwoStageBudget budget = table_6_1();
  const Minimum minimum = two_stage_minimum(budget);
  const FlatBand band = two_stage_flat_band(budget, minimum, 0.05);
  REQUIRE(band.lo < minimum.argument);
  REQUIRE(band.hi > minimum.argument);
  CHECK(*two_stage_glow_kg(budget, band.lo) == Approx(1.05 * minimum.value).epsilon(1e-8));
  CHECK(*two_stage_glow_kg(budget, band.hi) == Approx(1.05 * minimum.value).epsilon(1e-8));
  // §6.2.2: "between f1 of 0.1 and 0.5 a change in stage 1 ΔV does not have a substantial effect".
  CHECK(band.lo > 0.1);
  CHECK(band.hi < 0.5);
  CHECK_THROWS_AS(two_stage_flat_band(budget, minimum, 0.0), theo::ConfigError);
}

TEST_CASE("Eq. 6.13: phase-A exhaust velocity is the mass-flow-weighted mean", "[velocity_budget]") {
  HalfStageBudget budget = half_stage_example(2);
  budget.boosters.specific_impulse_s = 250.0;
  budget.boosters.mass_flow_kg_s_each = 1000.0;
  budget.core = {350.0, 0.06, 1000.0};
  CHECK(phase_a_exhaust_velocity_m_s(budget) ==
        Approx(9.81 * (2000.0 * 250.0 + 1000.0 * 350.0) / 3000.0).epsilon(1e-15));
}

TEST_CASE("2.5-stage surface without boosters is the two-stage curve at f1 = f_A + f_B",
          "[velocity_budget]") {
  const HalfStageBudget half = {10300.0, 60000.0, BoosterSet{0, 0.0, 0.0, 1.0, 0.0},
                                CoreStage{300.0, 0.06, 1000.0}, BudgetStage{448.0, 0.08}, 9.81};
  validate(half);
  for (const auto& [f_a, f_b] : std::vector<std::pair<double, double>>{
           {0.0, 0.0}, {0.1, 0.18}, {0.28, 0.0}, {0.2, 0.2}, {0.05, 0.6}}) {
    const auto sized = size_half_stage(half, f_a, f_b);
    const auto glow = two_stage_glow_kg(table_6_1(), f_a + f_b);
    REQUIRE(sized);
    REQUIRE(glow);
    CHECK(sized->glow_kg == Approx(*glow).epsilon(1e-12));
  }
  CHECK_FALSE(size_half_stage(half, 0.5, 0.4));
  CHECK_FALSE(two_stage_glow_kg(table_6_1(), 0.9));
  const SurfaceMinimum minimum = half_stage_minimum(half, 51);
  CHECK(minimum.glow_kg == Approx(two_stage_minimum(table_6_1()).value).epsilon(1e-9));
  CHECK(minimum.f_a + minimum.f_b == Approx(two_stage_minimum(table_6_1()).argument).margin(1e-4));
}

TEST_CASE("2.5-stage sizing satisfies each phase's rocket equation (1e-9 relative)",
          "[velocity_budget]") {
  const HalfStageBudget budget = half_stage_example(2);
  const double v_e_a = phase_a_exhaust_velocity_m_s(budget);
  const auto s = size_half_stage(budget, 0.3, 0.15);
  REQUIRE(s);
  const double m_a_end = s->glow_kg - s->booster_propellant_kg - s->core_propellant_phase_a_kg;
  const double m_b_start = m_a_end - s->booster_inert_kg;
  const double m_b_end = m_b_start - s->core_propellant_phase_b_kg;
  const double m_c_start = 130000.0 + s->upper_propellant_kg + s->upper_inert_kg;
  CHECK(m_b_end - s->core_inert_kg == Approx(m_c_start).epsilon(1e-12));
  CHECK(v_e_a * std::log(s->glow_kg / m_a_end) == Approx(0.3 * 9500.0).epsilon(1e-9));
  CHECK(300.0 * 9.81 * std::log(m_b_start / m_b_end) == Approx(0.15 * 9500.0).epsilon(1e-9));
  CHECK(452.0 * 9.81 * std::log(m_c_start / (m_c_start - s->upper_propellant_kg)) ==
        Approx(0.55 * 9500.0).epsilon(1e-9));
  CHECK(s->core_inert_kg ==
        Approx(0.06 / 0.94 * (s->core_propellant_phase_a_kg + s->core_propellant_phase_b_kg)).epsilon(1e-14));
  CHECK(s->phase_a_inert_ratio ==
        Approx((s->booster_inert_kg + s->core_inert_kg) /
               (s->booster_propellant_kg + s->core_propellant_phase_a_kg)).epsilon(1e-15));
}

TEST_CASE("2.5-stage: boosters that overshoot phase A make the point infeasible",
          "[velocity_budget]") {
  const HalfStageBudget budget = half_stage_example(2);
  CHECK_FALSE(size_half_stage(budget, 0.0, 0.3));   // ΔV_A = 0 but the boosters still burn
  CHECK_FALSE(size_half_stage(budget, 0.05, 0.3));
}

TEST_CASE("2.5-stage minimum is grid independent and below every grid point", "[velocity_budget]") {
  const HalfStageBudget budget = half_stage_example(2);
  const SurfaceMinimum coarse = half_stage_minimum(budget, 21);
  const SurfaceMinimum fine = half_stage_minimum(budget, 101);
  CHECK(coarse.glow_kg == Approx(fine.glow_kg).epsilon(1e-8));
  CHECK(coarse.f_a == Approx(fine.f_a).margin(1e-5));
  CHECK(coarse.f_b == Approx(fine.f_b).margin(1e-4));
  for (const auto& p : half_stage_surface(budget, 101)) {
    if (p.glow_kg) CHECK(*p.glow_kg >= fine.glow_kg);
  }
}

TEST_CASE("a vehicle sized on the surface is located back at its own (f_A, f_B)", "[velocity_budget]") {
  HalfStageBudget budget = half_stage_example(3);
  budget.boosters.specific_impulse_s = budget.core.specific_impulse_s;  // V_e,A independent of flows
  const auto s = size_half_stage(budget, 0.3, 0.15);
  REQUIRE(s);
  // Core flow that burns exactly the sized phase-A core propellant during the booster burn.
  const double burn_time_s = budget.boosters.propellant_kg_each / budget.boosters.mass_flow_kg_s_each;
  budget.core.mass_flow_kg_s = s->core_propellant_phase_a_kg / burn_time_s;
  const VehiclePosition v = locate_half_stage_vehicle(
      budget, {s->core_propellant_phase_a_kg + s->core_propellant_phase_b_kg, s->upper_propellant_kg});
  CHECK(v.f_a == Approx(0.3).epsilon(1e-9));
  CHECK(v.f_b == Approx(0.15).epsilon(1e-9));
  CHECK(v.delta_v_m_s == Approx(9500.0).epsilon(1e-9));
  CHECK(v.glow_kg == Approx(s->glow_kg).epsilon(1e-12));
  REQUIRE(v.surface_glow_kg);
  CHECK(*v.surface_glow_kg == Approx(s->glow_kg).epsilon(1e-8));

  SECTION("a core that runs dry before booster burnout is a ConfigError") {
    CHECK_THROWS_WITH(locate_half_stage_vehicle(budget, {1.0, s->upper_propellant_kg}),
                      Catch::Contains("booster burn"));
  }
}
