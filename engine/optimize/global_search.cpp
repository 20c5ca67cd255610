#include "engine/optimize/global_search.hpp"

#include "engine/core/config_error.hpp"

namespace theo {

// The method files (one per algorithm).
std::unique_ptr<GlobalSearch> make_cmaes_search(const GlobalSearchOptions& options, const NlpOptions& local);
std::unique_ptr<GlobalSearch> make_sade_search(const GlobalSearchOptions& options, const NlpOptions& local);

std::unique_ptr<GlobalSearch> make_global_search(const GlobalSearchOptions& options, const NlpOptions& local) {
  if (const auto v = options.violation()) throw ConfigError("global search: " + v->field + ": must be " + v->constraint);
  if (options.algorithm == "sade") return make_sade_search(options, local);
  if (options.algorithm == "cmaes") return make_cmaes_search(options, local);
  throw ConfigError("global search: algorithm \"none\" searches nothing");
}

}  // namespace theo
