#include "tools/mpi/mpi_task_ranks.hpp"

#include <oneapi/tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "tools/mpi/work_queue.hpp"
#include "tools/mpi/messages.hpp"

namespace theo::mpi {

namespace {

/// Sleep of a waiting loop with nothing to do: short against a task (a seed-sweep block or a run
/// takes 10 ms to minutes), long enough that waiting takes no core from the working threads.
constexpr std::chrono::microseconds kIdleSleep{200};
/// First and longest sleep of the same loops after a message in a phase with pieces: a gradient's
/// part takes ~0.1-1 ms (a flight 0.2-0.5 ms), so a 200 us poll would cost more than spreading
/// it gains.
constexpr std::chrono::microseconds kPieceSleep{10}, kPieceSleepMax{50};

/// The sleeps of a waiting loop: in a phase with pieces from kPieceSleep after the last message,
/// doubling up to kPieceSleepMax, so the answer to a message is quick while a longer wait costs
/// fewer wake-ups (each costs ~5-25 us of system time on a loaded machine); else kIdleSleep.
class PollSleep {
 public:
  explicit PollSleep(bool pieces) : pieces_(pieces) {}
  void reset() { next_ = kPieceSleep; }
  std::chrono::microseconds next() {
    if (!pieces_) return kIdleSleep;
    const auto d = next_;
    next_ = std::min(2 * next_, kPieceSleepMax);
    return d;
  }

 private:
  bool pieces_;
  std::chrono::microseconds next_ = kPieceSleep;
};

/// A task's output as rank 0 collects it.
struct TaskOutput {
  std::uint64_t index = 0;
  run::TaskBytes bytes;
  int rank = 0;  ///< the rank that did it
};

run::TaskBytes indexed(std::uint64_t index, const run::TaskBytes& bytes) {
  run::TaskBytes m(sizeof index + bytes.size());
  std::memcpy(m.data(), &index, sizeof index);
  std::copy(bytes.begin(), bytes.end(), m.begin() + sizeof index);
  return m;
}

TaskOutput unindexed(const std::vector<std::uint8_t>& m) {
  TaskOutput t;
  if (m.size() < sizeof t.index) throw std::runtime_error("task message truncated");
  std::memcpy(&t.index, m.data(), sizeof t.index);
  t.bytes.assign(m.begin() + sizeof t.index, m.end());
  return t;
}

/// Pieces [begin, end) of `pieces` (or their outputs) as one message: first, count, sizes, bytes.
run::TaskBytes pack_pieces(std::uint64_t first, const std::vector<run::TaskBytes>& pieces, std::size_t begin,
                           std::size_t end) {
  std::vector<std::uint64_t> head{first, end - begin};
  for (std::size_t i = begin; i < end; ++i) head.push_back(pieces[i].size());
  run::TaskBytes m(head.size() * sizeof(std::uint64_t));
  std::memcpy(m.data(), head.data(), m.size());
  for (std::size_t i = begin; i < end; ++i) m.insert(m.end(), pieces[i].begin(), pieces[i].end());
  return m;
}

struct Pieces {
  std::uint64_t first = 0;
  std::vector<run::TaskBytes> items;
};

Pieces unpack_pieces(const std::vector<std::uint8_t>& m) {
  const auto word = [&](std::size_t k) {
    std::uint64_t v = 0;
    if ((k + 1) * sizeof v > m.size()) throw std::runtime_error("piece message truncated");
    std::memcpy(&v, m.data() + k * sizeof v, sizeof v);
    return v;
  };
  Pieces p{word(0), {}};
  const std::uint64_t count = word(1);
  std::size_t at = (2 + count) * sizeof(std::uint64_t);
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint64_t size = word(2 + i);
    if (at + size > m.size()) throw std::runtime_error("piece message truncated");
    p.items.emplace_back(m.begin() + long(at), m.begin() + long(at + size));
    at += size;
  }
  return p;
}

std::uint64_t unpack_count(const std::vector<std::uint8_t>& m) {
  std::uint64_t v = 0;
  if (m.size() != sizeof v) throw std::runtime_error("split message malformed");
  std::memcpy(&v, m.data(), sizeof v);
  return v;
}

int this_rank_threads() {
  return static_cast<int>(
      oneapi::tbb::global_control::active_value(oneapi::tbb::global_control::max_allowed_parallelism));
}

/// idle: waiting for a task (none free now); helping: idle, doing a part of another rank's batch.
enum class Follower { starting, working, idle, helping, ended };

/// A helper's part of a batch: whose, where it starts, and its pieces (redone by rank 0 if the
/// helper fails).
struct Part {
  int owner = 0;
  std::uint64_t first = 0;
  std::vector<run::TaskBytes> pieces;
};

}  // namespace

