#include "tools/mpi/mpi_sweep_ranks.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <iostream>
#include <sstream>
#include <thread>

#include "io/hdf5/hdf5.hpp"
#include "io/results/sweep_file.hpp"
#include "tools/mpi/work_queue.hpp"
#include "tools/mpi/messages.hpp"
#include "tools/cli/cli_format.hpp"

namespace theo::mpi {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Rank 0's coordinating thread sleeps this long when no message came and nothing was written.
constexpr std::chrono::microseconds kIdleSleep{200};

/// Where rank 0 stands with one other rank.
enum class Follower { starting, flying, idle, ended };

}  // namespace

std::uint64_t MpiSweepRanks::lead(const run::SweepJob& job, SweepWriter& writer,
                                  const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  state_ = State::leading;
  const std::uint64_t n = job.grid.case_count();
  const std::uint64_t start = writer.committed_rows();
  // A resume inside a chunk flies the whole chunk again (same bits) and writes it whole.
  std::uint64_t next_write = start / kSweepChunkRows;
  const std::size_t columns = sweep_element_sizes(job.grid).size();
  ChunkQueue queue(next_write, sweep_chunk_count(n));
  ranks_.assign(static_cast<std::size_t>(size()), {});
  ranks_[0].host = session_.host();
  ranks_[0].threads = job.threads;
  std::vector<Follower> followers(static_cast<std::size_t>(size()), Follower::starting);
  std::vector<std::uint64_t> flying(followers.size(), 0);
  followers[0] = Follower::ended;

  // Rank 0 flies too, on its own thread (no MPI calls there), with the job's oneTBB threads.
  std::exception_ptr flyer_error;
  std::atomic<bool> flyer_done{false};
  RankRecord flown;
  std::thread flyer([&] {
    try {
      while (const auto index = queue.take_waiting()) {
        auto chunk = fly_sweep_chunk(job.base, job.grid, job.configure, *index, job.task_cases, queue.halted_flag(), start);
        if (!chunk) {
          queue.give_back(*index);
          continue;
        }
        ++flown.chunks;
        flown.cases += chunk->rows;
        queue.complete(std::move(*chunk));
      }
    } catch (...) {
      flyer_error = std::current_exception();
      queue.halt();
    }
    flyer_done = true;
  });

  std::exception_ptr error;  // the first failure on rank 0: every other rank is then cancelled
  std::uint64_t successes = 0;
  const auto committed = [&] { return std::min(n, next_write * kSweepChunkRows); };
  // Gives rank r its next chunk, or parks it while chunks still out may come back, or ends it.
  const auto answer = [&](int r) {
    const auto i = static_cast<std::size_t>(r);
    std::optional<std::uint64_t> index = error ? std::nullopt : queue.try_take();
    if (index) {
      send_assign(r, static_cast<std::int64_t>(*index));
      followers[i] = Follower::flying;
      flying[i] = *index;
    } else if (error || queue.finished()) {
      send_assign(r, error ? kCancel : kStop);
      followers[i] = Follower::ended;
    } else {
      followers[i] = Follower::idle;
    }
  };
  for (;;) {
    bool busy = false;
    try {
      if (job.stop && job.stop->load()) queue.halt();
      if (flyer_done && flyer_error && !error) error = flyer_error;
      Message m;
      const auto t0 = Clock::now();
      if (try_receive(m)) {
        busy = true;
        const auto r = static_cast<std::size_t>(m.source);
        RankRecord& rec = ranks_[r];
        if (m.tag == kRequest) {
          std::istringstream is(m.text());
          std::getline(is, rec.host);
          is >> rec.threads;
        } else if (m.tag == kChunk && !error) {
          EncodedChunk chunk = unpack_chunk(m.bytes, columns);
          if (followers[r] != Follower::flying || chunk.index != flying[r]) {
            throw std::runtime_error("rank " + std::to_string(r) + " sent chunk " + std::to_string(chunk.index) +
                                     " it was not given");
          }
          ++rec.chunks;
          rec.cases += chunk.rows;
          sent_bytes_ += m.bytes.size();
          sent_cases_ += chunk.rows;
          queue.complete(std::move(chunk));
        } else if ((m.tag == kAbandon || m.tag == kFailed) && followers[r] == Follower::flying) {
          queue.give_back(flying[r]);
        }
        if (m.tag == kFailed || m.tag == kAbandon) {
          // The rank is interrupted (its own SIGINT/SIGTERM) or failed: it ends, the others fly on.
          if (m.tag == kFailed) {
            rec.failed = true;
            std::cerr << "theo: rank " << r << (rec.host.empty() ? "" : " (" + rec.host + ")") << ": " << m.text()
                      << "; the other ranks fly its cases\n";
          }
          send_assign(m.source, error ? kCancel : kStop);
          followers[r] = Follower::ended;
        } else {
          answer(m.source);
        }
        receive_s_ += seconds_since(t0);
      }
      for (int r = 1; r < size(); ++r) {
        if (followers[static_cast<std::size_t>(r)] == Follower::idle) answer(r);
      }
      const auto t1 = Clock::now();
      while (!error) {
        const auto chunk = queue.pop_ready(next_write);
        if (!chunk) break;
        writer.write_encoded(*chunk);
        ++written_chunks_;
        successes += chunk->successes;
        ++next_write;
        busy = true;
      }
      if (busy) write_s_ += seconds_since(t1);
      progress(committed(), successes);
    } catch (...) {
      if (!error) error = std::current_exception();
      queue.halt();
    }
    const bool all_ended = std::all_of(followers.begin(), followers.end(), [](Follower f) { return f == Follower::ended; });
    if (all_ended && flyer_done) break;
    if (!busy) std::this_thread::sleep_for(kIdleSleep);
  }
  flyer.join();
  ranks_[0].chunks = flown.chunks;
  ranks_[0].cases = flown.cases;
  state_ = State::settled;
  if (error) std::rethrow_exception(error);
  return committed();
}

