/// Physical sanity flags and settable tolerances (issue 7 §2, §4): lift-off thrust-to-weight,
/// stage 1 running dry while the boosters burn, success at the edge of a tolerance band, and
/// `[integrator]` absolute tolerances with their validation.
#include <catch2/catch.hpp>
#include <string>

#include "engine/core/config_error.hpp"
#include "engine/flight/flight.hpp"
#include "engine/flight/target_check.hpp"
#include "io/study/study.hpp"
#include "tests/run_theo.hpp"

namespace {

const std::string kValidation = std::string(THEO_SOURCE_DIR) + "/studies/validation/validation.toml";

theo::FlightResult fly_validation(const std::vector<std::string>& sets = {}) {
  return theo::fly(theo::load_study(kValidation, sets).flight);
}

}  // namespace

TEST_CASE("lift-off thrust-to-weight: thrust over apparent weight at ignition", "[flight][sanity]") {
  const theo::FlightResult r = fly_validation();
  // The validation vehicle lifts off at ignition, so T/W > 1; heavy-lift vehicles sit at 1.2-1.6.
  CHECK(r.liftoff_time_s == 0.0);
  CHECK(r.liftoff_thrust_to_weight > 1.2);
  CHECK(r.liftoff_thrust_to_weight < 1.6);
  // Thrust and apparent gravity do not depend on the payload: T/W scales as 1 / GLOW exactly.
  const theo::FlightResult heavy = fly_validation({"vehicle.payload_mass_kg=633568.0"});
  CHECK(heavy.glow_kg == Approx(r.glow_kg + 500000.0).epsilon(1e-15));
  CHECK(heavy.liftoff_thrust_to_weight == Approx(r.liftoff_thrust_to_weight * r.glow_kg / heavy.glow_kg).epsilon(1e-13));
}

TEST_CASE("stage 1 running dry while the boosters burn: stage 2 then carries them (thesis 7.3)", "[flight][sanity]") {
  // Validation: stage 1 burns 850 t at 6,118 kg/s (139 s), past booster burnout at 125 s.
  const theo::FlightResult normal = fly_validation();
  CHECK_FALSE(normal.stage1_dry_before_boosters);
  CHECK(normal.booster_separation_s < normal.stage_separation_s);
  // 700 t of stage-1 propellant burn out at about 114 s, while the boosters burn to 125 s.
  const theo::FlightResult dry = fly_validation({"vehicle.stage1.propellant_mass_kg=700000.0"});
  CHECK(dry.stage1_dry_before_boosters);
  CHECK(dry.stage_separation_s == Approx(normal.stage_separation_s * 700000.0 / 850000.0).epsilon(1e-12));
  CHECK(dry.stage_separation_s < dry.booster_separation_s);
  CHECK(dry.booster_separation_s == normal.booster_separation_s);  // the boosters burn on, attached
}

TEST_CASE("worst miss fraction and success at the edge of a tolerance band", "[flight][sanity]") {
  const theo::SuccessTolerances tol;  // 0.5 %, 0.5 %, 0.5 deg
  // 1,900 m of a 2,000 m band at 400 km; the speed and angle misses use less of theirs.
  const theo::TargetMiss m{1900.0, 400000.0, -10.0, 7670.0, 0.001};
  CHECK(theo::worst_miss_fraction(m, tol) == Approx(0.95).epsilon(1e-14));
  CHECK(theo::classify_target(m, theo::FlightStatus::Burnout, tol) == theo::TargetClass::Success);

  // The bundled sweep's top case (208.5 km, -24.0 m/s, -0.05 deg at 208 km) with the speed band
  // narrowed to 0.325 %: |dv| / (0.00325 v_c) = 0.95, still a success but at the band's edge.
  using theo::test::run_theo;
  const std::string fly = "fly " + std::string(THEO_SOURCE_DIR) + "/studies/sweeps/bundled_payload_pitch.toml --case 2131 --json";
  const auto wide = run_theo(fly);
  REQUIRE(wide.exit_code == 0);
  CHECK(wide.output.find("\"target_class\": 2") != std::string::npos);
  CHECK(wide.output.find("\"success_at_tolerance_edge\": 0") != std::string::npos);
  const auto edge = run_theo(fly + " --set tolerances.velocity_fraction=0.00325");
  REQUIRE(edge.exit_code == 0);
  CHECK(edge.output.find("\"target_class\": 2") != std::string::npos);
  CHECK(edge.output.find("\"success_at_tolerance_edge\": 1") != std::string::npos);
}

