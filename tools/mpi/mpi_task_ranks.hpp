#pragma once
/// Independent tasks over MPI ranks (tools/run/task_ranks.hpp): `theo optimize`'s seed-sweep
/// blocks and local optimizations. Rank 0 hands the tasks out one at a time to whichever rank is
/// free and collects their outputs; a thread of rank 0 does tasks too. Each rank does its task
/// with its own oneTBB threads.
///
/// Pieces (a run's finite-difference flights, TaskRanks::share): rank 0 coordinates them too. The
/// owner of a task sends its batch to rank 0, which splits it into contiguous parts: the first
/// stays with the owner, each other part goes to a rank without a task (a follower waiting for
/// one; rank 0's own main thread when rank 0's worker has none), which does it with its threads
/// and sends the outputs to rank 0, which passes them on to the owner. The owner puts the outputs
/// in piece order, so where a piece was done does not matter. With no rank free the owner does its
/// batch alone, after a round trip to rank 0 during which it starts on the m / ranks pieces that
/// are surely its own (costs: bench/README.md). A batch whose part given away would take less
/// than the caller's min_spread_s is not posted at all: the owner does it alone at once and only
/// tells rank 0 the count (kKept). Pieces always run whole; a helper that fails has its part
/// redone by rank 0.
///
/// Messages on MPI_COMM_WORLD (tags of tools/mpi/messages.hpp):
///
///   follower -> rank 0   kRequest  "host\nthreads"      first message of each phase (lead/follow)
///                        kResult   index, output        task done; also asks for the next one
///                        kPartial  index, output        done early because this rank was
///                                                       interrupted: this rank ends
///                        kAbandon  index (uint64)       interrupted before starting: this rank ends
///                        kFailed   error text           this rank cannot go on (it ends)
///                        kShare    pieces               owner: split this batch of my task
///                        kPieceDone first, outputs      helper: the part I was given, done
///                        kKept     count (uint64)       owner: pieces I did alone, unposted
///   rank 0 -> follower   kTask     index, input         do this task
///                        kAssign   kStop / kInterrupted / kCancel: the phase is over
///                        kHalt     (empty)              rank 0 was interrupted: end the task early
///                        kSplit    own (uint64)         owner: do the first `own` pieces yourself
///                        kPiece    first, pieces        helper (waiting for a task): do these
///                        kPieceDone first, outputs      owner: a part done by another rank
///
/// (pieces/outputs: first index, count, each size (uint64), then the bytes.)
///
/// Interrupts: when rank 0 sees SIGINT/SIGTERM, no task starts, running tasks are told to end
/// early (kHalt) and their partial outputs are kept, every rank exits 130. A rank interrupted on
/// its own (rank 0 is not) ends; its task goes to another rank and is done whole, its partial
/// output kept only in case no rank completes it. A rank that fails is reported by rank 0, its
/// task goes to another rank, and later phases go on without it.
#include <string>
#include <vector>

#include "tools/mpi/mpi_session.hpp"
#include "tools/mpi/piece_box.hpp"
#include "tools/run/task_ranks.hpp"

namespace theo::mpi {

class MpiTaskRanks final : public run::TaskRanks {
 public:
  explicit MpiTaskRanks(const Session& session) : session_(session), ranks_(std::size_t(session.size())) {}
  int size() const override { return session_.size(); }
  int rank() const override { return session_.rank(); }
  void lead(const std::string& phase, const std::vector<run::TaskBytes>& inputs, const run::TaskWork& work,
            const run::PieceWork& pieces, const std::atomic<bool>* stop, const run::TaskDone& done,
            run::Completion order = run::Completion::any_order) override;
  int follow(const run::TaskWork& work, const run::PieceWork& pieces, const std::atomic<bool>* stop) override;
  std::vector<run::TaskBytes> share(const std::vector<run::TaskBytes>& pieces, double min_spread_s) override;
  void print_summary(std::ostream& out) const override;
  std::string hosts() const override;
  std::vector<run::RankInfo> rank_info() const override;

  /// The command failed on this rank with `message`: makes sure no rank waits for it forever.
  /// Rank 0 between phases cancels every rank still alive (each sends one message first); another
  /// rank tells rank 0, which reports it and goes on without it. Returns whether this process
  /// should print the message (rank 0 only: one report per failure).
  bool settle_failure(const std::string& message);

 private:
  /// before: no phase running on this rank (before the first, between two); leading/following:
  /// in a phase; settled: this rank ended its part (failure handled, or the run is over).
  enum class State { before, leading, following, settled };
  struct RankRecord {
    std::string host;
    int threads = 0;
    std::vector<std::size_t> tasks;  ///< tasks done in each phase
    std::size_t pieces = 0;          ///< pieces done (gradient flights), its own tasks' and others'
    bool failed = false;             ///< reported an error
    bool gone = false;               ///< ended its process (failed or interrupted): no later phase
  };
  class Phase;  ///< one lead: rank 0's coordinating loop (mpi_task_ranks.cpp)
  const Session& session_;
  State state_ = State::before;
  std::vector<std::string> phases_;
  std::vector<RankRecord> ranks_;
  run::PieceWork pieces_;  ///< the current phase's
  PieceBox box_;           ///< this rank's batch out (its working thread's share)
  /// Wall time per piece of this rank's last pieces [s] (< 0: none yet); its working thread's.
  double piece_seconds_ = -1.0;
};

}  // namespace theo::mpi
