#include "tools/cli/cli_progress.hpp"

#include "engine/core/number_text.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace theo::cli {

Progress::Progress(std::uint64_t total, std::uint64_t already_done)
    : total_(total), start_done_(already_done), tty_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(std::uint64_t done, std::uint64_t successes, bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (!force && since_last < (tty_ ? 0.25 : 5.0)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? double(done - start_done_) / elapsed : 0.0;
  const double eta = rate > 0 ? double(total_ - done) / rate : NAN;
  std::fprintf(stderr, "%s%llu / %llu cases (%.1f%%), %.0f traj/s, %llu successful, elapsed %s, ETA %s%s",
               tty_ ? "\r" : "", static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
               total_ ? 100.0 * double(done) / double(total_) : 100.0, rate,
               static_cast<unsigned long long>(successes), duration_text(elapsed).c_str(),
               duration_text(eta).c_str(), tty_ ? "   " : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  if (tty_) std::fputc('\n', stderr);
}

}  // namespace theo::cli