/// One phase led by rank 0: the tasks' queue, where each other rank stands, rank 0's working thread,
/// and the steps of the coordinating loop. Only this (the main) thread calls MPI.
class MpiTaskRanks::Phase {
 public:
  Phase(MpiTaskRanks& ranks, std::size_t phase, const std::vector<run::TaskBytes>& inputs, const run::TaskWork& work,
        const std::atomic<bool>* stop, const run::TaskDone& done, run::Completion order)
      : r_(ranks), phase_(phase), inputs_(inputs), work_(work), stop_(stop), done_(done), order_(order),
        queue_(0, inputs.size()), followers_(ranks.ranks_.size(), Follower::starting), working_(followers_.size(), 0),
        parts_(followers_.size()), partial_(inputs.size()), partial_kept_(inputs.size(), false),
        delivered_(inputs.size(), false) {
    followers_[0] = Follower::ended;
    for (std::size_t k = 1; k < followers_.size(); ++k) {
      if (r_.ranks_[k].gone) followers_[k] = Follower::ended;  // ended in an earlier phase
    }
  }

  /// The coordinating loop until every rank's part of the phase has ended, then the outputs left.
  /// Rethrows the first failure on rank 0 (every other rank cancelled by then).
  void run() {
    std::thread worker([this] { work_here(); });
    PollSleep poll{static_cast<bool>(r_.pieces_)};
    for (;;) {
      bool busy = false;
      try {
        busy = step();
      } catch (...) {
        if (!error_) error_ = std::current_exception();
        queue_.halt();
        r_.box_.fail();  // rank 0's worker must not wait for a split or outputs
      }
      const bool all_ended =
          std::all_of(followers_.begin(), followers_.end(), [](Follower f) { return f == Follower::ended; });
      if (all_ended && worker_done_) break;
      if (busy) {
        poll.reset();
      } else {
        r_.box_.wait_for_post(poll.next());
      }
    }
    worker.join();
    r_.ranks_[0].pieces += r_.box_.take_kept();
    if (error_) std::rethrow_exception(error_);
    deliver_rest();
  }

 private:
  /// Rank 0 works too, on its own thread (no MPI calls there), with this rank's oneTBB threads.
  void work_here() {
    try {
      while (const auto index = queue_.take_waiting()) {
        worker_busy_ = true;
        run::TaskBytes out = work_(*index, inputs_[*index], queue_.halted_flag());
        worker_busy_ = false;
        ++r_.ranks_[0].tasks[phase_];
        queue_.complete({*index, std::move(out), 0});
      }
    } catch (...) {
      worker_error_ = std::current_exception();
      queue_.halt();
    }
    worker_done_ = true;
  }

  /// One pass of the loop: rank 0's own batch, a stop, every other rank's messages, idle ranks,
  /// finished outputs. Whether anything happened.
  bool step() {
    bool busy = false;
    r_.ranks_[0].pieces += r_.box_.take_kept();  // its worker's batches done alone
    if (auto batch = r_.box_.take_posted()) {    // rank 0's worker shares a batch
      busy = true;
      split(0, std::move(*batch));
    }
    if (stop_ && stop_->load() && !halted_) {
      halted_ = true;
      queue_.halt();
      for (std::size_t k = 1; k < followers_.size(); ++k) {
        if (followers_[k] == Follower::working) send_bytes(int(k), kHalt, nullptr, 0);
      }
    }
    if (worker_done_ && worker_error_ && !error_) error_ = worker_error_;
    for (int source = 1; source < r_.size(); ++source) {
      // A rank whose phase has ended may already be sending its request of the next phase: not
      // this phase's to read.
      Message m;
      if (followers_[std::size_t(source)] == Follower::ended || !try_receive(m, source)) continue;
      busy = true;
      receive(m);
    }
    for (int k = 1; k < r_.size(); ++k) {
      if (followers_[std::size_t(k)] == Follower::idle) answer(k);
    }
    while (!error_) {
      auto out = next_ready();
      if (!out) break;
      deliver(std::move(*out));
      busy = true;
    }
    return busy;
  }

