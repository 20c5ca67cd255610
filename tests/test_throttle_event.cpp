/// A throttle event against a hand calculation: while it holds, each engine's thrust is
/// level T_vac - p_a A_e (thesis Eq. 4.6 with the throttle on the vacuum thrust only) and the mass
/// flow level T_vac / (Isp g0); the burn lasts until the propellant is spent, so a bucket of
/// duration d at level l lengthens it by d (1 - l) at the stage's own throttle; the changes are
/// exact instants of the history; the burnout record keeps the last stage's inert mass.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/core/config_error.hpp"
#include "engine/core/units.hpp"
#include "engine/design/design_space.hpp"
#include "engine/flight/flight.hpp"
#include "engine/flight/flight_history.hpp"
#include "tests/test_core_vehicle.hpp"

namespace {

using namespace theo;

// The test vehicle (tests/test_core_vehicle.hpp): 2 engines of 7.5 MN, Isp 300 s, 2 m^2 exit area.
constexpr double kVacuumThrust_n = 7.5e6, kIsp_s = 300.0, kExitArea_m2 = 2.0, kEngines = 2.0;
constexpr double kPropellant_kg = 8e5, kInert_kg = 1e5;
constexpr double kNominalFlow_kg_s = kEngines * kVacuumThrust_n / (kIsp_s * units::kStandardGravity_m_s2);

/// A short pitch-over from 10 to 20 s at -0.5 deg/s, then a gravity turn to burnout.
void set_primary(FlightConfig& c) {
  c.pitch.primary.start_s = 10.0;
  c.pitch.primary.duration_s = 10.0;
  c.pitch.primary.rate_rad_s = -0.5 * units::kRadPerDeg;
}

FlightConfig bucket_config(double start_s, double duration_s, double level) {
  FlightConfig c = test::core_vehicle_config();
  set_primary(c);
  c.vehicle.stage1->throttle_events = {{start_s, duration_s, level}};
  return c;
}

}  // namespace

TEST_CASE("throttle event: thrust, mass flow and burn time as a hand calculation gives them", "[throttle]") {
  const double start_s = 40.0, duration_s = 30.0, level = 0.65;
  const FlightConfig c = bucket_config(start_s, duration_s, level);
  const double nominal_burn_s = kPropellant_kg / kNominalFlow_kg_s;
  const double burn_s = nominal_burn_s + duration_s * (1.0 - level);
  CHECK(c.vehicle.stage1->burn_time_s() == Approx(burn_s).epsilon(1e-14));

  FlightHistory h;
  h.interval_s = 1.0;
  const FlightResult r = fly(c, &h);
  REQUIRE(r.status == FlightStatus::Burnout);
  CHECK(r.time_s == Approx(burn_s).epsilon(1e-14));
  // Burnout keeps the one stage's inert mass: all the propellant is spent (to the mass tolerance).
  CHECK(r.mass_kg == Approx(kInert_kg).margin(1e-6));

  int inside = 0, outside = 0, at_start = 0, at_end = 0;
  const auto thrust_at = [](double l, double pressure_pa) {
    return kEngines * (l * kVacuumThrust_n - pressure_pa * kExitArea_m2);
  };
  for (const FlightSample& s : h.samples) {
    if (s.thrust_n == 0.0) continue;  // the burnout row after the engines stop
    INFO("t = " << s.time_s << " s");
    if (s.time_s == start_s || s.time_s == start_s + duration_s) {
      // The instant itself: a row at each side of it, one at each level (counted below).
      const bool at_level = s.thrust_n == Approx(thrust_at(level, s.pressure_pa)).epsilon(1e-13);
      CHECK((at_level || s.thrust_n == Approx(thrust_at(1.0, s.pressure_pa)).epsilon(1e-13)));
      (s.time_s == start_s ? at_start : at_end) += 1;
      continue;
    }
    const bool held = s.time_s > start_s && s.time_s < start_s + duration_s;
    const double l = held ? level : 1.0;
    CHECK(s.thrust_n == Approx(thrust_at(l, s.pressure_pa)).epsilon(1e-13));
    CHECK(s.mass_flow_kg_s == Approx(l * kNominalFlow_kg_s).epsilon(1e-14));
    (held ? inside : outside) += 1;
  }
  CHECK(inside >= 28);
  CHECK(outside >= 100);
  // Each change is an exact instant with a row before and a row after it.
  CHECK(at_start == 2);
  CHECK(at_end == 2);
}

TEST_CASE("throttle event: an event after burnout changes nothing, one cut short by it holds to the end", "[throttle]") {
  FlightConfig none = test::core_vehicle_config();
  set_primary(none);
  const FlightResult plain = fly(none);
  const double nominal_burn_s = kPropellant_kg / kNominalFlow_kg_s;
  REQUIRE(plain.time_s == Approx(nominal_burn_s).epsilon(1e-14));

  const FlightResult late = fly(bucket_config(nominal_burn_s + 1.0, 10.0, 0.5));
  CHECK(late.time_s == plain.time_s);
  CHECK(late.altitude_m == plain.altitude_m);
  CHECK(late.inertial_speed_m_s == plain.inertial_speed_m_s);

  // Down to 0.5 for the last 20 s at full throttle and on: the rest of the propellant at half flow.
  const double start_s = nominal_burn_s - 20.0;
  const FlightConfig c = bucket_config(start_s, 1000.0, 0.5);
  CHECK(c.vehicle.stage1->burn_time_s() == Approx(start_s + 2.0 * 20.0).epsilon(1e-14));
  CHECK(fly(c).time_s == Approx(start_s + 40.0).epsilon(1e-14));
}

