/// Self-adaptive differential evolution (jDE, Brest et al. 2006; pagmo::sade, variant
/// DE/rand/1/exp), restarted with doubling population: F and CR adapt per individual.
#include <pagmo/algorithms/sade.hpp>

#include "engine/optimize/pagmo_driver.hpp"

namespace theo {

namespace {

/// Twice the dimension, at least pagmo's 7: a small population for a small budget.
std::size_t sade_population(std::size_t n) { return std::max<std::size_t>(7, 2 * n); }

pagmo::algorithm sade_generation(unsigned seed) {
  // One generation per call (memory keeps the adapted F and CR); variant 2 (rand/1/exp), jDE
  // adaptation (1); its x and f tolerances end a run.
  return pagmo::algorithm{pagmo::sade(1u, 2u, 1u, 1e-6, 1e-6, true, seed)};
}

constexpr PagmoMethod kSade{"sade", sade_population, sade_generation};

}  // namespace

std::unique_ptr<GlobalSearch> make_sade_search(const GlobalSearchOptions& options, const NlpOptions& local) {
  return make_pagmo_search(kSade, options, local);
}

}  // namespace theo
