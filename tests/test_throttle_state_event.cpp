/// State-triggered throttle events (a Mach window, a dynamic-pressure window) against the history
/// and a hand calculation: each change is a located state event, so the history's row at it has
/// the Mach number (or q) at the window's edge to within the event tolerance times its rate;
/// inside the window thrust and mass flow are the stage's at the level (LiquidCluster::thrust_n at
/// the ambient pressure: the back-pressure loss stays); the stage burns out exactly when its
/// propellant is spent, the full flow times the time outside the window plus level times the flow
/// inside it, whose instant follows from the located changes alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "engine/core/config_error.hpp"
#include "engine/core/units.hpp"
#include "engine/design/design_space.hpp"
#include "engine/flight/flight.hpp"
#include "engine/flight/flight_history.hpp"
#include "engine/integrators/ode.hpp"
#include "tests/test_core_vehicle.hpp"

namespace {

using namespace theo;

// The test vehicle (tests/test_core_vehicle.hpp): 2 engines of 7.5 MN, Isp 300 s; 800 t propellant, 100 t inert.
constexpr double kPropellant_kg = 8e5, kInert_kg = 1e5;
constexpr double kNominalFlow_kg_s = 2.0 * 7.5e6 / (300.0 * units::kStandardGravity_m_s2);

FlightConfig throttled_config(const ThrottleEvent& e) {
  FlightConfig c = test::core_vehicle_config();
  c.pitch.primary.start_s = 10.0;
  c.pitch.primary.duration_s = 10.0;
  c.pitch.primary.rate_rad_s = -0.5 * units::kRadPerDeg;
  c.vehicle.stage1->throttle_events = {e};
  return c;
}

ThrottleEvent mach_window(double start_mach, double end_mach, double level) {
  ThrottleEvent e;
  e.trigger = ThrottleTrigger::Mach;
  e.start_mach = start_mach;
  e.end_mach = end_mach;
  e.level = level;
  return e;
}

ThrottleEvent pressure_window(double above_pa, double level) {
  ThrottleEvent e;
  e.trigger = ThrottleTrigger::DynamicPressure;
  e.above_dynamic_pressure_pa = above_pa;
  e.level = level;
  return e;
}

/// The instants of the history's throttle changes, each with the row before it and the row after.
struct Change {
  FlightSample before, after;
};
std::vector<Change> throttle_changes(const FlightHistory& h) {
  std::vector<Change> out;
  for (std::size_t i = 1; i < h.samples.size(); ++i) {
    if ((int(h.samples[i].events) & kEventThrottleChange) && h.samples[i - 1].time_s == h.samples[i].time_s) {
      out.push_back({h.samples[i - 1], h.samples[i]});
    }
  }
  return out;
}

/// A flight to burnout with its 1 s history and the throttle changes it holds, of which there
/// must be `changes`.
struct ThrottledFlight {
  FlightResult result;
  FlightHistory history;
  std::vector<Change> changes;
};
ThrottledFlight fly_throttled(const FlightConfig& c, std::size_t changes) {
  ThrottledFlight f;
  f.history.interval_s = 1.0;
  f.result = fly(c, &f.history);
  REQUIRE(f.result.status == FlightStatus::Burnout);
  f.changes = throttle_changes(f.history);
  REQUIRE(f.changes.size() == changes);
  return f;
}

/// d(member)/dt at time t from the history's rows one interval either side (a central difference).
double rate_at(const FlightHistory& h, double FlightSample::*member, double t) {
  const FlightSample *before = nullptr, *after = nullptr;
  for (const FlightSample& s : h.samples) {
    if (s.time_s < t) before = &s;
    if (s.time_s > t && !after) after = &s;
  }
  REQUIRE((before && after));
  return (after->*member - before->*member) / (after->time_s - before->time_s);
}

/// The window's edge is crossed where its located change is: the quantity there is within the
/// event's time bracket (ode::kEventTimeTolerance max(1, t)) times its rate of the edge, on the
/// far side of it (state events fire at g <= 0).
void check_edge(const FlightHistory& h, const Change& c, double FlightSample::*member, double edge, bool rising) {
  const double t = c.after.time_s;
  const double bracket = ode::kEventTimeTolerance * std::max(1.0, t);
  const double rate = rate_at(h, member, t);
  INFO("t = " << t << " s, value " << c.after.*member << ", edge " << edge << ", rate " << rate);
  CHECK(c.before.*member == c.after.*member);  // one state, two throttles
  CHECK(std::abs(c.after.*member - edge) <= 2.0 * std::abs(rate) * bracket);
  CHECK((rising ? c.after.*member >= edge : c.after.*member <= edge));
}

/// Every powered row: thrust and mass flow the stage's at `level` strictly inside (t0, t1), at its
/// own throttle outside; returns the rows inside.
int check_levels(const FlightConfig& c, const FlightHistory& h, double t0, double t1, double level) {
  int inside = 0;
  for (const FlightSample& s : h.samples) {
    if (s.thrust_n == 0.0 || s.time_s == t0 || s.time_s == t1) continue;
    const bool held = s.time_s > t0 && s.time_s < t1;
    const LiquidCluster engines = c.vehicle.stage1->engines_at(held ? level : 1.0);
    INFO("t = " << s.time_s << " s");
    CHECK(s.thrust_n == Approx(engines.thrust_n(s.pressure_pa)).epsilon(1e-13));
    CHECK(s.mass_flow_kg_s == Approx(engines.mass_flow_kg_s()).epsilon(1e-14));
    CHECK(engines.mass_flow_kg_s() == Approx((held ? level : 1.0) * kNominalFlow_kg_s).epsilon(1e-14));
    inside += held ? 1 : 0;
  }
  return inside;
}

/// Burnout when the propellant is spent: full flow before t0 and after t1, level x flow between.
double hand_burnout_s(double t0, double t1, double level) {
  const double left_kg = kPropellant_kg - kNominalFlow_kg_s * t0 - level * kNominalFlow_kg_s * (t1 - t0);
  return t1 + left_kg / kNominalFlow_kg_s;
}

}  // namespace

