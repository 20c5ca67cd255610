/// The one case ranking (engine/sweep/case_ranking.hpp) shared by `theo filter/export --top` and
/// the optimizer's seeds: miss first, then limits respected, then GLOW; stable; NaN last.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "engine/sweep/case_ranking.hpp"

using theo::RankedCase;

TEST_CASE("cases rank by miss, then limits respected, then GLOW; ties keep input order", "[sweep][ranking]") {
  const std::vector<RankedCase> c{
      {10, 2.0, true, 1.0e6},   // larger miss: after every miss-1 case however light
      {11, 1.0, false, 0.5e6},  // limits violated: after the miss-1 cases that respect them
      {12, 1.0, true, 3.0e6},
      {13, 1.0, true, 2.5e6},   // lighter than row 12
      {14, 1.0, true, 2.5e6},   // same key as row 13: input order
      {15, 0.5, false, 9.0e6},  // smallest miss wins before limits and GLOW
  };
  CHECK(theo::rank_cases(c, 10) == std::vector<std::uint64_t>{15, 13, 14, 12, 11, 10});
  CHECK(theo::rank_cases(c, 3) == std::vector<std::uint64_t>{15, 13, 14});
  CHECK(theo::rank_cases(c, 0).empty());
  CHECK(theo::rank_cases({}, 3).empty());
}

TEST_CASE("the ranking of filter/export top N: a selection on target ranks by GLOW alone", "[sweep][ranking]") {
  // As theo filter/export --top build it: miss and limits left at their defaults (all alike).
  std::vector<RankedCase> c;
  const double glow[] = {3.1e6, 2.9e6, 3.0e6, 2.9e6};
  for (std::uint64_t row = 0; row < 4; ++row) c.push_back({.row = row, .glow_kg = glow[row]});
  CHECK(theo::rank_cases(c, 4) == std::vector<std::uint64_t>{1, 3, 2, 0});
}

TEST_CASE("a NaN miss or GLOW ranks after every number", "[sweep][ranking]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<RankedCase> c{
      {0, nan, true, 1.0e6}, {1, 5.0, true, nan}, {2, 5.0, true, 2.0e6}, {3, 1e300, false, 1.0e6}};
  CHECK(theo::rank_cases(c, 4) == std::vector<std::uint64_t>{2, 1, 3, 0});
}
