#pragma once
/// Which cases of a sweep make the best starting points for the optimizer: the cases that reached
/// burnout, ordered by normalized miss (every case inside the success box counts as 1, a tie),
/// then limits respected before violated, then by GLOW; ties keep row order (deterministic): the
/// shared case ranking of engine/sweep/case_ranking.hpp with the seed policy (burnout only, the
/// success box tied) on top.
#include <cstdint>
#include <vector>

namespace theo {

struct SeedCandidate {
  std::uint64_t row = 0;
  bool burnout = false;         ///< status 0: the flight reached burnout
  double normalized_miss = 0.0; ///< RSS of the misses over their tolerances
  bool limits_ok = false;       ///< max q, alpha and q*alpha within the limits
  double glow_kg = 0.0;
};

/// The rows of the best `count` candidates, best first (fewer when fewer reached burnout).
std::vector<std::uint64_t> best_seed_rows(std::vector<SeedCandidate> candidates, std::size_t count);

}  // namespace theo
