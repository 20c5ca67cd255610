#pragma once
/// A sweep over MPI ranks with one writer (tools/run/sweep_ranks.hpp). Rank 0 writes the file and
/// hands out whole HDF5 chunks (kSweepChunkRows cases) one at a time to whichever rank is free; a
/// thread of rank 0 flies chunks too. Every rank flies its chunk with the oneTBB pipeline
/// (engine/sweep/sweep_runner.hpp), encodes it (shuffle + deflate) and sends it; rank 0 writes the
/// chunks in index order with H5Dwrite_chunk. A chunk's bytes depend only on its case indices, so
/// the file's datasets are bitwise those of a one-process run for any rank and thread counts.
///
/// Faults: rows commit chunk by chunk in index order, so a killed rank (and the job mpirun or the
/// scheduler then ends) leaves a file `--resume` completes, with any rank count or without MPI.
/// SIGINT / SIGTERM: no new chunk is handed out, chunks still being flown are written if they
/// complete, the file is flushed and every rank exits 130.
#include <cstdint>
#include <string>
#include <vector>

#include "tools/mpi/mpi_session.hpp"
#include "tools/run/sweep_ranks.hpp"

namespace theo::mpi {

class MpiSweepRanks final : public run::SweepRanks {
 public:
  explicit MpiSweepRanks(const Session& session) : session_(session) {}
  int size() const override { return session_.size(); }
  int rank() const override { return session_.rank(); }
  std::uint64_t lead(const run::SweepJob& job, SweepWriter& writer,
                     const std::function<void(std::uint64_t, std::uint64_t)>& progress) override;
  int follow(const run::SweepJob& job) override;
  void record(const std::filesystem::path& results) const override;
  void print_summary(std::ostream& out, double wall_s) const override;

  /// The sweep failed on this rank with `message` (bad input, I/O error): makes sure no rank waits
  /// for it forever. Rank 0 cancels the ranks still waiting; another rank tells rank 0, which
  /// reports it and goes on without it. Returns whether this process should print the message
  /// (rank 0 only: one report per failure).
  bool settle_failure(const std::string& message);

 private:
  enum class State { before, leading, following, settled };
  /// What rank 0 learns about each rank.
  struct RankRecord {
    std::string host;
    int threads = 0;
    std::uint64_t chunks = 0, cases = 0;
    bool failed = false;
  };
  const Session& session_;
  State state_ = State::before;
  std::vector<RankRecord> ranks_;
  std::uint64_t sent_bytes_ = 0, sent_cases_ = 0;  ///< chunk messages from the other ranks
  std::uint64_t written_chunks_ = 0;
  double receive_s_ = 0, write_s_ = 0;  ///< rank 0's coordinating thread: receiving, writing
};

}  // namespace theo::mpi
