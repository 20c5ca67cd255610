/// One source of truth for study defaults and bounds: a key the study leaves out takes the engine
/// struct's default bit for bit (the loader states no default of its own), and every design key
/// the loader reads is checked with the design-parameter registry's rule (the bounds sweeps and
/// the optimizer apply), so the loader and the registry cannot disagree.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/config_error.hpp"
#include "engine/core/number_text.hpp"
#include "engine/design/design_parameters.hpp"
#include "io/study/study.hpp"

namespace {

const std::filesystem::path kValidation =
    std::filesystem::path(THEO_SOURCE_DIR) / "studies" / "validation" / "validation.toml";

}  // namespace

TEST_CASE("study loader: keys left out of [limits], [tolerances], [shroud] take the struct defaults",
          "[study][defaults]") {
  // Each --set creates the table with one key, so every other key of it is the loader's default.
  const theo::Study st = theo::load_study(
      kValidation, {"limits.angle_of_attack_ceiling_m=90000", "tolerances.altitude_fraction=0.004",
                    "shroud.heating_k_factor=3"});
  const theo::StructuralLimits lim;
  const theo::SuccessTolerances tol;
  const theo::FlightConfig fc;
  CHECK(st.flight.limits.angle_of_attack_ceiling_m == 90000.0);
  CHECK(st.flight.limits.max_dynamic_pressure_pa == lim.max_dynamic_pressure_pa);
  CHECK(st.flight.limits.max_angle_of_attack_rad == lim.max_angle_of_attack_rad);
  CHECK(st.flight.limits.max_q_alpha_pa_rad == lim.max_q_alpha_pa_rad);
  CHECK(st.flight.tolerances.altitude_fraction == 0.004);
  CHECK(st.flight.tolerances.velocity_fraction == tol.velocity_fraction);
  CHECK(st.flight.tolerances.flight_path_angle_rad == tol.flight_path_angle_rad);
  CHECK(st.flight.tolerances.partial_fpa_min_rad == tol.partial_fpa_min_rad);
  CHECK(st.flight.tolerances.partial_fpa_max_rad == tol.partial_fpa_max_rad);
  CHECK(st.flight.shroud.heating_k_factor == 3.0);
  CHECK(st.flight.shroud.jettison_heating_w_m2 == fc.shroud.jettison_heating_w_m2);
  // The validation study gives no throttle and no booster factors: the structs' defaults.
  CHECK(st.flight.vehicle.stage1->engines.throttle == theo::LiquidCluster{}.throttle);
  CHECK(st.flight.vehicle.boosters->thrust_factor == theo::BoosterSet{}.thrust_factor);
  CHECK(st.flight.vehicle.boosters->burn_time_scale == theo::BoosterSet{}.burn_time_scale);
  // A given value in edge units is converted: 700 psf, 5 deg, 4000 deg psf.
  const theo::Study given = theo::load_study(
      kValidation, {"limits.max_dynamic_pressure_psf=700", "limits.max_angle_of_attack_deg=5",
                    "limits.max_q_alpha_deg_psf=4000"});
  CHECK(given.flight.limits.max_dynamic_pressure_pa == Approx(700.0 * 47.880258980335840).epsilon(1e-15));
  CHECK(given.flight.limits.max_angle_of_attack_rad == Approx(5.0 * 3.14159265358979323846 / 180).epsilon(1e-15));
  CHECK(given.flight.limits.max_q_alpha_pa_rad ==
        Approx(4000.0 * 47.880258980335840 * 3.14159265358979323846 / 180).epsilon(1e-15));
}

TEST_CASE("study loader: design keys are checked with the registry's rule", "[study][defaults]") {
  const std::vector<std::string> keys = {
      "vehicle.stage1.throttle",          "vehicle.stage2.throttle",
      "vehicle.stage1.propellant_mass_kg", "vehicle.stage2.inert_mass_kg",
      "vehicle.stage1.engine_count",      "vehicle.boosters.count",
      "vehicle.boosters.thrust_factor",   "vehicle.boosters.burn_time_scale",
      "vehicle.payload_mass_kg",          "vehicle.shroud_mass_kg",
      "target.altitude_m",                "launch_site.azimuth_deg",
      "pitch.primary.start_s",            "pitch.primary.duration_s",
      "pitch.secondary[1].duration_s",
  };
  for (const std::string& key : keys) {
    const theo::DesignParameter param = theo::design_parameter_rule(key);
    const theo::ValueRange rule = param.range();  // in the key's study units
    INFO(key << " must be " << param.constraint());
    REQUIRE(rule.lower > -1e300);  // every key above has a lower bound
    // Just outside the lower bound (the bound itself when open), and outside a finite upper bound.
    std::vector<double> outside{rule.lower_open ? rule.lower : rule.lower - 1.0};
    if (rule.upper < 1e300) outside.push_back(rule.upper_open ? rule.upper : rule.upper + 0.5);
    for (double v : outside) {
      const std::string set = key + "=" + theo::number_text(v);
      INFO(set);
      REQUIRE_THROWS_WITH(theo::load_study(kValidation, {set}),
                          Catch::Contains(key + " = ") && Catch::Contains("must be " + param.constraint()));
    }
    // A closed bound is admitted by the loader as by the registry.
    if (!rule.upper_open && rule.upper < 1e300) {
      const theo::Study st = theo::load_study(kValidation, {key + "=" + theo::number_text(rule.upper)});
      CHECK(theo::find_design_parameter(key, st.flight, "test").value_in(st.flight) == rule.upper);
    }
  }
  CHECK(theo::design_parameter_rule("pitch_rate_deg_s").key() == "pitch.primary.rate_deg_s");
  CHECK_THROWS_AS(theo::design_parameter_rule("vehicle.core_diameter_m"), std::logic_error);
}
