#pragma once
/// The processes one `theo sweep` runs on. Under an MPI launcher (mpirun, srun) the MPI layer
/// (tools/mpi/) provides them: rank 0 checks the output, writes the file and flies too, every other rank
/// flies the chunks rank 0 hands out. Without MPI, or with one rank, there is no SweepRanks and
/// this process flies every case (tools/cli/cmd_sweep.cpp).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>

#include "engine/flight/flight_config.hpp"
#include "engine/design/sweep_grid.hpp"
#include "engine/sweep/sweep_runner.hpp"

namespace theo {
class SweepWriter;
}

namespace theo::run {

/// What every rank flies: the study's base configuration and grid (each rank loads the same study).
struct SweepJob {
  const FlightConfig& base;
  const SweepGrid& grid;
  const CaseConfigurer& configure;
  std::size_t task_cases = 64;             ///< cases per oneTBB task within a rank
  int threads = 1;                         ///< this rank's oneTBB threads
  const std::atomic<bool>* stop = nullptr; ///< raised by SIGINT / SIGTERM: no new chunk starts
};

class SweepRanks {
 public:
  virtual ~SweepRanks() = default;
  virtual int size() const = 0;
  virtual int rank() const = 0;
  /// Rank 0: hands out the chunks from the writer's committed row on, one at a time to whichever
  /// rank (this one included) is free, and writes them in index order; calls `progress(committed
  /// rows, successes)` as rows commit. Returns the committed row count (== case count unless stopped).
  virtual std::uint64_t lead(const SweepJob& job, SweepWriter& writer,
                             const std::function<void(std::uint64_t, std::uint64_t)>& progress) = 0;
  /// Every other rank: flies what rank 0 hands out until it says stop. Returns the exit code
  /// (0 done, 130 interrupted, 2 rank 0 gave up on bad input).
  virtual int follow(const SweepJob& job) = 0;
  /// Rank 0, after the writer finished: records rank count and hosts in the file's root attributes.
  virtual void record(const std::filesystem::path& results) const = 0;
  /// Rank 0: one line per rank (host, threads, chunks and cases flown) and the writer's load.
  virtual void print_summary(std::ostream& out, double wall_s) const = 0;
};

}  // namespace theo::run
