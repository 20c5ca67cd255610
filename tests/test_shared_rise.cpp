/// SharedRise: flights that differ only in their pitch programs, flown on from the vertical rise's
/// kept step-end states, give fly()'s results bit for bit (every recorded field, the counts of
/// steps and right-hand sides included), whatever order their pitch starts come in, with a pitch
/// start before the rise's first step ends, on a thrust-curve breakpoint, between them and late in
/// the booster burn, for a vehicle that lifts off at ignition and for one whose lift-off is a
/// located event.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/flight/flight.hpp"
#include "engine/flight/shared_rise.hpp"
#include "engine/design/design_space.hpp"
#include "io/study/study.hpp"
#include "result_bits.hpp"

namespace {

using theo_test::result_bits;
const std::string kValidation = std::string(THEO_SOURCE_DIR) + "/studies/validation/validation.toml";

/// The RSRM curve's first breakpoints (studies/catalog/rsrm_thrust.csv): 1, 2, 4, 6, 8, 10, 13, 16 s.
/// Pitch starts: before the rise's first step ends (nothing to share), on a breakpoint (10 s, 16 s),
/// between, late, and out of order, so states kept for a later start serve earlier ones.
const std::vector<double> kPitchStarts_s{13.7, 0.5, 8.7, 10.0, 18.7, 9.7, 45.0, 16.0, 8.7};

void check_against_fly(const theo::FlightConfig& base) {
  // Pitch start and rate as a design space of two sweep axes; each case set through it.
  const theo::DesignSpace space({{theo::find_design_parameter("pitch_start_s", base, "test"), theo::GridValues{{0.0}}},
                                 {theo::find_design_parameter("pitch_rate_deg_s", base, "test"), theo::GridValues{{0.0}}}});
  theo::SharedRise rise(base);
  theo::FlightConfig c = base;
  for (std::size_t i = 0; i < kPitchStarts_s.size(); ++i) {
    INFO("pitch start " << kPitchStarts_s[i] << " s");
    const std::vector<double> point{kPitchStarts_s[i], i % 2 ? -0.3 : -0.45};  // the rise is shared whatever follows it
    space.configure(c, point);
    const theo::FlightResult shared = rise.fly(c);
    const theo::FlightResult alone = theo::fly(c);
    REQUIRE(result_bits(shared) == result_bits(alone));
  }
  // The rise was shared: every start but 0.5 s flew on from a kept state. A start at 0.5 s cannot:
  // the rise's first step is the initial 0.5 s step, which a pitch start at 0.5 s ends (or within
  // its reach, 0.5 s / kStretchToEventFraction, would have stretched).
  CHECK(rise.resumed_flights() == kPitchStarts_s.size() - 1);
}

}  // namespace

TEST_CASE("SharedRise: each pitch program flown on from the shared rise is fly()'s, bit for bit",
          "[flight][shared_rise]") {
  const theo::Study st = theo::load_study(kValidation);
  SECTION("lift-off at ignition") {
    REQUIRE(theo::fly(st.flight).liftoff_time_s == 0.0);
    check_against_fly(st.flight);
  }
  SECTION("lift-off located inside the rise") {
    // Thrust to weight 0.942 at ignition: the vehicle lifts off at 5.0 s, when the RSRM thrust has
    // risen and propellant has burnt (a state event between the 4 s and 6 s breakpoints).
    const theo::Study heavy = theo::load_study(kValidation, {"vehicle.payload_mass_kg=1400000.0"});
    const double liftoff_s = theo::fly(heavy.flight).liftoff_time_s;
    REQUIRE(liftoff_s > 4.0);
    REQUIRE(liftoff_s < 6.0);
    check_against_fly(heavy.flight);
  }
}
