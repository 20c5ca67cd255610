#pragma once
/// Progress of a long run on stderr: one line updated in place on a terminal, a plain line every
/// few seconds when stderr is a file or pipe (so logs stay readable).
#include <chrono>
#include <cstdint>
#include <string>

namespace theo::cli {

class Progress {
 public:
  Progress(std::uint64_t total, std::uint64_t already_done);
  /// Reports `done` cases finished of the total, `successes` so far.
  void update(std::uint64_t done, std::uint64_t successes, bool force = false);
  /// Ends the in-place line.
  void finish();

 private:
  std::uint64_t total_, start_done_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
};


}  // namespace theo::cli
