#include "engine/sweep/case_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace theo {

std::vector<std::uint64_t> rank_cases(std::vector<RankedCase> cases, std::size_t count) {
  // NaN compares false both ways, which would break the sort's strict weak order: rank it last.
  const auto number = [](double v) { return std::isnan(v) ? std::numeric_limits<double>::infinity() : v; };
  const auto key = [&](const RankedCase& c) {
    return std::tuple(std::isnan(c.miss), number(c.miss), !c.limits_ok, std::isnan(c.glow_kg), number(c.glow_kg));
  };
  std::stable_sort(cases.begin(), cases.end(), [&](const RankedCase& a, const RankedCase& b) { return key(a) < key(b); });
  std::vector<std::uint64_t> rows;
  for (std::size_t k = 0; k < cases.size() && k < count; ++k) rows.push_back(cases[k].row);
  return rows;
}

}  // namespace theo
