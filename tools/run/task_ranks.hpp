#pragma once
/// The processes a run does its independent tasks on: a sweep's chunks of cases (written in index
/// order), `theo optimize`'s seed-sweep blocks and local optimizations (one per seed). Under an MPI
/// launcher with more than one rank the MPI layer provides them (tools/mpi/mpi_task_ranks.hpp):
/// rank 0 hands the tasks out one at a time to whichever rank is free, itself included, and
/// collects the outputs. Otherwise LocalTasks runs them in this process, in parallel with oneTBB. A
/// task may hand out pieces of itself (a run's finite-difference flights, `share`): under MPI ranks
/// without a task of their own do them. A task's and a piece's output depend on their input alone,
/// so the outputs are the same bytes for any rank and thread count.
#include <oneapi/tbb/parallel_for.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace theo::run {

using TaskBytes = std::vector<std::uint8_t>;
/// One task: its index and input (made by rank 0) give its output. `stop` raised: end early
/// with what is done (the output says how far it got).
using TaskWork = std::function<TaskBytes(std::size_t index, const TaskBytes& input, const std::atomic<bool>* stop)>;
/// One piece of a task (`share`): its input gives its output.
using PieceWork = std::function<TaskBytes(const TaskBytes& input)>;
/// Receives a task's output on rank 0, and the rank that did it.
using TaskDone = std::function<void(std::size_t index, TaskBytes output, int rank)>;

/// The order in which `done` receives the outputs of a lead.
enum class Completion {
  any_order,    ///< as the tasks finish
  index_order,  ///< by task index (a sweep's chunks, written in order): an output waits for those before it
};

/// What rank 0 knows of one rank of the run.
struct RankInfo {
  std::string host;
  int threads = 0;
  bool failed = false;  ///< it reported an error; the others did its tasks
};

/// Default of `theo optimize --spread-min-ms` [s]: under MPI a gradient's flights are spread over
/// other ranks only if the part given away would take this long. A spread costs a round trip
/// through rank 0 before the owner may go past its sure share (~0.3 ms on an idle 2-core machine,
/// more with wake-ups under load, bench/README.md); config A's gradients (6 flights of ~0.13 ms)
/// lost 25-53 % when spread there, so only batches two orders of magnitude longer are.
inline constexpr double kDefaultMinSpread_s = 0.010;

class TaskRanks {
 public:
  virtual ~TaskRanks() = default;
  virtual int size() const = 0;
  virtual int rank() const = 0;
  /// Rank 0: runs task i on inputs[i] for every i (`phase` names them in the summary, e.g.
  /// "runs"). Calls `done(i, output, rank)` once for each task that ran, serially, in `order`;
  /// once `stop` is raised no task starts, tasks running end early (their output is the partial
  /// one), and a task that never started gets no call (with index_order: nor any after it).
  /// `pieces` does the pieces the tasks `share` (empty: they share none).
  virtual void lead(const std::string& phase, const std::vector<TaskBytes>& inputs, const TaskWork& work,
                    const PieceWork& pieces, const std::atomic<bool>* stop, const TaskDone& done,
                    Completion order = Completion::any_order) = 0;
  /// Every other rank, once for each lead of rank 0 and in the same order (with the same
  /// `pieces`): runs the tasks and pieces rank 0 hands out until it says stop. Returns 0 (go on),
  /// 130 (interrupted: end) or 2 (rank 0 failed and reports why: end).
  virtual int follow(const TaskWork& work, const PieceWork& pieces, const std::atomic<bool>* stop) = 0;
  /// From inside a TaskWork (its thread): the outputs of `pieces` (the lead's PieceWork on each),
  /// in their order, wherever they were done. Pieces always run whole (they are short: a few
  /// flights), also once `stop` is raised. Under MPI the batch is spread over other ranks only
  /// when the part it would give away is expected to take at least `min_spread_s` [s] (from the
  /// time of this rank's last pieces; 0: always): a spread costs a round trip through rank 0.
  virtual std::vector<TaskBytes> share(const std::vector<TaskBytes>& pieces, double min_spread_s) = 0;
  /// Rank 0, after the last lead: one line per rank (host, threads, tasks of each phase).
  virtual void print_summary(std::ostream& out) const = 0;
  /// Rank 0: the same as a root attribute text, one line per rank ("" for one process).
  virtual std::string hosts() const = 0;
  /// Rank 0, after a lead: each rank's host and threads.
  virtual std::vector<RankInfo> rank_info() const = 0;
};

/// This process alone: the tasks in parallel on the current oneTBB arena.
class LocalTasks final : public TaskRanks {
 public:
  int size() const override { return 1; }
  int rank() const override { return 0; }
  void lead(const std::string& phase, const std::vector<TaskBytes>& inputs, const TaskWork& work,
            const PieceWork& pieces, const std::atomic<bool>* stop, const TaskDone& done,
            Completion order = Completion::any_order) override;
  int follow(const TaskWork&, const PieceWork&, const std::atomic<bool>*) override { return 0; }
  /// The pieces in parallel on the current oneTBB arena.
  std::vector<TaskBytes> share(const std::vector<TaskBytes>& pieces, double min_spread_s) override;
  void print_summary(std::ostream&) const override {}
  std::string hosts() const override { return {}; }
  std::vector<RankInfo> rank_info() const override { return {}; }

 private:
  PieceWork pieces_;  ///< the current lead's
};

/// Does pieces [begin, end) of `pieces` into out[begin, end), in parallel on the current oneTBB arena.
inline void do_pieces(const PieceWork& work, const std::vector<TaskBytes>& pieces, std::size_t begin, std::size_t end,
                      std::vector<TaskBytes>& out) {
  oneapi::tbb::parallel_for(begin, end, [&](std::size_t i) { out[i] = work(pieces[i]); });
}

}  // namespace theo::run
