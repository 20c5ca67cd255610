#include "engine/optimize/seed_ranking.hpp"

#include <algorithm>
#include <cmath>

#include "engine/sweep/case_ranking.hpp"

namespace theo {

std::vector<std::uint64_t> best_seed_rows(std::vector<SeedCandidate> candidates, std::size_t count) {
  std::vector<RankedCase> ranked;
  for (const SeedCandidate& c : candidates) {
    if (!c.burnout || !std::isfinite(c.normalized_miss)) continue;  // never a seed
    // Inside the success box every miss counts alike (1): limits and GLOW decide there.
    ranked.push_back({c.row, std::max(c.normalized_miss, 1.0), c.limits_ok, c.glow_kg});
  }
  return rank_cases(std::move(ranked), count);
}

}  // namespace theo
