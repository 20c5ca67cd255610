/// A state event whose witness dips below zero and back inside one integration step (issue 10's
/// accuracy goal; "events are located exactly"). Case 52249 of the Table 2.4 grid
/// (studies/sweeps/table_2_4_validation.toml) climbs through 120 km on its second stage with its
/// aerodynamic heating (k rho V^3) falling with the density to just below the shroud's jettison
/// threshold (0.1 BTU/ft^2 s) for ~25 s, and rising again as the speed grows: at the study's
/// tolerance one step spanned the whole dip, so a sign test of the step ends kept the
/// shroud on to burnout, 337 m/s slower than the converged reference (888 times the accuracy goal;
/// the only burnout above 100 km of the 694,980 that missed the goal against a 1e-9 sweep). The
/// expectations are the converged reference (IntegratorOptions::converged_reference) and the goal,
/// 1 % of the thesis's success band: 20 m, 0.38 m/s, 0.005 deg.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "engine/core/units.hpp"
#include "engine/flight/flight.hpp"
#include "io/study/study.hpp"
#include "io/study/sweep_spec.hpp"

namespace {

constexpr std::uint64_t kGrazingCase = 52249;
constexpr double kGoalAltitude_m = 20.0, kGoalSpeed_m_s = 0.38, kGoalFpa_deg = 0.005;
/// Carrying the shroud dt longer costs about (m_shroud / m) a dt of speed: with m_shroud / m < 1 %
/// and a < 30 m/s^2 there, 0.05 s costs < 0.015 m/s, well inside the goal's 0.38 m/s.
constexpr double kJettisonTime_s = 0.05;

theo::FlightConfig grazing_case() {
  const theo::Study study =
      theo::load_study(std::string(THEO_SOURCE_DIR) + "/studies/sweeps/table_2_4_validation.toml");
  const theo::SweepSpec spec = theo::read_sweep_spec(study);
  return spec.space.case_config(study.flight, kGrazingCase);
}

}  // namespace

TEST_CASE("grazing events: a heating dip below the jettison threshold inside one step drops the shroud",
          "[flight][events]") {
  const theo::FlightConfig at_study = grazing_case();
  theo::FlightConfig converged = at_study;
  converged.integrator = converged.integrator.converged_reference();
  const theo::FlightResult r = theo::fly(at_study);
  const theo::FlightResult ref = theo::fly(converged);
  REQUIRE(ref.status == theo::FlightStatus::Burnout);
  REQUIRE(std::isfinite(ref.shroud_jettison_s));
  REQUIRE(r.status == theo::FlightStatus::Burnout);
  REQUIRE(std::isfinite(r.shroud_jettison_s));
  CHECK(std::abs(r.shroud_jettison_s - ref.shroud_jettison_s) < kJettisonTime_s);
  CHECK(std::abs(r.altitude_m - ref.altitude_m) < kGoalAltitude_m);
  CHECK(std::abs(r.inertial_speed_m_s - ref.inertial_speed_m_s) < kGoalSpeed_m_s);
  CHECK(std::abs(r.inertial_fpa_rad - ref.inertial_fpa_rad) * theo::units::kDegPerRad < kGoalFpa_deg);
}
