#pragma once
/// What every pagmo method of this folder shares: the problem as pagmo sees it (the unit box, the
/// penalty merit as its fitness, every evaluation recorded in order), one generation per evolve
/// call so the budget and an interruption are exact, restarts from a fresh random population of
/// twice the size when a generation ends the method's own run (its x or f tolerance) or ten
/// generations improve nothing, and the summary of the lowest-merit point.
#include <cstddef>
#include <cstdint>
#include <memory>

#include <pagmo/algorithm.hpp>

#include "engine/optimize/global_search.hpp"

namespace theo {

/// A pagmo method as the driver runs it.
struct PagmoMethod {
  const char* name;
  /// Population of the first run for n variables (each restart doubles it).
  std::size_t (*first_population)(std::size_t n);
  /// The method for one generation per evolve call, its adapted state kept between calls, its
  /// random stream from `seed`.
  pagmo::algorithm (*one_generation)(unsigned seed);
};

/// The GlobalSearch that runs `method` (which must outlive it: the method files' constants) with
/// `options`; `local` gives the tolerances that judge feasibility.
std::unique_ptr<GlobalSearch> make_pagmo_search(const PagmoMethod& method, const GlobalSearchOptions& options,
                                                const NlpOptions& local);

}  // namespace theo