  /// What one message from another rank means for the phase.
  void receive(Message& m) {
    const auto k = static_cast<std::size_t>(m.source);
    RankRecord& rec = r_.ranks_[k];
    const bool was_working = followers_[k] == Follower::working;
    if (m.tag == kKept && was_working) {
      rec.pieces += unpack_count(m.bytes);
    } else if (m.tag == kShare && was_working) {
      split(m.source, unpack_pieces(m.bytes).items);
    } else if (m.tag == kPieceDone && followers_[k] == Follower::helping) {
      Pieces done_part = unpack_pieces(m.bytes);
      rec.pieces += done_part.items.size();
      send_part_outputs(parts_[k].owner, done_part.first, std::move(done_part.items));
      parts_[k] = Part{};
      followers_[k] = Follower::idle;
    } else if (m.tag == kRequest) {
      std::istringstream is(m.text());
      std::getline(is, rec.host);
      is >> rec.threads;
      answer(m.source);
    } else if (m.tag == kResult || m.tag == kPartial) {
      TaskOutput out = unindexed(m.bytes);
      out.rank = m.source;
      if (!was_working || out.index != working_[k]) {
        throw std::runtime_error("rank " + std::to_string(k) + " sent task " + std::to_string(out.index) +
                                 " it was not given");
      }
      if (m.tag == kResult || halted_) {
        ++rec.tasks[phase_];
        queue_.complete(std::move(out));
      } else {  // interrupted on its own: another rank does the task whole
        const std::uint64_t index = out.index;
        partial_[index] = std::move(out);
        partial_kept_[index] = true;
        queue_.give_back(index);
      }
      if (m.tag == kResult) {
        answer(m.source);
      } else {
        end_phase(m.source, true);
      }
    } else if (m.tag == kAbandon || m.tag == kFailed) {
      if (was_working) queue_.give_back(working_[k]);
      if (followers_[k] == Follower::helping) do_part_here(parts_[k].owner, parts_[k].first, parts_[k].pieces);
      if (m.tag == kFailed) {
        rec.failed = rec.gone = true;
        std::cerr << "theo: rank " << k << (rec.host.empty() ? "" : " (" + rec.host + ")") << ": " << m.text()
                  << "; the other ranks do its tasks\n";
      }
      end_phase(m.source, m.tag == kAbandon || halted_);
    } else {
      throw std::runtime_error("unexpected message (tag " + std::to_string(m.tag) + ") from rank " + std::to_string(k));
    }
  }

  /// Ends rank k's part in this phase; unless told kStop it ends its process (no later phase).
  void end_phase(int k, bool interrupted) {
    const std::int64_t value = error_ ? kCancel : interrupted ? kInterrupted : kStop;
    send_assign(k, value);
    followers_[std::size_t(k)] = Follower::ended;
    if (value != kStop) r_.ranks_[std::size_t(k)].gone = true;
  }

  /// Gives rank k its next task, or parks it while tasks still out may come back, or ends it.
  void answer(int k) {
    const auto i = static_cast<std::size_t>(k);
    const std::optional<std::uint64_t> index = error_ ? std::nullopt : queue_.try_take();
    if (index) {
      const run::TaskBytes m = indexed(*index, inputs_[*index]);
      send_bytes(k, kTask, m.data(), m.size());
      followers_[i] = Follower::working;
      working_[i] = *index;
    } else if (error_ || queue_.finished()) {
      end_phase(k, halted_);
    } else {
      followers_[i] = Follower::idle;
    }
  }

  /// The outputs of a part done elsewhere, to its owner (rank 0's worker through the box).
  void send_part_outputs(int owner, std::uint64_t first, std::vector<run::TaskBytes> outputs) {
    if (owner == 0) {
      r_.box_.deliver(first, std::move(outputs));
    } else {
      const run::TaskBytes m = pack_pieces(first, outputs, 0, outputs.size());
      send_bytes(owner, kPieceDone, m.data(), m.size());
    }
  }

