/// Closed-loop guidance in the flight (engine/flight/flight_guidance.cpp) on configuration A's
/// vehicle as the study ships it: the cutoff is an exact state event on the target speed, the
/// cutoff state is on target within 1 % of every success band, the propellant left is what the
/// stage's constant mass flow would still have burned, and every way guidance can fail ends the
/// flight with its status.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "engine/core/config_error.hpp"
#include "engine/core/units.hpp"
#include "engine/flight/flight.hpp"
#include "engine/flight/flight_history.hpp"
#include "engine/integrators/ode.hpp"
#include "io/study/study.hpp"

namespace {

using namespace theo;

FlightConfig config_a(GuidanceStart start) {
  FlightConfig c = load_study(std::filesystem::path(THEO_SOURCE_DIR) / "studies/configurations/config_a_upgraded.toml").flight;
  c.guidance.mode = GuidanceMode::Upfg;
  c.guidance.start = start;
  return c;
}

/// Altitude and flight-path angle at the cutoff within 1 % of their success bands (20 m and
/// 0.005 deg at 400 km; the speed is the cutoff's own witness, checked where it is exact).
void check_on_target(const FlightConfig& c, const FlightResult& r) {
  CHECK(std::abs(r.altitude_miss_m) <= 0.01 * c.tolerances.altitude_fraction * c.target.altitude_m);
  CHECK(std::abs(r.fpa_miss_rad) <= 0.01 * c.tolerances.flight_path_angle_rad);
}

}  // namespace

TEST_CASE("guided flight: cut off on the target speed, on target, the propellant left as the mass flow says",
          "[guidance][flight]") {
  for (GuidanceStart start : {GuidanceStart::ShroudJettison, GuidanceStart::StageSeparation, GuidanceStart::BoosterSeparation}) {
    const FlightConfig c = config_a(start);
    FlightHistory h;
    const FlightResult r = fly(c, &h);
    INFO("start " << to_string(start));
    REQUIRE(r.status == FlightStatus::Burnout);
    REQUIRE(r.guidance_status == GuidanceStatus::Cutoff);
    CHECK(r.guidance_cutoff_s == r.time_s);
    CHECK(r.target_class == TargetClass::Success);
    // The cutoff event is located to kEventTimeTolerance of its time: the speed's miss is at
    // most the acceleration there (thrust over the cutoff mass) times that.
    const double acceleration_m_s2 = r.max_axial_acceleration_g * units::kStandardGravity_m_s2;
    CHECK(std::abs(r.speed_miss_m_s) <= acceleration_m_s2 * ode::kEventTimeTolerance * r.time_s + 1e-9);
    // On target within 1 % of each success band (20 m, 0.38 m/s, 0.005 deg at 400 km).
    check_on_target(c, r);
    // Stage 2 burns at one throttle: what is left is its mass flow times the time it would still
    // have burned to its open-loop burnout (to the event's time tolerance and rounding).
    const LiquidCluster& engines = c.vehicle.stage2->engines;
    const double left_kg = engines.mass_flow_kg_s() * (c.vehicle.final_burnout_s() - r.guidance_cutoff_s);
    CHECK(r.propellant_remaining_kg == Approx(left_kg).epsilon(1e-9).margin(1e-6));
    CHECK(r.propellant_remaining_kg > 0.0);
    // The history marks engagement and cutoff, and flies phase 5 (guided) between them.
    int engaged_rows = 0, guided_rows = 0;
    for (const FlightSample& s : h.samples) {
      engaged_rows += (int(s.events) & kEventGuidanceStart) != 0;
      guided_rows += s.phase == 5.0;
    }
    CHECK(engaged_rows == 1);
    // The pitch program's events after engagement are not flown, so not marked.
    for (const FlightSample& s : h.samples) {
      if (s.time_s > r.guidance_start_s) CHECK((int(s.events) & (kEventPitchStart | kEventPitchEnd)) == 0);
    }
    CHECK(guided_rows > r.guidance_cycles);
    CHECK((int(h.samples.back().events) & kEventGuidanceCutoff) != 0);
    CHECK(h.samples.back().time_s == r.guidance_cutoff_s);
  }
}

TEST_CASE("guided flight: from perturbed vehicles and starts, the same target", "[guidance][flight]") {
  // Stage 2's thrust and Isp off by 2 to 6 sigma of the reference dispersions
  // (studies/montecarlo/config_a_dispersions.toml: 1.5 % and 0.5 % at 3 sigma) and the rise's
  // primary pitch rate by 10 %: guidance engages from other states and still cuts off on target
  // within 1 % of each band.
  struct Perturbation {
    double thrust_factor, isp_factor, primary_rate_factor;
  };
  for (const Perturbation& d : {Perturbation{1.03, 1.0, 1.0}, Perturbation{0.97, 1.0, 1.0}, Perturbation{1.0, 1.01, 1.0},
                                Perturbation{1.0, 0.99, 1.0}, Perturbation{1.0, 1.0, 1.1}, Perturbation{1.0, 1.0, 0.9}}) {
    FlightConfig c = config_a(GuidanceStart::ShroudJettison);
    // A reserve: 5 t less payload than the study's (whose design cuts off ~100 kg of propellant
    // before burnout) is ~110 m/s more; a 3 % thrust loss costs its low-thrust stage 2 ~30 m/s.
    c.vehicle.payload_mass_kg -= 5000.0;
    c.vehicle.stage2->engines.engine.vacuum_thrust_n *= d.thrust_factor;
    c.vehicle.stage2->engines.engine.vacuum_isp_s *= d.isp_factor;
    c.pitch.primary.rate_rad_s *= d.primary_rate_factor;
    const FlightResult r = fly(c);
    INFO("thrust x" << d.thrust_factor << ", Isp x" << d.isp_factor << ", primary rate x" << d.primary_rate_factor);
    REQUIRE(r.guidance_status == GuidanceStatus::Cutoff);
    check_on_target(c, r);
    CHECK(std::abs(r.speed_miss_m_s) <= 1e-4);
  }
}

