#include "engine/optimize/global_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace theo {

std::vector<std::string> global_search_algorithms() { return {"none", "cmaes", "sade"}; }

std::optional<FieldViolation> GlobalSearchOptions::violation() const {
  bool known = false;
  for (const std::string& a : global_search_algorithms()) known = known || a == algorithm;
  if (!known) return FieldViolation{"global", NAN, "one of \"none\", \"cmaes\", \"sade\" (not \"" + algorithm + "\")"};
  if (auto v = range_violation("global_evaluations", double(max_evaluations), kMaxEvaluations)) return v;
  if (auto v = range_violation("islands", double(islands), kIslands)) return v;
  return range_violation("penalty", penalty, kPenalty);
}

double penalty_merit(const NlpValues& v, double equality_tolerance, double inequality_tolerance, double penalty) {
  if (!v.defined) return std::numeric_limits<double>::infinity();
  double excess = 0.0;
  for (double h : v.equality) excess += std::max(0.0, std::abs(h) - equality_tolerance);
  for (double g : v.inequality) excess += std::max(0.0, g - inequality_tolerance);
  const double merit = v.objective + penalty * excess;
  return std::isnan(merit) ? std::numeric_limits<double>::infinity() : merit;
}

std::uint64_t search_stream_seed(std::uint64_t seed, std::uint64_t combination, std::uint64_t island) {
  // SplitMix64 (Steele, Lea & Flood 2014) over the three numbers in turn.
  std::uint64_t z = seed;
  for (std::uint64_t part : {combination, island, std::uint64_t{0}}) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    z ^= part;
  }
  return z;
}

}  // namespace theo
