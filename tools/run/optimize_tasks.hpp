#pragma once
/// The tasks of `theo optimize` and their outputs as bytes, so that any process of the run can do
/// them (tools/run/task_ranks.hpp, tools/mpi/): a block of seed-sweep cases, and one local optimization
/// (a run) from its seed. The encodings are exact (doubles as their bits): a task done on another
/// rank gives the same file as one done here.
#include <cstdint>
#include <vector>

#include "engine/flight/flight_result.hpp"
#include "io/results/optimize_file.hpp"

namespace theo::run {

/// Cases [begin, end) of the seed sweep of integer combination `combination`.
struct SeedSweepTask {
  std::uint64_t combination = 0, begin = 0, end = 0;
};
std::vector<std::uint8_t> encode_seed_sweep_task(const SeedSweepTask& task);
SeedSweepTask decode_seed_sweep_task(const std::vector<std::uint8_t>& bytes);

/// A block's flights, in case order (fewer than asked when the block was interrupted).
std::vector<std::uint8_t> encode_flights(const std::vector<FlightResult>& flights);
std::vector<FlightResult> decode_flights(const std::vector<std::uint8_t>& bytes);

/// One run: optimize integer combination `combination` from the continuous variables `x0`.
struct RunTask {
  std::uint64_t combination = 0;
  std::vector<double> x0;
};
std::vector<std::uint8_t> encode_run_task(const RunTask& task);
RunTask decode_run_task(const std::vector<std::uint8_t>& bytes);

/// One global search: island `island` of integer combination `combination`, its first population
/// holding `starts` (continuous variables).
struct SearchTask {
  std::uint64_t combination = 0, island = 0;
  std::vector<std::vector<double>> starts;
};
std::vector<std::uint8_t> encode_search_task(const SearchTask& task);
SearchTask decode_search_task(const std::vector<std::uint8_t>& bytes);

/// One relaxation run of a certificate: integer combination `combination` from `x0` with limit
/// `limit` (an index of kRelaxedLimits) multiplied by `factor`.
struct RelaxationTask {
  std::uint64_t combination = 0, limit = 0;
  double factor = 1.0;
  std::vector<double> x0;
};
std::vector<std::uint8_t> encode_relaxation_task(const RelaxationTask& task);
RelaxationTask decode_relaxation_task(const std::vector<std::uint8_t>& bytes);

/// What a run (a local solve or a global search) produces: `summary`, `flights` and `objective` of an OptimizationRun (the caller
/// knows its seed and combination).
std::vector<std::uint8_t> encode_run_outcome(const OptimizationRun& run);
/// Fills `run.summary`, `run.flights` and `run.objective` from `bytes`.
void decode_run_outcome(const std::vector<std::uint8_t>& bytes, OptimizationRun& run);

}  // namespace theo::run