TEST_CASE("guided flight: into a target plane of given inclination", "[guidance][flight]") {
  // From 28.45 deg latitude the flight's own plane is 28.51 deg: 28.7 asks for a yaw of about 0.2
  // deg, which the study's design affords (28.9 runs it dry).
  FlightConfig c = config_a(GuidanceStart::ShroudJettison);
  c.guidance.inclination_rad = 28.7 * units::kRadPerDeg;
  const FlightResult r = fly(c);
  REQUIRE(r.guidance_status == GuidanceStatus::Cutoff);
  check_on_target(c, r);
  // The osculating inclination at cutoff, to 1e-3 deg (the law's conic leaves J2 out: 2.5e-4 deg).
  CHECK(std::abs(r.inclination_rad - *c.guidance.inclination_rad) <= 1e-3 * units::kRadPerDeg);
  // Below the latitude no plane of that inclination passes through the vehicle.
  c.guidance.inclination_rad = 20.0 * units::kRadPerDeg;
  const FlightResult low = fly(c);
  CHECK(low.status == FlightStatus::GuidanceFailure);
  CHECK(low.guidance_status == GuidanceStatus::UnreachablePlane);
}

TEST_CASE("guided flight: every failure ends with its status", "[guidance][flight]") {
  SECTION("too little propellant: flown to burnout, depleted, off target") {
    FlightConfig c = config_a(GuidanceStart::ShroudJettison);
    c.vehicle.stage2->set_propellant_mass(400000.0);
    const FlightResult r = fly(c);
    CHECK(r.status == FlightStatus::Burnout);
    CHECK(r.guidance_status == GuidanceStatus::Depleted);
    CHECK(r.target_class != TargetClass::Success);
    CHECK(std::isnan(r.guidance_cutoff_s));
    // Negative: the propellant that closes the speed deficit at burnout, m (exp(dv / v_e) - 1).
    const LiquidCluster& engines = c.vehicle.stage2->engines;
    const double exhaust_m_s = engines.vacuum_thrust_n() / engines.mass_flow_kg_s();
    REQUIRE(r.speed_miss_m_s < 0.0);
    CHECK(r.propellant_remaining_kg == Approx(-r.mass_kg * std::expm1(-r.speed_miss_m_s / exhaust_m_s)).epsilon(1e-12));
  }
  SECTION("started while the boosters burn: refused in flight") {
    FlightConfig c = config_a(GuidanceStart::Time);
    c.guidance.start_s = 100.0;  // the RSRMs burn to 125 s
    const FlightResult r = fly(c);
    CHECK(r.status == FlightStatus::GuidanceFailure);
    CHECK(r.guidance_status == GuidanceStatus::BoostersAttached);
    CHECK(r.guidance_start_s == 100.0);
  }
  SECTION("already past the target speed at engagement: cut off at once") {
    FlightConfig c = config_a(GuidanceStart::ShroudJettison);
    c.target.altitude_m = 1e8;  // circular speed there ~1.9 km/s, below the speed at shroud jettison
    const FlightResult r = fly(c);
    CHECK(r.status == FlightStatus::Burnout);
    CHECK(r.guidance_status == GuidanceStatus::Cutoff);
    CHECK(r.guidance_start_s == r.shroud_jettison_s);
    CHECK(r.guidance_cutoff_s == r.guidance_start_s);
    CHECK(r.time_s == r.guidance_cutoff_s);
    CHECK(r.speed_miss_m_s > 0.0);
    CHECK(r.guidance_cycles == 0);
  }
  SECTION("the open loop burns its propellant to the end") {
    FlightConfig c = config_a(GuidanceStart::ShroudJettison);
    c.guidance.mode = GuidanceMode::OpenLoop;
    const FlightResult r = fly(c);
    CHECK(r.guidance_status == GuidanceStatus::OpenLoop);
    CHECK(std::abs(r.propellant_remaining_kg) < 1e-6);
  }
}

TEST_CASE("guidance configuration: ranges and a start event the vehicle has", "[guidance][config]") {
  FlightConfig c = config_a(GuidanceStart::ShroudJettison);
  c.guidance.cycle_s = 3.0;
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("guidance.cycle_s") && Catch::Contains("[0.5, 2]"));
  c = config_a(GuidanceStart::StageSeparation);
  c.vehicle.stage2.reset();
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("guidance.start") && Catch::Contains("no stage 1 to separate"));
  c = config_a(GuidanceStart::Time);
  c.guidance.start_s = 10.0;  // inside the primary pitch event
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("guidance.start_s") && Catch::Contains("primary pitch event"));
}