TEST_CASE("throttle state event: a Mach window changes where the Mach number crosses its edges", "[throttle]") {
  const double level = 0.65;
  const FlightConfig c = throttled_config(mach_window(0.8, 1.6, level));
  const ThrottledFlight f = fly_throttled(c, 2);
  const FlightResult& r = f.result;
  const FlightHistory& h = f.history;
  const std::vector<Change>& changes = f.changes;
  check_edge(h, changes[0], &FlightSample::mach, 0.8, true);
  check_edge(h, changes[1], &FlightSample::mach, 1.6, true);
  const double t0 = changes[0].after.time_s, t1 = changes[1].after.time_s;
  CHECK(changes[0].after.thrust_n < changes[0].before.thrust_n);  // down, then back up
  CHECK(changes[1].after.thrust_n > changes[1].before.thrust_n);
  CHECK(check_levels(c, h, t0, t1, level) >= 5);
  // The burnout: exactly when the propellant is spent, the stage's inert mass left.
  CHECK(r.time_s == Approx(hand_burnout_s(t0, t1, level)).epsilon(1e-14));
  CHECK(r.mass_kg == Approx(kInert_kg).margin(1e-6));
  CHECK(r.propellant_remaining_kg == Approx(0.0).margin(1e-6));
}

TEST_CASE("throttle state event: a dynamic-pressure window holds while q exceeds its level", "[throttle]") {
  FlightConfig plain = throttled_config(mach_window(0.8, 1.6, 1.0));
  plain.vehicle.stage1->throttle_events.clear();
  const FlightResult full = fly(plain);
  const double above_pa = 0.6 * full.max_dynamic_pressure_pa, level = 0.7;
  const FlightConfig c = throttled_config(pressure_window(above_pa, level));
  const ThrottledFlight f = fly_throttled(c, 2);
  const FlightResult& r = f.result;
  const FlightHistory& h = f.history;
  const std::vector<Change>& changes = f.changes;
  check_edge(h, changes[0], &FlightSample::dynamic_pressure_pa, above_pa, true);
  check_edge(h, changes[1], &FlightSample::dynamic_pressure_pa, above_pa, false);
  const double t0 = changes[0].after.time_s, t1 = changes[1].after.time_s;
  CHECK(t0 < full.max_dynamic_pressure_time_s);
  CHECK(check_levels(c, h, t0, t1, level) >= 5);
  // Throttled down, q peaks lower than at full throttle, and above the level (it was crossed).
  CHECK(r.max_dynamic_pressure_pa < full.max_dynamic_pressure_pa);
  CHECK(r.max_dynamic_pressure_pa > above_pa);
  CHECK(r.time_s == Approx(hand_burnout_s(t0, t1, level)).epsilon(1e-14));
  CHECK(r.mass_kg == Approx(kInert_kg).margin(1e-6));
}

