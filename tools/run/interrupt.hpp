#pragma once
/// SIGINT (Ctrl-C) and SIGTERM (a batch scheduler's notice) as a clean stop for the long commands
/// (`theo sweep`, `theo optimize`): while an InterruptHandlers lives, either signal raises
/// interrupt_flag() instead of ending the process; the command stops starting work, finishes or
/// abandons what is running, keeps what is complete and exits 130.
#include <atomic>

namespace theo::run {

/// Raised by SIGINT / SIGTERM while an InterruptHandlers lives; lowered when one is created.
const std::atomic<bool>* interrupt_flag();

class InterruptHandlers {
 public:
  InterruptHandlers();
  ~InterruptHandlers();  ///< the default actions again: a second Ctrl-C afterwards ends the process
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;
};

}  // namespace theo::run
