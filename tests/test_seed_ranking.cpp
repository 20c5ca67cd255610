/// Seed ranking for the optimizer (engine/optimize/seed_ranking.hpp): burnout only; normalized miss
/// first, with every case inside the success box (miss <= 1) tied; then limits respected; then GLOW;
/// ties in row order.
#include <catch2/catch.hpp>

#include "engine/optimize/seed_ranking.hpp"

TEST_CASE("seed cases are ranked by miss (success box tied), limits, then GLOW", "[optimize]") {
  using theo::SeedCandidate;
  const std::vector<SeedCandidate> c{
      {0, true, 3.0, true, 1.0e6},   // outside the box
      {1, false, 0.1, true, 1.0e6},  // no burnout: never a seed
      {2, true, 0.9, false, 2.0e6},  // inside, limits violated
      {3, true, 0.5, true, 3.0e6},   // inside, limits ok, heavy
      {4, true, 0.95, true, 2.5e6},  // inside, limits ok, lighter: before row 3 despite a larger miss
      {5, true, 1.5, true, 0.5e6},   // outside, closer than row 0
      {6, true, 0.5, true, 2.5e6},   // same key as row 4: row order
  };
  CHECK(theo::best_seed_rows(c, 10) == std::vector<std::uint64_t>{4, 6, 3, 2, 5, 0});
  CHECK(theo::best_seed_rows(c, 2) == std::vector<std::uint64_t>{4, 6});
  CHECK(theo::best_seed_rows({}, 3).empty());
}