TEST_CASE("integrator options: absolute tolerances are settable and validated", "[integrator][study]") {
  theo::IntegratorOptions o;
  CHECK_FALSE(o.violation());
  o.position_tolerance_m = 0.0;
  REQUIRE(o.violation());
  CHECK(std::string(o.violation()->field) == "position_tolerance_m");
  CHECK_THROWS_WITH(o.validate(), "position_tolerance_m = 0: must be > 0");
  o = {};
  o.velocity_tolerance_m_s = std::nan("");
  CHECK_THROWS_WITH(o.validate(), "velocity_tolerance_m_s = nan: must be > 0");
  o = {};
  o.relative_tolerance = 1e-15;
  CHECK_THROWS_WITH(o.validate(), "relative_tolerance = 1e-15: must be in [1e-14, 0.01]");
  o = {};
  o.relative_tolerance_after_boosters = std::nan("");
  CHECK_THROWS_WITH(o.validate(), "relative_tolerance_after_boosters = nan: must be in [1e-14, 0.01]");
  CHECK_FALSE(theo::load_study(kValidation).flight.integrator.relative_tolerance_after_boosters);
  CHECK(theo::load_study(kValidation, {"integrator.relative_tolerance_after_boosters=5e-7"})
            .flight.integrator.relative_tolerance_after_boosters == 5e-7);
  // A vehicle without boosters has no separation to loosen from: refused, not ignored, by the
  // configuration itself (a programmatic caller is told too) and by the loader with the file and key.
  theo::FlightConfig two_stage = theo::load_study(std::string(THEO_SOURCE_DIR) +
                                                  "/studies/configurations/config_e_two_stage_100t.toml").flight;
  CHECK_NOTHROW(two_stage.validate());
  two_stage.integrator.relative_tolerance_after_boosters = 5e-7;
  CHECK_THROWS_WITH(two_stage.validate(), "integrator.relative_tolerance_after_boosters = 5e-07: must be unset: "
                                          "the vehicle has no boosters to separate");
  const auto no_boosters = theo::test::run_theo("fly " + std::string(THEO_SOURCE_DIR) +
                                                "/studies/configurations/config_e_two_stage_100t.toml"
                                                " --set integrator.relative_tolerance_after_boosters=5e-7");
  CHECK(no_boosters.exit_code == 2);
  CHECK(no_boosters.output.find("config_e_two_stage_100t.toml: integrator.relative_tolerance_after_boosters = "
                                "5e-07: must be unset: the vehicle has no boosters to separate") != std::string::npos);

  // The benchmarks' converged reference: Dormand-Prince on every step at 1e-12 throughout, 0.25 s
  // steps at most, the absolute tolerances kept.
  theo::IntegratorOptions loose;
  loose.method = theo::IntegratorMethod::FixedRk4;
  loose.relative_tolerance_after_boosters = 5e-7;
  loose.velocity_tolerance_m_s = 1e-9;
  const theo::IntegratorOptions ref = loose.converged_reference();
  CHECK(ref.method == theo::IntegratorMethod::DormandPrince45);
  CHECK(ref.relative_tolerance == 1e-12);
  CHECK_FALSE(ref.relative_tolerance_after_boosters);
  CHECK(ref.max_step_s == 0.25);
  CHECK_FALSE(ref.low_order_forced_steps);
  CHECK(ref.velocity_tolerance_m_s == 1e-9);
  CHECK_NOTHROW(ref.validate());

  const theo::Study st = theo::load_study(kValidation, {"integrator.position_tolerance_m=1e-6",
                                                         "integrator.velocity_tolerance_m_s=1e-9",
                                                         "integrator.mass_tolerance_kg=1e-5"});
  CHECK(st.flight.integrator.position_tolerance_m == 1e-6);
  CHECK(st.flight.integrator.velocity_tolerance_m_s == 1e-9);
  CHECK(st.flight.integrator.mass_tolerance_kg == 1e-5);
  CHECK(theo::load_study(kValidation).flight.integrator.mass_tolerance_kg == theo::IntegratorOptions{}.mass_tolerance_kg);

  const auto bad = theo::test::run_theo("fly " + kValidation + " --set integrator.mass_tolerance_kg=-1");
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("validation.toml: integrator.mass_tolerance_kg = -1: must be > 0") != std::string::npos);
}
