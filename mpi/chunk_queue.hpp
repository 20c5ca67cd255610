#pragma once
/// Rank 0's book of a distributed sweep's chunks: which are still to hand out (in index order,
/// after any handed back by an interrupted or failed rank), how many are out, and the flown chunks
/// waiting to be written in order. Shared by rank 0's coordinating thread (MPI, the writer) and
/// its flying thread; every member is thread-safe.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "io/sweep_chunk.hpp"

namespace theo::mpi {

class ChunkQueue {
 public:
  /// Chunks [first, end) are to be flown.
  ChunkQueue(std::uint64_t first, std::uint64_t end) : next_(first), end_(end) {}

  /// The next chunk to fly, if one is free now.
  std::optional<std::uint64_t> try_take();
  /// The next chunk to fly, waiting while handed-out chunks may still come back; empty once
  /// finished().
  std::optional<std::uint64_t> take_waiting();
  /// A handed-out chunk is flown: it waits in order for the writer.
  void complete(EncodedChunk chunk);
  /// A handed-out chunk was not completed: it goes out again before any new one (unless halted).
  void give_back(std::uint64_t index);
  /// No chunk is handed out any more (interrupt, error); chunks still out may complete.
  void halt();
  /// Raised by halt(): the stop flag for chunks flown on rank 0.
  const std::atomic<bool>* halted_flag() const { return &halted_; }
  /// Nothing more will be handed out: halted, or every chunk handed out and back.
  bool finished() const;
  /// The flown chunk `index`, if it has arrived (removed from the queue).
  std::optional<EncodedChunk> pop_ready(std::uint64_t index);

 private:
  bool finished_locked() const;
  std::optional<std::uint64_t> take_locked();
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::uint64_t next_, end_;
  std::set<std::uint64_t> returned_;  ///< handed back: out again first, lowest first
  std::uint64_t out_ = 0;
  std::atomic<bool> halted_{false};
  std::map<std::uint64_t, EncodedChunk> ready_;
};

}  // namespace theo::mpi
