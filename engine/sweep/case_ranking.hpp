#pragma once
/// The one ranking of sweep cases: closest to the target first, then limits respected before
/// violated, then lightest (GLOW). `theo filter/export --top` ranks a selection that is already
/// on target (and within limits) by GLOW alone (miss 0, limits ok: every case alike on those
/// keys); the optimizer's seeds (engine/optimize/seed_ranking.hpp) use all three keys.
#include <cstdint>
#include <vector>

namespace theo {

/// One case's ranking key.
struct RankedCase {
  std::uint64_t row = 0;  ///< row of the case in /cases (or in the caller's list)
  double miss = 0.0;      ///< distance from the target [-]; equal values tie (smaller first)
  bool limits_ok = true;  ///< every structural limit respected (ranks before violated)
  double glow_kg = 0.0;   ///< gross lift-off mass [kg] (lighter first)
};

/// The rows of the best `count` cases, best first. Stable: ties keep the input order, so the
/// ranking is deterministic. A NaN miss or GLOW ranks after every number (a defined order for a
/// failed flight's record).
std::vector<std::uint64_t> rank_cases(std::vector<RankedCase> cases, std::size_t count);

}  // namespace theo
