#include "mpi/mpi_task_ranks.hpp"

#include <oneapi/tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "mpi/chunk_queue.hpp"
#include "mpi/sweep_messages.hpp"

namespace theo::mpi {

namespace {

/// Sleep of a waiting loop with nothing to do: short against a task (a seed-sweep block or a run
/// takes 10 ms to minutes), long enough that waiting takes no core from the working threads.
constexpr std::chrono::microseconds kIdleSleep{200};

/// A task's output as rank 0 collects it.
struct TaskOutput {
  std::uint64_t index = 0;
  cli::TaskBytes bytes;
};

cli::TaskBytes indexed(std::uint64_t index, const cli::TaskBytes& bytes) {
  cli::TaskBytes m(sizeof index + bytes.size());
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

int this_rank_threads() {
  return static_cast<int>(
      oneapi::tbb::global_control::active_value(oneapi::tbb::global_control::max_allowed_parallelism));
}

enum class Follower { starting, working, idle, ended };

}  // namespace

void MpiTaskRanks::lead(const std::string& phase, const std::vector<cli::TaskBytes>& inputs,
                        const cli::TaskWork& work, const std::atomic<bool>* stop, const cli::TaskDone& done) {
  state_ = State::leading;
  const std::size_t n = inputs.size();
  const std::size_t p = phases_.size();
  phases_.push_back(phase);
  for (RankRecord& r : ranks_) r.tasks.push_back(0);
  ranks_[0].host = session_.host();
  ranks_[0].threads = this_rank_threads();
  WorkQueue<TaskOutput> queue(0, n);
  std::vector<Follower> followers(ranks_.size(), Follower::starting);
  std::vector<std::uint64_t> working(ranks_.size(), 0);
  followers[0] = Follower::ended;
  for (std::size_t r = 1; r < ranks_.size(); ++r) {
    if (ranks_[r].gone) followers[r] = Follower::ended;  // ended in an earlier phase
  }
  std::vector<cli::TaskBytes> partial(n);  // outputs of ranks interrupted on their own
  std::vector<bool> partial_kept(n, false), delivered(n, false);

  // Rank 0 works too, on its own thread (no MPI calls there), with this rank's oneTBB threads.
  std::exception_ptr worker_error;
  std::atomic<bool> worker_done{false};
  std::thread worker([&] {
    try {
      while (const auto index = queue.take_waiting()) {
        cli::TaskBytes out = work(*index, inputs[*index], queue.halted_flag());
        ++ranks_[0].tasks[p];
        queue.complete({*index, std::move(out)});
      }
    } catch (...) {
      worker_error = std::current_exception();
      queue.halt();
    }
    worker_done = true;
  });

  std::exception_ptr error;  // the first failure on rank 0: every other rank is then cancelled
  bool halted = false;
  // Ends rank r's part in this phase; unless told kStop it ends its process (no later phase).
  const auto end_phase = [&](int r, bool interrupted) {
    const std::int64_t value = error ? kCancel : interrupted ? kInterrupted : kStop;
    send_assign(r, value);
    followers[std::size_t(r)] = Follower::ended;
    if (value != kStop) ranks_[std::size_t(r)].gone = true;
  };
  // Gives rank r its next task, or parks it while tasks still out may come back, or ends it.
  const auto answer = [&](int r) {
    const auto i = static_cast<std::size_t>(r);
    const std::optional<std::uint64_t> index = error ? std::nullopt : queue.try_take();
    if (index) {
      const cli::TaskBytes m = indexed(*index, inputs[*index]);
      send_bytes(r, kTask, m.data(), m.size());
      followers[i] = Follower::working;
      working[i] = *index;
    } else if (error || queue.finished()) {
      end_phase(r, halted);
    } else {
      followers[i] = Follower::idle;
    }
  };
  for (;;) {
    bool busy = false;
    try {
      if (stop && stop->load() && !halted) {
        halted = true;
        queue.halt();
        for (std::size_t r = 1; r < followers.size(); ++r) {
          if (followers[r] == Follower::working) send_bytes(int(r), kHalt, nullptr, 0);
        }
      }
      if (worker_done && worker_error && !error) error = worker_error;
      for (int source = 1; source < size(); ++source) {
        // A rank whose phase has ended may already be sending its request of the next phase: not
        // this phase's to read.
        Message m;
        if (followers[std::size_t(source)] == Follower::ended || !try_receive(m, source)) continue;
        busy = true;
        const auto r = static_cast<std::size_t>(m.source);
        RankRecord& rec = ranks_[r];
        const bool was_working = followers[r] == Follower::working;
        if (m.tag == kRequest) {
          std::istringstream is(m.text());
          std::getline(is, rec.host);
          is >> rec.threads;
          answer(m.source);
        } else if (m.tag == kResult || m.tag == kPartial) {
          TaskOutput out = unindexed(m.bytes);
          if (!was_working || out.index != working[r]) {
            throw std::runtime_error("rank " + std::to_string(r) + " sent task " + std::to_string(out.index) +
                                     " it was not given");
          }
          if (m.tag == kResult || halted) {
            ++rec.tasks[p];
            queue.complete(std::move(out));
          } else {  // interrupted on its own: another rank does the task whole
            partial[out.index] = std::move(out.bytes);
            partial_kept[out.index] = true;
            queue.give_back(out.index);
          }
          if (m.tag == kResult) {
            answer(m.source);
          } else {
            end_phase(m.source, true);
          }
        } else if (m.tag == kAbandon || m.tag == kFailed) {
          if (was_working) queue.give_back(working[r]);
          if (m.tag == kFailed) {
            rec.failed = rec.gone = true;
            std::cerr << "theo: rank " << r << (rec.host.empty() ? "" : " (" + rec.host + ")") << ": " << m.text()
                      << "; the other ranks do its tasks\n";
          }
          end_phase(m.source, m.tag == kAbandon || halted);
        }
      }
      for (int r = 1; r < size(); ++r) {
        if (followers[static_cast<std::size_t>(r)] == Follower::idle) answer(r);
      }
      while (!error) {
        auto out = queue.pop_any();
        if (!out) break;
        delivered[out->index] = true;
        done(out->index, std::move(out->bytes));
        busy = true;
      }
    } catch (...) {
      if (!error) error = std::current_exception();
      queue.halt();
    }
    const bool all_ended = std::all_of(followers.begin(), followers.end(), [](Follower f) { return f == Follower::ended; });
    if (all_ended && worker_done) break;
    if (!busy) std::this_thread::sleep_for(kIdleSleep);
  }
  worker.join();
  if (error) {
    state_ = State::settled;
    std::rethrow_exception(error);
  }
  while (auto out = queue.pop_any()) {
    delivered[out->index] = true;
    done(out->index, std::move(out->bytes));
  }
  // A task only an interrupted rank worked on (the run stopped before another rank completed it).
  for (std::size_t i = 0; i < n; ++i) {
    if (!delivered[i] && partial_kept[i]) done(i, std::move(partial[i]));
  }
  state_ = State::before;
}

int MpiTaskRanks::follow(const cli::TaskWork& work, const std::atomic<bool>* stop) {
  state_ = State::following;
  try {
    send_text(0, kRequest, session_.host() + "\n" + std::to_string(this_rank_threads()));
    std::atomic<bool> halted{false};  // this task's stop: raised by this rank's signal or rank 0's kHalt
    const auto watch = [&](const Message& m) {
      if (m.tag != kHalt) throw std::runtime_error("unexpected message (tag " + std::to_string(m.tag) + ") from rank 0");
      halted = true;
    };
    for (;;) {
      Message m;
      for (;;) {
        if (stop && stop->load()) halted = true;
        if (!try_receive(m)) {
          std::this_thread::sleep_for(kIdleSleep);
        } else if (m.tag == kTask || m.tag == kAssign) {
          break;
        } else {
          watch(m);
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
      cli::TaskBytes out;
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
      while (!finished) {  // the main thread keeps listening: rank 0 may say halt
        if (stop && stop->load()) halted = true;
        if (try_receive(m)) {
          watch(m);
        } else {
          std::this_thread::sleep_for(kIdleSleep);
        }
      }
      worker.join();
      if (error) std::rethrow_exception(error);
      const cli::TaskBytes reply = indexed(task.index, out);
      send_bytes(0, halted ? kPartial : kResult, reply.data(), reply.size());
    }
  } catch (const std::exception& e) {
    if (state_ == State::following) settle_failure(e.what());
    throw;
  }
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
    out << (r == 0 ? " (and the writer)" : "") << (k.failed ? ", failed" : "") << "\n";
  }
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
    s << (k.failed ? " failed" : "") << "\n";
  }
  return s.str();
}

}  // namespace theo::mpi
