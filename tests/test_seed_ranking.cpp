/// The optimizer's seed policy on top of the shared case ranking (tests/test_case_ranking.cpp):
/// only flights that reached burnout with a finite miss are seeds, and every case inside the
/// success box (normalized miss <= 1) ties on the miss, so limits and GLOW decide among them.
#include <catch2/catch.hpp>
#include <limits>

#include "engine/optimize/seed_ranking.hpp"

TEST_CASE("seeds: burnout only, the success box tied on the miss", "[optimize]") {
  using theo::SeedCandidate;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<SeedCandidate> c{
      {0, true, 3.0, true, 1.0e6},   // outside the box
      {1, false, 0.1, true, 1.0e6},  // no burnout: never a seed
      {2, true, 0.9, false, 2.0e6},  // inside, limits violated
      {3, true, 0.5, true, 3.0e6},   // inside, limits ok, heavy
      {4, true, 0.95, true, 2.5e6},  // inside, limits ok, lighter: before row 3 despite a larger miss
      {5, true, 1.5, true, 0.5e6},   // outside, closer than row 0
      {6, true, nan, true, 0.1e6},   // no defined miss: never a seed
  };
  CHECK(theo::best_seed_rows(c, 10) == std::vector<std::uint64_t>{4, 3, 2, 5, 0});
  CHECK(theo::best_seed_rows(c, 2) == std::vector<std::uint64_t>{4, 3});
  CHECK(theo::best_seed_rows({}, 3).empty());
}