TEST_CASE("throttle state event: a window never reached flies as the stage without it", "[throttle]") {
  // The burnout is located (landed on at propellant / flow, the time event's own instant), the
  // witness never fires: the same steps, bit for bit.
  FlightConfig plain = throttled_config(mach_window(0.8, 1.6, 1.0));
  plain.vehicle.stage1->throttle_events.clear();
  const FlightResult a = fly(plain);
  const FlightResult b = fly(throttled_config(mach_window(80.0, 90.0, 0.5)));
  CHECK(b.time_s == a.time_s);
  CHECK(b.time_s == kPropellant_kg / kNominalFlow_kg_s);
  CHECK(b.altitude_m == a.altitude_m);
  CHECK(b.inertial_speed_m_s == a.inertial_speed_m_s);
  CHECK(b.mass_kg == a.mass_kg);
}

TEST_CASE("throttle state event: stage 2 ignites at a located stage-1 burnout and burns out when spent", "[throttle]") {
  const double level = 0.6;
  FlightConfig c = throttled_config(mach_window(0.9, 1.5, level));
  CoreStage s2 = test::upper_stage();
  c.vehicle.stage1->propellant_mass_kg = 5e5;
  c.vehicle.stage2 = s2;
  const ThrottledFlight f = fly_throttled(c, 2);
  const FlightResult& r = f.result;
  const FlightHistory& h = f.history;
  const std::vector<Change>& changes = f.changes;
  const double t0 = changes[0].after.time_s, t1 = changes[1].after.time_s;
  const double s1_burnout_s = t1 + (5e5 - kNominalFlow_kg_s * (t0 + level * (t1 - t0))) / kNominalFlow_kg_s;
  const double s2_flow_kg_s = test::kUpperStageFlow_kg_s;
  CHECK(r.stage_separation_s == Approx(s1_burnout_s).epsilon(1e-14));
  CHECK(r.time_s == Approx(s1_burnout_s + 1e5 / s2_flow_kg_s).epsilon(1e-14));
  CHECK(r.mass_kg == Approx(1e4).margin(1e-6));  // stage 1 dropped, stage 2's inert mass kept
  // Stage 2 was lit from the separation on: its flow in the rows after it.
  for (const FlightSample& s : h.samples) {
    if (s.time_s > s1_burnout_s && s.thrust_n > 0.0) CHECK(s.mass_flow_kg_s == Approx(s2_flow_kg_s).epsilon(1e-14));
  }
}

TEST_CASE("throttle state event: a later window's start already passed when armed starts at once", "[throttle]") {
  // Mach 0.8-1.0 at 0.7, then 0.9-2.0 at 0.8: armed at Mach 1.0, the second starts there at once.
  FlightConfig c = throttled_config(mach_window(0.8, 1.0, 0.7));
  c.vehicle.stage1->throttle_events.push_back(mach_window(0.9, 2.0, 0.8));
  const ThrottledFlight f = fly_throttled(c, 3);
  const FlightResult& r = f.result;
  const FlightHistory& h = f.history;
  const std::vector<Change>& changes = f.changes;
  check_edge(h, changes[1], &FlightSample::mach, 1.0, true);
  const LiquidCluster second = c.vehicle.stage1->engines_at(0.8);
  CHECK(changes[1].after.mass_flow_kg_s == Approx(second.mass_flow_kg_s()).epsilon(1e-14));
  check_edge(h, changes[2], &FlightSample::mach, 2.0, true);
  const double t0 = changes[0].after.time_s, t1 = changes[1].after.time_s, t2 = changes[2].after.time_s;
  const double left_kg = kPropellant_kg - kNominalFlow_kg_s * (t0 + 0.7 * (t1 - t0) + 0.8 * (t2 - t1));
  CHECK(r.time_s == Approx(t2 + left_kg / kNominalFlow_kg_s).epsilon(1e-14));
}

