#include "engine/optimize/seed_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace theo {

std::vector<std::uint64_t> best_seed_rows(std::vector<SeedCandidate> candidates, std::size_t count) {
  std::erase_if(candidates, [](const SeedCandidate& c) { return !c.burnout || !std::isfinite(c.normalized_miss); });
  const auto key = [](const SeedCandidate& c) {
    return std::tuple(std::max(c.normalized_miss, 1.0), !c.limits_ok, c.glow_kg);
  };
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](const SeedCandidate& a, const SeedCandidate& b) { return key(a) < key(b); });
  std::vector<std::uint64_t> rows;
  for (std::size_t k = 0; k < candidates.size() && k < count; ++k) rows.push_back(candidates[k].row);
  return rows;
}

}  // namespace theo
