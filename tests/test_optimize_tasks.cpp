/// The byte encodings of `theo optimize`'s tasks (tools/run/optimize_tasks.hpp), which carry runs between
/// MPI ranks: a run's outcome and a block's flights come back bit for bit (NaN included), and a
/// truncated or padded message is refused rather than read as something else.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "tools/run/optimize_tasks.hpp"

namespace {

theo::FlightResult flight(double glow_kg) {
  theo::FlightResult r;
  r.glow_kg = glow_kg;
  r.status = theo::FlightStatus::GroundImpact;
  r.liftoff_time_s = NAN;
  r.stage1_dry_before_boosters = true;
  r.steps = 1234;
  return r;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("an optimizer run's outcome survives its byte encoding bit for bit", "[optimize]") {
  theo::OptimizationRun run;
  run.summary.termination = theo::NlpTermination::Interrupted;
  run.summary.message = "interrupted (SIGINT or SIGTERM)";
  run.summary.x = {1.0 / 3.0, -0.0};
  run.summary.values = {true, 0.97, {1e-3, -2e-3, NAN}, {-1.0}};
  run.summary.violation = INFINITY;
  run.summary.evaluations = 2;
  run.summary.history = {{{0.1, 0.2}, 1.5, 0.25, false}};
  run.summary.evaluated = {{0, false, {0.1, 0.2}, {false, 0.0, {}, {}}}, {0, true, {0.1 + 1e-5, 0.2}, run.summary.values}};
  run.flights = {flight(3.2e6), flight(NAN)};
  run.objective = 3231506.9;

  theo::OptimizationRun back;
  theo::run::decode_run_outcome(theo::run::encode_run_outcome(run), back);
  const theo::NlpSummary& s = back.summary;
  CHECK(s.termination == theo::NlpTermination::Interrupted);
  CHECK(s.message == run.summary.message);
  REQUIRE(s.x.size() == 2);
  CHECK((same_bits(s.x[0], 1.0 / 3.0) && std::signbit(s.x[1])));
  CHECK((s.values.defined && s.values.objective == 0.97 && std::isnan(s.values.equality[2])));
  CHECK(s.violation == INFINITY);
  CHECK(s.evaluations == 2);
  REQUIRE(s.history.size() == 1);
  CHECK((s.history[0].x == run.summary.history[0].x && !s.history[0].defined && s.history[0].violation == 0.25));
  REQUIRE(s.evaluated.size() == 2);
  CHECK((s.evaluated[1].gradient && s.evaluated[1].x == run.summary.evaluated[1].x));
  CHECK_FALSE(s.evaluated[0].values.defined);
  REQUIRE(back.flights.size() == 2);
  CHECK((back.flights[0].glow_kg == 3.2e6 && back.flights[0].status == theo::FlightStatus::GroundImpact));
  CHECK((std::isnan(back.flights[1].glow_kg) && std::isnan(back.flights[1].liftoff_time_s)));
  CHECK((back.flights[1].stage1_dry_before_boosters && back.flights[1].steps == 1234));
  CHECK(back.objective == run.objective);
}

TEST_CASE("task messages that are cut short or padded are refused", "[optimize]") {
  std::vector<std::uint8_t> bytes = theo::run::encode_run_task({3, {0.5, 0.25}});
  const theo::run::RunTask task = theo::run::decode_run_task(bytes);
  CHECK((task.combination == 3 && task.x0 == std::vector<double>{0.5, 0.25}));
  bytes.pop_back();
  CHECK_THROWS_WITH(theo::run::decode_run_task(bytes), "optimizer run task: truncated");
  bytes = theo::run::encode_flights({flight(1.0)});
  bytes.push_back(0);
  CHECK_THROWS_WITH(theo::run::decode_flights(bytes), "seed sweep flights: trailing bytes");
  const theo::run::SeedSweepTask block = theo::run::decode_seed_sweep_task(theo::run::encode_seed_sweep_task({1, 64, 128}));
  CHECK((block.combination == 1 && block.begin == 64 && block.end == 128));
}