TEST_CASE("throttle event: a stage-2 event counts from the stage's ignition in mission time", "[throttle]") {
  FlightConfig c = test::core_vehicle_config();
  set_primary(c);
  CoreStage s2 = test::upper_stage();
  c.vehicle.stage1->propellant_mass_kg = 5e5;
  const double s1_burn_s = 5e5 / kNominalFlow_kg_s;
  const double s2_flow_kg_s = test::kUpperStageFlow_kg_s;
  // The event starts before stage 2 ignites: its level holds from ignition to its end.
  s2.throttle_events = {{s1_burn_s - 5.0, 25.0, 0.7}};
  c.vehicle.stage2 = s2;
  const double held_s = 20.0;
  const double s2_burn_s = held_s + (1e5 - held_s * 0.7 * s2_flow_kg_s) / s2_flow_kg_s;
  CHECK(c.vehicle.final_burnout_s() == Approx(s1_burn_s + s2_burn_s).epsilon(1e-13));
  const FlightResult r = fly(c);
  REQUIRE(r.status == FlightStatus::Burnout);
  CHECK(r.time_s == Approx(s1_burn_s + s2_burn_s).epsilon(1e-13));
  CHECK(r.mass_kg == Approx(1e4).margin(1e-6));  // stage 1 dropped, stage 2's inert mass kept
}

TEST_CASE("throttle event: events out of order or overlapping are refused with the field named", "[throttle]") {
  FlightConfig c = bucket_config(40.0, 30.0, 0.65);
  c.vehicle.stage1->throttle_events.push_back({60.0, 10.0, 0.8});
  const auto v = c.vehicle.stage1->violation();
  REQUIRE(v);
  CHECK(v->field == "throttle_events[1].start_s");
  CHECK(v->constraint.find("ends at 70 s") != std::string::npos);
  CHECK_THROWS_AS(fly(c), ConfigError);
  c.vehicle.stage1->throttle_events = {{40.0, 30.0, 1.3}};
  REQUIRE(c.vehicle.stage1->violation());
  CHECK(c.vehicle.stage1->violation()->field == "throttle_events[0].level");
}

TEST_CASE("throttle event: its start, duration and level are design keys of the registry", "[throttle][design]") {
  FlightConfig c = bucket_config(40.0, 30.0, 0.65);
  const DesignParameter level = find_design_parameter("vehicle.stage1.throttle_events[0].level", c, "test");
  CHECK(level.value_in(c) == 0.65);
  CHECK(level.admits(0.5));
  CHECK_FALSE(level.admits(1.3));
  const DesignParameter start = find_design_parameter("vehicle.stage1.throttle_events[0].start_s", c, "test");
  const DesignParameter duration = find_design_parameter("vehicle.stage1.throttle_events[0].duration_s", c, "test");
  const DesignSpace space({{start, Interval{20.0, 50.0}}, {duration, Interval{10.0, 40.0}}, {level, Interval{0.5, 1.0}}});
  space.configure(c, std::vector<double>{25.0, 12.0, 0.75});
  const ThrottleEvent& e = c.vehicle.stage1->throttle_events[0];
  CHECK((e.start_s == 25.0 && e.duration_s == 12.0 && e.level == 0.75));
  // Burn time follows: 12 s at 75 % lengthens the burn by 3 s.
  CHECK(c.vehicle.stage1->burn_time_s() == Approx(kPropellant_kg / kNominalFlow_kg_s + 3.0).epsilon(1e-14));
  CHECK_THROWS_WITH(find_design_parameter("vehicle.stage1.throttle_events[1].level", c, "test.toml"),
                    Catch::Contains("throttle_events index 1 is out of range: the stage has 1 throttle events"));
  CHECK_THROWS_WITH(find_design_parameter("vehicle.stage2.throttle_events[0].level", c, "test.toml"),
                    Catch::Contains("the vehicle has no stage2"));

  // Two events whose bounds let the first run into the second: the space names the values that do.
  c.vehicle.stage1->throttle_events.push_back({80.0, 10.0, 0.8});
  const DesignParameter second = find_design_parameter("vehicle.stage1.throttle_events[1].start_s", c, "test");
  const DesignSpace overlapping({{start, Interval{20.0, 50.0}}, {duration, Interval{10.0, 40.0}}, {second, Interval{75.0, 100.0}}});
  const auto why = overlapping.throttle_overlap(c);
  REQUIRE(why);
  CHECK_THAT(*why, Catch::Contains("vehicle.stage1.throttle_events[1].start_s = 75 must be >= the end of throttle_events[0] (90 s)"));
  const DesignSpace apart({{start, Interval{20.0, 40.0}}, {duration, Interval{10.0, 30.0}}, {second, Interval{75.0, 100.0}}});
  CHECK_FALSE(apart.throttle_overlap(c));
}
