/// The end of a pitch event into the gravity turn. The thesis's model turns the body axis onto the
/// relative velocity at once (alpha jumps to 0); the rate-limited realignment pitches there at its
/// rate: delta is continuous at the event, moves linearly at exactly the rate, and the gravity
/// turn begins at a located instant where alpha is 0; the alpha limit sees the whole manoeuvre.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/core/units.hpp"
#include "engine/flight/flight.hpp"
#include "engine/flight/flight_history.hpp"
#include "tests/test_core_vehicle.hpp"

namespace {

using namespace theo;

constexpr double kDeg = units::kRadPerDeg;
/// History phases (engine/flight/flight_history.hpp).
constexpr double kPitching = 2.0, kGravityTurn = 3.0, kRealigning = 4.0;

/// Pitch-over from 10 s for 15 s at -0.8 deg/s: alpha about -1 deg at its end.
FlightConfig pitch_over(double realignment_rate_deg_s) {
  FlightConfig c = test::core_vehicle_config();
  c.pitch.primary.start_s = 10.0;
  c.pitch.primary.duration_s = 15.0;
  c.pitch.primary.rate_rad_s = -0.8 * kDeg;
  c.pitch.realignment_rate_rad_s = realignment_rate_deg_s * kDeg;
  return c;
}

}  // namespace

TEST_CASE("realignment: at its rate from the attitude flown to alpha 0, then the gravity turn", "[pitch][realignment]") {
  const double rate_deg_s = 0.5;
  FlightHistory h;
  h.interval_s = 0.05;
  const FlightResult r = fly(pitch_over(rate_deg_s), &h);
  REQUIRE(r.status == FlightStatus::Burnout);
  REQUIRE(r.primary_pitch_end_s == 25.0);

  const FlightSample* before = nullptr;  // the last row of the pitch event, at its end
  const FlightSample* start = nullptr;   // the first row of the realignment
  const FlightSample* last = nullptr;    // its last row, where alpha is 0
  for (const FlightSample& s : h.samples) {
    if (s.phase == kPitching) before = &s;
    if (s.phase == kRealigning) {
      if (!start) start = &s;
      last = &s;
    }
  }
  REQUIRE(before);
  REQUIRE(start);
  REQUIRE(last);
  CHECK(before->time_s == 25.0);
  CHECK(start->time_s == 25.0);
  // Delta is continuous at the event (the plane moves from the launch azimuth's to v_rel's; the
  // elevation does not) and alpha starts below zero: the body axis is below the velocity.
  CHECK(start->pitch_rad == Approx(before->pitch_rad).margin(1e-12));
  REQUIRE(start->alpha_rad < -0.1 * kDeg);
  // Up at exactly the rate, to alpha 0 at the located end (integration accuracy).
  const double duration_s = last->time_s - start->time_s;
  CHECK(last->pitch_rad - start->pitch_rad == Approx(rate_deg_s * kDeg * duration_s).epsilon(1e-12));
  CHECK(std::abs(last->alpha_rad) < 1e-9);
  for (const FlightSample& s : h.samples) {
    if (s.phase != kRealigning) continue;
    CHECK(s.pitch_rad == Approx(start->pitch_rad + rate_deg_s * kDeg * (s.time_s - start->time_s)).epsilon(1e-12));
    CHECK(s.alpha_rad <= 1e-9);
  }
  // Then the gravity turn: alpha 0 from the realignment's end on.
  bool turned = false;
  for (const FlightSample& s : h.samples) {
    if (s.time_s > last->time_s && s.phase == kGravityTurn) {
      turned = true;
      CHECK(s.alpha_rad == 0.0);
    }
  }
  CHECK(turned);
  // The alpha limit saw the pitch event's end (the realignment only shrinks alpha from there).
  CHECK(r.max_alpha_rad >= std::abs(start->alpha_rad));
}

TEST_CASE("realignment: a faster rate ends sooner; the thesis's instant turn is rate 0 and the default", "[pitch][realignment]") {
  const FlightResult instant = fly(pitch_over(0.0));
  FlightConfig defaults = pitch_over(0.0);
  defaults.pitch = PitchProgram{defaults.pitch.primary, {}};
  const FlightResult plain = fly(defaults);
  CHECK(instant.altitude_m == plain.altitude_m);
  CHECK(instant.inertial_speed_m_s == plain.inertial_speed_m_s);

  const auto realignment_s = [](double rate_deg_s) {
    FlightHistory h;
    h.interval_s = 1.0;
    fly(pitch_over(rate_deg_s), &h);
    double first = NAN, end = NAN;
    for (const FlightSample& s : h.samples) {
      if (s.phase != kRealigning) continue;
      if (std::isnan(first)) first = s.time_s;
      end = s.time_s;
    }
    return end - first;
  };
  const double slow = realignment_s(0.25), fast = realignment_s(2.0);
  CHECK(fast > 0.0);
  CHECK(fast < slow);
  // The flight converges to the instant turn as the rate grows.
  const FlightResult quick = fly(pitch_over(50.0));
  CHECK(quick.altitude_m == Approx(instant.altitude_m).epsilon(1e-3));
}