  /// A part done on this (the MPI) thread for `owner`. Should a piece throw, the owner gets empty
  /// outputs (its task fails on them and is reported) rather than waiting forever.
  void do_part_here(int owner, std::uint64_t first, const std::vector<run::TaskBytes>& part) {
    std::vector<run::TaskBytes> out(part.size());
    try {
      run::do_pieces(r_.pieces_, part, 0, part.size(), out);
      r_.ranks_[0].pieces += part.size();
    } catch (...) {
      if (!error_) error_ = std::current_exception();
      queue_.halt();
      out.assign(part.size(), {});
    }
    send_part_outputs(owner, first, std::move(out));
  }

  /// Splits `owner`'s batch into contiguous parts: the first is the owner's, the others go to the
  /// followers waiting for a task and, last, to rank 0's main thread if rank 0's worker has no task.
  void split(int owner, std::vector<run::TaskBytes> batch) {
    std::vector<int> helpers;
    if (!error_ && !halted_) {
      for (int k = 1; k < r_.size(); ++k) {
        if (followers_[std::size_t(k)] == Follower::idle) helpers.push_back(k);
      }
      if (owner != 0 && !worker_busy_) helpers.push_back(0);
    }
    const std::size_t m = batch.size(), count = std::max<std::size_t>(1, std::min(m, helpers.size() + 1));
    const auto bound = [&](std::size_t j) { return m * j / count; };
    r_.ranks_[std::size_t(owner)].pieces += bound(1);
    if (owner == 0) {
      r_.box_.split(bound(1));
    } else {
      const std::uint64_t own = bound(1);
      send_bytes(owner, kSplit, &own, sizeof own);
    }
    for (std::size_t j = 1; j < count; ++j) {
      const int helper = helpers[j - 1];
      Part part{owner, bound(j), {batch.begin() + long(bound(j)), batch.begin() + long(bound(j + 1))}};
      if (helper == 0) {  // the last part: the followers' parts are out first
        do_part_here(owner, part.first, part.pieces);
        continue;
      }
      const run::TaskBytes msg = pack_pieces(part.first, part.pieces, 0, part.pieces.size());
      send_bytes(helper, kPiece, msg.data(), msg.size());
      followers_[std::size_t(helper)] = Follower::helping;
      parts_[std::size_t(helper)] = std::move(part);
    }
  }

  /// The next finished output done() may have (index_order: only the next index's).
  std::optional<TaskOutput> next_ready() {
    if (order_ == run::Completion::any_order) return queue_.pop_any();
    auto out = queue_.pop_ready(next_delivery_);
    if (out) ++next_delivery_;
    return out;
  }

  void deliver(TaskOutput out) {
    delivered_[out.index] = true;
    done_(out.index, std::move(out.bytes), out.rank);
  }

  /// What is left after the loop, and a task only an interrupted rank worked on (the run stopped
  /// before another rank completed it); in index order up to the first task that has neither.
  void deliver_rest() {
    const std::size_t n = inputs_.size();
    for (;;) {
      auto out = next_ready();
      if (!out && order_ == run::Completion::index_order && next_delivery_ < n && partial_kept_[next_delivery_]) {
        out = std::move(partial_[next_delivery_]);
        partial_kept_[next_delivery_++] = false;
      }
      if (!out) break;
      deliver(std::move(*out));
    }
    for (std::size_t i = 0; i < n && order_ == run::Completion::any_order; ++i) {
      if (!delivered_[i] && partial_kept_[i]) deliver(std::move(partial_[i]));
    }
  }

  MpiTaskRanks& r_;
  const std::size_t phase_;
  const std::vector<run::TaskBytes>& inputs_;
  const run::TaskWork& work_;
  const std::atomic<bool>* stop_;
  const run::TaskDone& done_;
  const run::Completion order_;
  WorkQueue<TaskOutput> queue_;
  std::vector<Follower> followers_;
  std::vector<std::uint64_t> working_;  ///< the task each working follower has
  std::vector<Part> parts_;             ///< parts_[k]: what helping rank k does
  std::vector<TaskOutput> partial_;     ///< outputs of ranks interrupted on their own
  std::vector<bool> partial_kept_, delivered_;
  std::size_t next_delivery_ = 0;       ///< index_order: the task whose output done() gets next
  std::exception_ptr error_;            ///< the first failure on rank 0: every other rank is then cancelled
  std::exception_ptr worker_error_;
  std::atomic<bool> worker_done_{false}, worker_busy_{false};
  bool halted_ = false;
};