int MpiSweepRanks::follow(const run::SweepJob& job) {
  state_ = State::following;
  try {
    send_text(0, kRequest, session_.host() + "\n" + std::to_string(job.threads));
    for (;;) {
      const std::int64_t assigned = receive_assign();
      if (assigned == kStop || assigned == kCancel) {
        state_ = State::settled;
        if (assigned == kCancel) return 2;  // rank 0 reports why
        return job.stop && job.stop->load() ? 130 : 0;
      }
      const auto chunk = fly_sweep_chunk(job.base, job.grid, job.configure, static_cast<std::uint64_t>(assigned),
                                         job.task_cases, job.stop);
      if (chunk) {
        const std::vector<std::uint8_t> bytes = pack_chunk(*chunk);
        send_bytes(0, kChunk, bytes.data(), bytes.size());
      } else {
        send_bytes(0, kAbandon, &assigned, sizeof assigned);
      }
    }
  } catch (const std::exception& e) {
    if (state_ == State::following) settle_failure(e.what());
    throw;
  }
}

bool MpiSweepRanks::settle_failure(const std::string& message) {
  const State was = state_;
  state_ = State::settled;
  if (rank() == 0) {
    // Failed before handing anything out: each other rank sends one message first; cancel it.
    if (was == State::before) cancel_waiting_ranks(size() - 1);
    return true;
  }
  if (was == State::before || was == State::following) report_failure(message);
  return false;
}

void MpiSweepRanks::record(const std::filesystem::path& results) const {
  std::ostringstream hosts;
  for (std::size_t r = 0; r < ranks_.size(); ++r) {
    const RankRecord& k = ranks_[r];
    hosts << "rank " << r << " " << (k.host.empty() ? "?" : k.host) << " threads=" << k.threads << " chunks=" << k.chunks
          << " cases=" << k.cases << (k.failed ? " failed" : "") << "\n";
  }
  hdf5::File f = hdf5::File::open(results, hdf5::FileMode::read_write);  // the sweep holds its WriteLock
  f.set_attribute("mpi_ranks", static_cast<std::int64_t>(size()));
  f.set_attribute("mpi_hosts", std::string_view(hosts.str()));
  f.close();
}

void MpiSweepRanks::print_summary(std::ostream& out, double wall_s) const {
  for (std::size_t r = 0; r < ranks_.size(); ++r) {
    const RankRecord& k = ranks_[r];
    out << "  rank " << r << " on " << (k.host.empty() ? "?" : k.host) << ": " << k.threads << " threads, " << k.chunks
        << " chunks, " << k.cases << " cases" << (r == 0 ? " (and the writer)" : "") << (k.failed ? ", failed" : "")
        << "\n";
  }
  const double wall = std::max(wall_s, 1e-9);
  const auto percent = [wall](double s) { return cli::fixed(100.0 * s / wall, 1) + "%"; };
  out << "  writer (rank 0): received " << cli::fixed(double(sent_bytes_) / 1e6, 2) << " MB from the other ranks ("
      << (sent_cases_ ? cli::fixed(double(sent_bytes_) / double(sent_cases_), 1) : "-") << " bytes per case); busy "
      << percent(receive_s_ + write_s_) << " of wall time (receiving " << percent(receive_s_) << ", writing "
      << percent(write_s_) << ", " << (written_chunks_ ? cli::fixed(1e3 * (receive_s_ + write_s_) / double(written_chunks_), 2) : "-")
      << " ms per chunk of " << kSweepChunkRows << " cases)\n";
}

}  // namespace theo::mpi
