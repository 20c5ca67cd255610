#pragma once
/// Rank 0's book of the tasks of a distributed run (sweep chunks, optimizer tasks): which are
/// still to hand out (in index order, after any handed back by an interrupted or failed rank), how
/// many are out, and the finished items waiting to be collected. Shared by rank 0's coordinating
/// thread (MPI, the writer) and its working thread; every member is thread-safe.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>


namespace theo::mpi {

/// `Item`: a finished work item, with its index in `Item::index` (std::uint64_t).
template <class Item>
class WorkQueue {
 public:
  /// Items [first, end) are to be done.
  WorkQueue(std::uint64_t first, std::uint64_t end) : next_(first), end_(end) {}

  /// The next item to do, if one is free now.
  std::optional<std::uint64_t> try_take() {
    const std::lock_guard lock(mutex_);
    return take_locked();
  }
  /// The next item to do, waiting while handed-out items may still come back; empty once
  /// finished().
  std::optional<std::uint64_t> take_waiting() {
    std::unique_lock lock(mutex_);
    for (;;) {
      if (auto index = take_locked()) return index;
      if (finished_locked()) return std::nullopt;
      changed_.wait(lock);
    }
  }
  /// A handed-out item is done: it waits to be collected.
  void complete(Item item) {
    {
      const std::lock_guard lock(mutex_);
      --out_;
      const std::uint64_t index = item.index;
      ready_.emplace(index, std::move(item));
    }
    changed_.notify_all();
  }
  /// A handed-out item was not done: it goes out again before any new one (unless halted).
  void give_back(std::uint64_t index) {
    {
      const std::lock_guard lock(mutex_);
      --out_;
      returned_.insert(index);
    }
    changed_.notify_all();
  }
  /// Nothing is handed out any more (interrupt, error); items still out may complete.
  void halt() {
    {
      const std::lock_guard lock(mutex_);
      halted_ = true;
    }
    changed_.notify_all();
  }
  /// Raised by halt(): the stop flag for items worked on rank 0.
  const std::atomic<bool>* halted_flag() const { return &halted_; }
  /// Nothing more will be handed out: halted, or every item handed out and back.
  bool finished() const {
    const std::lock_guard lock(mutex_);
    return finished_locked();
  }
  /// The finished item `index`, if it has arrived (removed from the queue).
  std::optional<Item> pop_ready(std::uint64_t index) {
    const std::lock_guard lock(mutex_);
    const auto it = ready_.find(index);
    if (it == ready_.end()) return std::nullopt;
    Item item = std::move(it->second);
    ready_.erase(it);
    return item;
  }
  /// The finished item of lowest index, if any (removed from the queue).
  std::optional<Item> pop_any() {
    const std::lock_guard lock(mutex_);
    if (ready_.empty()) return std::nullopt;
    Item item = std::move(ready_.begin()->second);
    ready_.erase(ready_.begin());
    return item;
  }

 private:
  bool finished_locked() const { return halted_ || (next_ == end_ && returned_.empty() && out_ == 0); }
  std::optional<std::uint64_t> take_locked() {
    if (halted_) return std::nullopt;
    std::uint64_t index;
    if (!returned_.empty()) {
      index = *returned_.begin();
      returned_.erase(returned_.begin());
    } else if (next_ < end_) {
      index = next_++;
    } else {
      return std::nullopt;
    }
    ++out_;
    return index;
  }
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::uint64_t next_, end_;
  std::set<std::uint64_t> returned_;  ///< handed back: out again first, lowest first
  std::uint64_t out_ = 0;
  std::atomic<bool> halted_{false};
  std::map<std::uint64_t, Item> ready_;
};

}  // namespace theo::mpi
