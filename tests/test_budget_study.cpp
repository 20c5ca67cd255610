/// `theo budget --study`: the vehicle inputs come from a study file, and the study's own vehicle
/// is placed on the budget surface with the GLOW it really has (minus the shroud, which is gone
/// before burnout and so is no part of the budget's payload).
#include <catch2/catch.hpp>
#include <regex>

#include "io/study/study.hpp"
#include "tests/run_theo.hpp"

TEST_CASE("theo budget --study places the study's 2.5-stage vehicle at its own GLOW", "[budget][cli]") {
  const std::string study = std::string(THEO_SOURCE_DIR) + "/studies/configurations/config_a_upgraded.toml";
  const theo::test::Run r = theo::test::run_theo("budget --study " + study + " --dv 9600");
  REQUIRE(r.exit_code == 0);
  std::smatch m;
  REQUIRE(std::regex_search(r.output, m, std::regex(R"(Vehicle: .*GLOW = ([0-9.]+) kg)")));
  const theo::Vehicle& v = theo::load_study(study).flight.vehicle;
  CHECK(std::stod(m[1]) == Approx(v.glow_kg() - v.shroud_mass_kg).margin(0.01));
}

TEST_CASE("theo budget --study refuses vehicles it cannot size and excludes hand inputs", "[budget][cli]") {
  const std::string study = std::string(THEO_SOURCE_DIR) + "/studies/validation/validation.toml";
  CHECK(theo::test::run_theo("budget --study " + study + " --dv 9600 --payload 1000").exit_code == 2);
  const theo::test::Run none = theo::test::run_theo("budget --dv 9600");
  CHECK(none.exit_code == 2);
  CHECK(none.output.find("or --study") != std::string::npos);
}