TEST_CASE("throttle state event: forms, ranges and design keys", "[throttle][design]") {
  FlightConfig c = throttled_config(mach_window(1.2, 1.0, 0.7));
  REQUIRE(c.vehicle.stage1->violation());
  CHECK(c.vehicle.stage1->violation()->field == "throttle_events[0].end_mach");
  CHECK_THROWS_AS(fly(c), ConfigError);
  c.vehicle.stage1->throttle_events = {mach_window(0.8, 1.6, 0.7), ThrottleEvent{40.0, 10.0, 0.8}};
  REQUIRE(c.vehicle.stage1->violation());
  CHECK(c.vehicle.stage1->violation()->field == "throttle_events[1].start_s");
  c.vehicle.stage1->throttle_events = {pressure_window(0.0, 0.7)};
  CHECK(c.vehicle.stage1->violation()->field == "throttle_events[0].above_dynamic_pressure_pa");

  c.vehicle.stage1->throttle_events = {pressure_window(30000.0, 0.7)};
  const DesignParameter q = find_design_parameter("vehicle.stage1.throttle_events[0].above_dynamic_pressure_psf", c, "t");
  CHECK(q.value_in(c) == Approx(30000.0 / units::kPascalPerPsf).epsilon(1e-15));
  CHECK_FALSE(q.admits(0.0));
  const DesignParameter level = find_design_parameter("vehicle.stage1.throttle_events[0].level", c, "t");
  const DesignSpace space({{q, Interval{500.0, 700.0}}, {level, Interval{0.5, 1.0}}});
  space.configure(c, std::vector<double>{650.0, 0.75});
  CHECK(c.vehicle.stage1->throttle_events[0].above_dynamic_pressure_pa == Approx(650.0 * units::kPascalPerPsf).epsilon(1e-15));
  CHECK(c.vehicle.stage1->throttle_events[0].level == 0.75);
  CHECK_THROWS_WITH(find_design_parameter("vehicle.stage1.throttle_events[0].start_mach", c, "t.toml"),
                    Catch::Contains("throttle_events[0] is a dynamic-pressure window (above_dynamic_pressure_psf), not a Mach window"));
  CHECK_THROWS_WITH(find_design_parameter("vehicle.stage1.throttle_events[0].start_s", c, "t.toml"),
                    Catch::Contains("not a time window"));
  c.vehicle.stage1->throttle_events = {mach_window(0.8, 1.6, 0.7)};
  const DesignParameter start = find_design_parameter("vehicle.stage1.throttle_events[0].start_mach", c, "t");
  const DesignParameter end = find_design_parameter("vehicle.stage1.throttle_events[0].end_mach", c, "t");
  DesignSpace({{start, Interval{0.5, 1.0}}, {end, Interval{1.2, 2.0}}}).configure(c, std::vector<double>{0.9, 1.4});
  CHECK((c.vehicle.stage1->throttle_events[0].start_mach == 0.9 && c.vehicle.stage1->throttle_events[0].end_mach == 1.4));
  // A space in which the window could end below its start is refused before the first flight,
  // naming its worst point: the latest start against the earliest end.
  CHECK_FALSE(DesignSpace({{start, Interval{0.5, 1.0}}, {end, Interval{1.2, 2.0}}}).throttle_overlap(c));
  const auto why = DesignSpace({{start, Interval{0.5, 1.3}}, {end, Interval{1.2, 2.0}}}).throttle_overlap(c);
  REQUIRE(why);
  CHECK_THAT(*why, Catch::Contains("vehicle.stage1.throttle_events[0].end_mach = 1.2 must be > its start_mach (1.3)"));
}
