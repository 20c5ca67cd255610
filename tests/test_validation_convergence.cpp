/// Convergence on the validation study (issue: trajectory engine §3, §8): tightening the adaptive
/// integrator's tolerance tenfold moves burnout by less than the accuracy goal, and adaptive and
/// fine fixed-step RK4 agree within it. The goal is 1 % of the thesis's success band at 400 km
/// (§2.5.1: 0.5 % of 400 km = 2000 m, 0.5 % of 7670 m/s = 38.4 m/s, 0.5 deg): 20 m, 0.38 m/s,
/// 0.005 deg.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>

#include "engine/flight/flight.hpp"
#include "engine/core/units.hpp"
#include "io/study/study.hpp"

namespace {

constexpr double kGoalAltitude_m = 20.0, kGoalSpeed_m_s = 0.38, kGoalFpa_deg = 0.005;

theo::FlightResult fly_with(theo::IntegratorMethod method, double rtol, double step_s,
                            std::optional<double> rtol_after_boosters = std::nullopt) {
  static const theo::Study study =
      theo::load_study(std::string(THEO_SOURCE_DIR) + "/studies/validation/validation.toml");
  theo::FlightConfig cfg = study.flight;
  cfg.integrator.method = method;
  cfg.integrator.relative_tolerance = rtol;
  cfg.integrator.relative_tolerance_after_boosters = rtol_after_boosters;
  cfg.integrator.fixed_step_s = step_s;
  return theo::fly(cfg);
}

void check_within_goal(const theo::FlightResult& a, const theo::FlightResult& b) {
  REQUIRE(a.status == theo::FlightStatus::Burnout);
  REQUIRE(b.status == theo::FlightStatus::Burnout);
  CHECK(std::abs(a.altitude_m - b.altitude_m) < kGoalAltitude_m);
  CHECK(std::abs(a.inertial_speed_m_s - b.inertial_speed_m_s) < kGoalSpeed_m_s);
  CHECK(std::abs(a.inertial_fpa_rad - b.inertial_fpa_rad) * theo::units::kDegPerRad < kGoalFpa_deg);
}

}  // namespace

TEST_CASE("validation study: a tenfold tighter tolerance moves burnout by less than the accuracy goal",
          "[flight][convergence]") {
  using M = theo::IntegratorMethod;
  const double rtol = GENERATE(1e-7, 1e-8, 1e-9);
  INFO("rtol " << rtol);
  check_within_goal(fly_with(M::DormandPrince45, rtol, 0.1), fly_with(M::DormandPrince45, rtol / 10, 0.1));
}

TEST_CASE("validation study: adaptive DP45 and fine fixed-step RK4 agree within the accuracy goal",
          "[flight][convergence]") {
  using M = theo::IntegratorMethod;
  const auto adaptive = fly_with(M::DormandPrince45, 1e-8, 0.1);
  const auto rk4 = fly_with(M::FixedRk4, 1e-8, 0.02);
  check_within_goal(adaptive, rk4);
  // Same events at the same instants: the discontinuities are located, not stepped over.
  CHECK(adaptive.booster_separation_s == Approx(rk4.booster_separation_s).margin(1e-9));
  CHECK(adaptive.stage_separation_s == Approx(rk4.stage_separation_s).margin(1e-9));
  CHECK(adaptive.shroud_jettison_s == Approx(rk4.shroud_jettison_s).margin(1e-3));
}

TEST_CASE("validation study: a looser tolerance from booster separation on leaves the booster phase as it "
          "was and burnout within the accuracy goal",
          "[flight][convergence]") {
  using M = theo::IntegratorMethod;
  const auto plain = fly_with(M::DormandPrince45, 1e-7, 0.1);
  const auto split = fly_with(M::DormandPrince45, 1e-7, 0.1, 5e-7);
  // Bit for bit the same flight until separation: its instant and the booster phase's maxima.
  CHECK(split.booster_separation_s == plain.booster_separation_s);
  CHECK(split.max_dynamic_pressure_pa == plain.max_dynamic_pressure_pa);
  CHECK(split.max_dynamic_pressure_time_s == plain.max_dynamic_pressure_time_s);
  CHECK(split.max_q_alpha_pa_rad == plain.max_q_alpha_pa_rad);
  // Then fewer evaluations, and burnout within the goal of a converged reference.
  CHECK(split.rhs_evaluations < plain.rhs_evaluations);
  check_within_goal(split, fly_with(M::DormandPrince45, 1e-10, 0.1));
}
