/// CMA-ES (Hansen & Ostermeier 2001; pagmo::cmaes) restarted with doubling population (IPOP-CMA-ES,
/// Auger & Hansen 2005): the mean starts at the population's best point, the step at half the box.
#include <cmath>

#include <pagmo/algorithms/cmaes.hpp>

#include "engine/optimize/pagmo_driver.hpp"

namespace theo {

namespace {

/// Hansen's default 4 + 3 ln n, at least pagmo's 5.
std::size_t cmaes_population(std::size_t n) {
  return std::max<std::size_t>(5, 4 + static_cast<std::size_t>(3.0 * std::log(double(n))));
}

pagmo::algorithm cmaes_generation(unsigned seed) {
  // One generation per call, adapted state kept (memory), samples kept inside the box; the
  // default learning rates; sigma0 0.5 of the box; its x and f tolerances end a run.
  return pagmo::algorithm{pagmo::cmaes(1u, -1, -1, -1, -1, 0.5, 1e-6, 1e-6, true, true, seed)};
}

constexpr PagmoMethod kCmaes{"cmaes", cmaes_population, cmaes_generation};

}  // namespace

std::unique_ptr<GlobalSearch> make_cmaes_search(const GlobalSearchOptions& options, const NlpOptions& local) {
  return make_pagmo_search(kCmaes, options, local);
}

}  // namespace theo
