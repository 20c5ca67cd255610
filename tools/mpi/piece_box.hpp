#pragma once
/// One batch of a task's pieces (TaskRanks::share, tools/run/task_ranks.hpp: a gradient's
/// finite-difference flights) on its way between the two threads of the rank that owns the task:
/// the working thread posts it, does its own part and collects the rest; the MPI thread (the only
/// one that calls MPI) sends it to rank 0's coordinator, receives the split (how many of the first
/// pieces stay here) and the outputs of the pieces other ranks did. One batch at a time: a rank
/// works on one task at a time. Every member is thread-safe.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace theo::mpi {

class PieceBox {
 public:
  using Bytes = std::vector<std::uint8_t>;

  /// Working thread: hands `pieces` to the MPI thread (and goes on: it may start on the pieces
  /// that are surely its own while the split is on its way).
  void post(std::vector<Bytes> pieces) {
    {
      const std::lock_guard lock(mutex_);
      if (failed_) throw std::runtime_error(kFailedText);
      if (stage_ != Stage::none) throw std::logic_error("PieceBox: a batch is already out");
      outputs_.assign(pieces.size(), Bytes());
      posted_ = std::move(pieces);
      delivered_ = 0;
      stage_ = Stage::posted;
    }
    changed_.notify_all();
  }
  /// Working thread, after post: waits for the split; returns how many of the first pieces this
  /// rank does itself (at least one).
  std::size_t own() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return own_.has_value() || failed_; });
    if (failed_) throw std::runtime_error(kFailedText);
    return *own_;
  }
  /// Working thread, after post: waits for the outputs of every piece past its own and moves them
  /// into out (sized as the batch; out's own part is left as it is).
  void collect(std::vector<Bytes>& out) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return delivered_ == outputs_.size() - *own_ || failed_; });
    if (failed_) throw std::runtime_error(kFailedText);
    for (std::size_t i = *own_; i < outputs_.size(); ++i) out[i] = std::move(outputs_[i]);
    stage_ = Stage::none;
    own_.reset();
  }
  /// Working thread: it did `count` pieces of a batch alone, without posting it (too short to be
  /// worth a round trip): counted in this rank's gradient flights by the MPI thread.
  void keep(std::size_t count) {
    const std::lock_guard lock(mutex_);
    kept_ += count;
  }
  /// MPI thread: the pieces kept since the last call.
  std::size_t take_kept() {
    const std::lock_guard lock(mutex_);
    return std::exchange(kept_, 0);
  }
  /// MPI thread: the batch just posted, once.
  std::optional<std::vector<Bytes>> take_posted() {
    const std::lock_guard lock(mutex_);
    if (stage_ != Stage::posted) return std::nullopt;
    stage_ = Stage::out;
    return std::move(posted_);
  }
  /// MPI thread: rank 0's split: the first `own` pieces are this rank's.
  void split(std::size_t own) {
    {
      const std::lock_guard lock(mutex_);
      if (stage_ != Stage::out || own < 1 || own > outputs_.size()) throw std::runtime_error("unexpected split of a batch");
      own_ = own;
    }
    changed_.notify_all();
  }
  /// MPI thread: the outputs of pieces first, first + 1, ... done elsewhere.
  void deliver(std::size_t first, std::vector<Bytes> outputs) {
    {
      const std::lock_guard lock(mutex_);
      if (stage_ != Stage::out || first + outputs.size() > outputs_.size()) {
        throw std::runtime_error("outputs of pieces of no batch out");
      }
      for (std::size_t i = 0; i < outputs.size(); ++i) outputs_[first + i] = std::move(outputs[i]);
      delivered_ += outputs.size();
    }
    changed_.notify_all();
  }
  /// MPI thread: this rank's MPI side failed; the working thread's post and collect throw from now
  /// on (its task fails instead of waiting for outputs that will not come).
  void fail() {
    {
      const std::lock_guard lock(mutex_);
      failed_ = true;
    }
    changed_.notify_all();
  }
  /// A batch is posted and not yet collected: its outputs are awaited (poll MPI often).
  bool open() const {
    const std::lock_guard lock(mutex_);
    return stage_ != Stage::none;
  }
  /// MPI thread: sleeps up to `d`, woken at once when a batch is posted.
  void wait_for_post(std::chrono::microseconds d) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, d, [&] { return stage_ == Stage::posted; });
  }

 private:
  /// none: no batch; posted: waiting for the MPI thread; out: sent to rank 0 (split and outputs awaited).
  enum class Stage { none, posted, out };
  static constexpr const char* kFailedText = "the batch of pieces was lost: this rank's MPI side failed";
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  Stage stage_ = Stage::none;
  std::vector<Bytes> posted_, outputs_;
  std::optional<std::size_t> own_;
  std::size_t kept_ = 0;
  std::size_t delivered_ = 0;
  bool failed_ = false;
};

}  // namespace theo::mpi