void MpiTaskRanks::lead(const std::string& phase, const std::vector<run::TaskBytes>& inputs,
                        const run::TaskWork& work, const run::PieceWork& pieces, const std::atomic<bool>* stop,
                        const run::TaskDone& done, run::Completion order) {
  state_ = State::leading;
  pieces_ = pieces;
  phases_.push_back(phase);
  for (RankRecord& r : ranks_) r.tasks.push_back(0);
  ranks_[0].host = session_.host();
  ranks_[0].threads = this_rank_threads();
  try {
    Phase(*this, phases_.size() - 1, inputs, work, stop, done, order).run();
  } catch (...) {
    state_ = State::settled;
    throw;
  }
  state_ = State::before;
}

int MpiTaskRanks::follow(const run::TaskWork& work, const run::PieceWork& pieces, const std::atomic<bool>* stop) {
  state_ = State::following;
  pieces_ = pieces;
  PollSleep poll{static_cast<bool>(pieces_)};  // a helper answers fast
  try {
    send_text(0, kRequest, session_.host() + "\n" + std::to_string(this_rank_threads()));
    std::atomic<bool> halted{false};  // this task's stop: raised by this rank's signal or rank 0's kHalt
    // Tells rank 0 how many pieces this rank's task did alone since the last time (its count).
    const auto send_kept = [&] {
      if (const std::uint64_t kept = box_.take_kept()) send_bytes(0, kKept, &kept, sizeof kept);
    };
    // Everything from rank 0 but a task or the phase's end: halt, a part of another rank's batch to
    // do (waiting for a task), the split and the outputs of this rank's own batch (working).
    const auto watch = [&](const Message& m) {
      if (m.tag == kHalt) {
        halted = true;
      } else if (m.tag == kPiece) {
        const Pieces part = unpack_pieces(m.bytes);
        std::vector<run::TaskBytes> out(part.items.size());
        run::do_pieces(pieces_, part.items, 0, part.items.size(), out);
        const run::TaskBytes reply = pack_pieces(part.first, out, 0, out.size());
        send_bytes(0, kPieceDone, reply.data(), reply.size());
      } else if (m.tag == kSplit) {
        box_.split(unpack_count(m.bytes));
      } else if (m.tag == kPieceDone) {
        Pieces done = unpack_pieces(m.bytes);
        box_.deliver(done.first, std::move(done.items));
      } else {
        throw std::runtime_error("unexpected message (tag " + std::to_string(m.tag) + ") from rank 0");
      }
    };
    for (;;) {
      Message m;
      for (;;) {
        if (stop && stop->load()) halted = true;
        if (!try_receive(m)) {
          std::this_thread::sleep_for(poll.next());
        } else if (m.tag == kTask || m.tag == kAssign) {
          break;
        } else {
          watch(m);
          poll.reset();
        }
      }
      if (m.tag == kAssign) {
        std::int64_t value = kCancel;
        if (m.bytes.size() == sizeof value) std::memcpy(&value, m.bytes.data(), sizeof value);
        state_ = value == kStop ? State::before : State::settled;
        return value == kStop ? 0 : value == kInterrupted ? 130 : 2;  // kCancel: rank 0 reports why
      }
      TaskOutput task = unindexed(m.bytes);
      if (halted) {
        send_bytes(0, kAbandon, &task.index, sizeof task.index);
        continue;
      }
      run::TaskBytes out;
      std::exception_ptr error;
      std::atomic<bool> finished{false};
      std::thread worker([&] {
        try {
          out = work(task.index, task.bytes, &halted);
        } catch (...) {
          error = std::current_exception();
        }
        finished = true;
      });
      std::exception_ptr listen_error;  // this thread failed: the worker stops, then the rank reports it
      while (!finished) {  // the main thread keeps listening: rank 0 may say halt; sends the task's batches
        try {
          if (stop && stop->load()) halted = true;
          send_kept();
          if (auto batch = box_.take_posted()) {
            const run::TaskBytes share = pack_pieces(0, *batch, 0, batch->size());
            send_bytes(0, kShare, share.data(), share.size());
            poll.reset();
          }
          if (try_receive(m)) {
            watch(m);
            poll.reset();
          } else if (box_.open()) {
            std::this_thread::sleep_for(poll.next());
          } else {
            box_.wait_for_post(kIdleSleep);
          }
        } catch (...) {
          listen_error = std::current_exception();
          halted = true;
          box_.fail();
          break;
        }
      }
      worker.join();
      if (listen_error) std::rethrow_exception(listen_error);
      if (error) std::rethrow_exception(error);
      send_kept();  // before the result: rank 0 counts it while this rank still works on the task
      const run::TaskBytes reply = indexed(task.index, out);
      send_bytes(0, halted ? kPartial : kResult, reply.data(), reply.size());
    }
  } catch (const std::exception& e) {
    if (state_ == State::following) settle_failure(e.what());
    throw;
  }
}

