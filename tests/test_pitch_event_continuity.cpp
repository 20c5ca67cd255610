/// Which pitch-event boundaries leave the right-hand side continuous (FlightRun keeps the
/// first-same-as-last derivative across those, issue 10). A pitch event starts from the pitch
/// angle flown (pitch_angle_rad of the point), in the plane the body axis lies in, so dy/dt under
/// the new mode equals dy/dt under the old one to rounding: from the vertical rise (launch plane),
/// from a gravity turn (v_rel's plane, body axis = v_rel's direction), from another pitch event in
/// v_rel's plane. Where a pitch event ends into a gravity turn, or the primary (launch plane) ends
/// into a secondary event (v_rel's plane), the body axis jumps, and so does the acceleration.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "engine/flight/flight_dynamics.hpp"
#include "tests/test_core_vehicle.hpp"
#include "tests/test_flight_state.hpp"

namespace {

using namespace theo;
constexpr double kDeg = std::numbers::pi / 180.0;
/// Rounding of the angle's round trip through sin, cos and atan2 (a few 1e-16 rad) moves the
/// acceleration's direction by as much: well below 1e-12 of |a| (~10-40 m/s^2 here).
constexpr double kContinuous = 1e-12;
/// A jump of the body axis by >= 0.1 deg moves the thrust's direction by >= 1.7e-3 rad.
constexpr double kJump = 1e-4;

Eigen::Vector3d acceleration(const FlightDynamics& dyn, double t, const FlightStateVector& y, const FlightMode& m) {
  FlightCursors cur;
  FlightPoint p;
  dyn.evaluate(t, y, m, cur, p);
  return p.acceleration;
}

double pitch_now(const FlightDynamics& dyn, double t, const FlightStateVector& y, const FlightMode& m) {
  FlightCursors cur;
  FlightPoint p;
  dyn.evaluate(t, y, m, cur, p);
  return pitch_angle_rad(p);
}

/// |a(new mode) - a(old mode)| / |a(old mode)| at (t, y).
double relative_jump(const FlightDynamics& dyn, double t, const FlightStateVector& y, const FlightMode& before,
                     const FlightMode& after) {
  const Eigen::Vector3d a0 = acceleration(dyn, t, y, before), a1 = acceleration(dyn, t, y, after);
  return (a1 - a0).norm() / a0.norm();
}

}  // namespace

TEST_CASE("pitch events: a pitch start keeps dy/dt continuous, a pitch end into a gravity turn does not",
          "[flight][events]") {
  const FlightConfig cfg = test::core_vehicle_config();
  const FlightDynamics dyn(cfg);
  const double t = 120.0;
  FlightMode base;
  base.lifted_off = true;
  base.stage1_burning = true;

  SECTION("vertical rise to the primary event, in the launch plane") {
    const FlightStateVector y = test::flight_state(cfg.planet, 28.4, -80.6, 300.0, 60.0, 89.0, 95.0, 1.2e6);
    FlightMode vertical = base;  // default attitude: Vertical
    FlightMode pitching = vertical;
    pitching.start_pitch(t, pitch_now(dyn, t, y, vertical), -0.4 * kDeg);
    CHECK(relative_jump(dyn, t, y, vertical, pitching) < kContinuous);
  }
  const FlightStateVector y = test::flight_state(cfg.planet, 30.1, -75.0, 38000.0, 1400.0, 28.0, 95.0, 1.2e6);
  FlightMode pitching = base;  // a secondary event in v_rel's plane, 20 s in, alpha nonzero
  pitching.start_pitch(t - 20.0, 30.0 * kDeg, -0.16 * kDeg);
  pitching.pitch_in_launch_plane = false;
  SECTION("gravity turn to a secondary event, in v_rel's plane") {
    FlightMode turn = base;
    turn.attitude = Attitude::GravityTurn;
    turn.pitch_in_launch_plane = false;
    FlightMode next = turn;
    next.start_pitch(t, pitch_now(dyn, t, y, turn), 0.012 * kDeg);
    CHECK(relative_jump(dyn, t, y, turn, next) < kContinuous);
  }
  SECTION("one secondary event into the next") {
    FlightMode next = pitching;
    next.start_pitch(t, pitch_now(dyn, t, y, pitching), -0.09 * kDeg);
    CHECK(relative_jump(dyn, t, y, pitching, next) < kContinuous);
  }
  SECTION("a pitch event's end into a gravity turn swings the body axis onto v_rel") {
    FlightMode turn = pitching;
    turn.attitude = Attitude::GravityTurn;
    CHECK(relative_jump(dyn, t, y, pitching, turn) > kJump);
  }
  SECTION("the primary's end into a secondary event changes the pitch plane") {
    FlightMode primary = pitching;
    primary.pitch_in_launch_plane = true;  // the launch azimuth (70 deg) is not v_rel's heading (95 deg)
    FlightMode next = primary;
    next.pitch_in_launch_plane = false;
    next.start_pitch(t, pitch_now(dyn, t, y, primary), -0.09 * kDeg);
    CHECK(relative_jump(dyn, t, y, primary, next) > kJump);
  }
}
