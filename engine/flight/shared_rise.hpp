#pragma once
/// Flights that differ only in their pitch programs rise vertically alike until the first of their
/// pitch events begins (the thesis's sweeps vary pitch start, length and rate per vehicle). A
/// SharedRise flies that vertical rise once, keeping the flight's whole state at each thrust-curve
/// breakpoint (where the integrator lands anyway), and flies each pitch program on from the last
/// breakpoint before its first event. The result is fly()'s, bit for bit: the integrator takes
/// the same steps across a breakpoint whether or not the flight pauses there, and before the first
/// pitch event nothing a flight does depends on its pitch program.
#include <memory>

#include "engine/flight/flight_config.hpp"
#include "engine/flight/flight_result.hpp"

namespace theo {

class SharedRise {
 public:
  /// `config`: any of the flights that share the rise (its pitch program is not used). Copied.
  explicit SharedRise(const FlightConfig& config);
  ~SharedRise();
  SharedRise(const SharedRise&) = delete;
  SharedRise& operator=(const SharedRise&) = delete;

  /// fly(config), bit for bit, for a `config` equal to the constructor's in everything but the
  /// pitch program (the caller's promise; a sweep knows it from its axes). Flies the shared rise
  /// on as far as this flight's first pitch event needs. Not thread-safe: one per task.
  FlightResult fly(const FlightConfig& config);

  /// Breakpoint states kept so far (for cost accounting and tests).
  std::size_t kept_states() const;

 private:
  struct Rise;
  std::unique_ptr<Rise> rise_;
};

}  // namespace theo