std::vector<run::TaskBytes> MpiTaskRanks::share(const std::vector<run::TaskBytes>& pieces, double min_spread_s) {
  std::vector<run::TaskBytes> out(pieces.size());
  if (pieces.empty()) return out;
  // Rank 0 keeps at least m / ranks pieces with the owner (its split has at most one part per
  // rank): those are flown while the split is on its way.
  const std::size_t surely_own = std::max<std::size_t>(1, pieces.size() / std::size_t(size()));
  const auto timed = [&](std::size_t begin, std::size_t end) {
    const auto start = std::chrono::steady_clock::now();
    run::do_pieces(pieces_, pieces, begin, end, out);
    if (end > begin) {
      piece_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
                       double(end - begin);
    }
  };
  // Not worth a round trip (or no piece time known yet, which this measures): alone, at once.
  const double given_away_s = piece_seconds_ * double(pieces.size() - surely_own);
  if (min_spread_s > 0 && !(piece_seconds_ >= 0 && given_away_s >= min_spread_s)) {
    timed(0, pieces.size());
    box_.keep(pieces.size());
    return out;
  }
  box_.post(pieces);
  timed(0, surely_own);
  run::do_pieces(pieces_, pieces, surely_own, std::max(surely_own, box_.own()), out);
  box_.collect(out);
  return out;
}

bool MpiTaskRanks::settle_failure(const std::string& message) {
  const State was = state_;
  state_ = State::settled;
  if (rank() == 0) {
    // No phase running: each rank still alive sends one message (its request) first; cancel it.
    if (was == State::before) {
      cancel_waiting_ranks(std::count_if(ranks_.begin() + 1, ranks_.end(), [](const RankRecord& r) { return !r.gone; }));
    }
    return true;
  }
  if (was == State::before || was == State::following) report_failure(message);
  return false;
}

void MpiTaskRanks::print_summary(std::ostream& out) const {
  for (std::size_t r = 0; r < ranks_.size(); ++r) {
    const RankRecord& k = ranks_[r];
    out << "  rank " << r << " on " << (k.host.empty() ? "?" : k.host) << ": " << k.threads << " threads";
    for (std::size_t p = 0; p < phases_.size(); ++p) out << ", " << phases_[p] << " " << k.tasks[p];
    out << ", gradient flights " << k.pieces << (r == 0 ? " (and the writer)" : "") << (k.failed ? ", failed" : "") << "\n";
  }
}

std::vector<run::RankInfo> MpiTaskRanks::rank_info() const {
  std::vector<run::RankInfo> info;
  for (const RankRecord& r : ranks_) info.push_back({r.host, r.threads, r.failed});
  return info;
}

std::string MpiTaskRanks::hosts() const {
  std::ostringstream s;
  for (std::size_t r = 0; r < ranks_.size(); ++r) {
    const RankRecord& k = ranks_[r];
    s << "rank " << r << " " << (k.host.empty() ? "?" : k.host) << " threads=" << k.threads;
    for (std::size_t p = 0; p < phases_.size(); ++p) {
      std::string key = phases_[p];
      std::replace(key.begin(), key.end(), ' ', '_');
      s << " " << key << "=" << k.tasks[p];
    }
    s << " gradient_flights=" << k.pieces << (k.failed ? " failed" : "") << "\n";
  }
  return s.str();
}

}  // namespace theo::mpi
